"""LAMA's parts: bit sets, h^FF's preferred operators, the landmark count's orders, the
tiered open list with two kinds of preferred operators."""

from __future__ import annotations

import random
import sys

import pytest

from tooluse.errors import UnknownName
from tooluse.planning import ground, parse_domain, parse_problem, plan
from tooluse.planning.heuristics import HFFHeuristic, LamaHeuristic, LandmarkCountHeuristic
from tooluse.planning.heuristics.relaxed import RelaxedTask
from tooluse.planning.search.open_lists import TieredOpenList
from tooluse.planning.task import Task, bits

from .conftest import REPO, TOOLUSE_DOMAIN, load_task, replay

sys.path.insert(0, str(REPO / "tools"))
from gen_problem import problem_text  # noqa: E402


def screws(n: int) -> Task:
    domain = parse_domain(TOOLUSE_DOMAIN.read_text(), str(TOOLUSE_DOMAIN))
    return ground(domain, parse_problem(problem_text(n), f"screws{n}.pddl", domain))


def op_named(task: Task, name: str):
    return next(op for op in task.operators if op.name == name)


def test_bits_lists_the_set_bits_ascending():
    rng = random.Random(3)
    assert bits(0) == []
    assert bits(1) == [0]
    assert bits(1 << 5000) == [5000]
    for size, k in ((10, 3), (700, 40), (20000, 5000), (20000, 3)):
        chosen = sorted(rng.sample(range(size), k))
        assert bits(sum(1 << i for i in chosen)) == chosen


@pytest.mark.parametrize("make", [lambda: load_task("gripper.pddl", "gripper-p3.pddl"),
                                  lambda: screws(3)], ids=["gripper3", "screws3"])
def test_plan_preferred_operators_are_applicable_helpful_ones(make):
    task = make()
    helpful_h, plan_h = HFFHeuristic(task), HFFHeuristic(task, preferred="plan")
    state = task.init
    for _ in range(6):  # along a path of preferred steps
        h1, helpful = helpful_h.evaluate(state)
        h2, preferred = plan_h.evaluate(state)
        assert h1 == h2 > 0
        applicable = set(task.applicable(state))
        assert preferred and set(preferred) <= set(helpful) <= applicable
        state = task.apply(min(preferred, key=lambda op: op.name), state)


def test_fast_downward_preferred_operators_on_the_tooluse_domain():
    task = screws(2)
    state = task.init
    for name in ("(pick screw1 spot1)", "(insert screw1 hole1)", "(release screw1 hole1)",
                 "(pick screw2 spot2)"):
        state = task.apply(op_named(task, name), state)
    names = {mode: {op.name for op in HFFHeuristic(task, preferred=mode).evaluate(state)[1]}
             for mode in ("helpful", "plan")}
    # the relaxed plan empties the hand by one place; FF's helpful actions take every
    # applicable way to make the hand empty, i.e. putting the screw down on any clear spot
    assert names["plan"] == {"(insert screw2 hole2)", "(place screw2 spot1)"}
    assert names["helpful"] == names["plan"] | {"(place screw2 spot2)"}


def test_unknown_preferred_mode_lists_the_choices(gripper2):
    with pytest.raises(UnknownName, match="valid choices: helpful, plan"):
        HFFHeuristic(gripper2, preferred="best")


def test_goal_handempty_is_reached_after_every_holding_landmark():
    task = screws(2)
    lm = LandmarkCountHeuristic(task)
    h0 = lm(task.init)
    # not accepted initially (each holding landmark deletes it), so picking a screw
    # progresses: holding screw1 is accepted and handempty was already counted
    assert h0 == bin(lm.landmarks & ~RelaxedTask.of(task).extend(task.init)).count("1") + 1
    picked = task.apply(op_named(task, "(pick screw1 spot1)"), task.init)
    lm.notify(task.init, picked)
    assert lm(picked) == h0 - 1


def test_a_necessary_landmark_false_again_is_needed_again():
    task = screws(2)
    lm = LandmarkCountHeuristic(task)
    h0 = lm(task.init)
    grasped = task.apply(op_named(task, "(grasp-tool flat-driver rack1)"), task.init)
    lm.notify(task.init, grasped)
    assert lm(grasped) == h0 - 1
    returned = task.apply(op_named(task, "(return-tool flat-driver rack1)"), grasped)
    lm.notify(grasped, returned)
    # (holding flat-driver) is a precondition of every way to engage screw1: needed again
    assert lm(returned) == h0


def test_lama_configurations_scale_on_the_tooluse_domain():
    task = screws(16)
    fd = plan(task, config="lama-fd")
    replay(task, fd)
    assert fd.stats.expanded <= 300  # 197 measured; Fast Downward's lama-first: 203
    first = plan(task, config="lama-first")
    replay(task, first)
    # 298 measured (FF's helpful actions alone: 954, growing ~3.3x per doubling of N)
    assert first.stats.expanded <= 400


def test_lama_gives_relaxed_plan_operators_and_helpful_actions_as_two_kinds():
    task = screws(3)
    lama = LamaHeuristic(task)
    assert lama.preferred_kinds == 2 and LamaHeuristic(task, "plan").preferred_kinds == 1
    plan_h, helpful_h = HFFHeuristic(task, preferred="plan"), HFFHeuristic(task)
    state = task.init
    for _ in range(6):
        (hff, hlm), (plan_ops, helpful) = lama.evaluate_all(state)
        assert hff == plan_h(state) and hlm > 0
        assert plan_ops == plan_h.evaluate(state)[1] and helpful == helpful_h.evaluate(state)[1]
        assert plan_ops and plan_ops <= helpful
        nxt = task.apply(min(plan_ops, key=lambda op: op.name), state)
        lama.notify(state, nxt)
        state = nxt


def test_unknown_lama_preferred_mode_lists_the_choices(gripper2):
    with pytest.raises(UnknownName, match="valid choices: both, helpful, plan"):
        LamaHeuristic(gripper2, preferred="landmarks")


def test_tiered_open_list_keeps_preferred_queues_per_kind_and_boosts_them_all():
    heaps = TieredOpenList(2, True, kinds=2)
    heaps.push((5, 5), "plain")
    heaps.push((9, 9), "helpful", 0b10)
    heaps.push((7, 7), "both", 0b11)
    heaps.report((9, 9))  # progress: every preferred queue gets BOOST extra turns
    # the boosted preferred queues (kind 0 for h1, h2, then kind 1 for h1, h2) take turns
    # first, each by its h; then the regular queues: an entry comes out once per queue
    popped = [heaps.pop()[1] for _ in range(12)]
    assert popped == ["both"] * 4 + ["helpful"] * 2 + ["plain", "plain", "both", "both",
                                                        "helpful", "helpful"]
    assert not heaps
    unboosted = TieredOpenList(1, False, kinds=2)
    unboosted.push((3,), "a", 0b11)
    assert unboosted.pop() == (3, "a") and not unboosted


def test_lama_first_fills_a_truck_from_the_back():
    """IPC 2006 trucks p09: a package loaded into the area nearest the door blocks the
    areas behind it. Equal-cost supporters (load into any free area) are settled
    last-in first-out, as in Fast Downward; so the relaxed plan's preferred loads reach
    the deliveries in a few hundred expansions (with the first-found supporters the
    search is still on a plateau after 9000)."""
    folder = REPO / "tools" / "data" / "adl" / "trucks"
    domain = parse_domain((folder / "domain.pddl").read_text(), "domain.pddl")
    task = ground(domain, parse_problem((folder / "task05.pddl").read_text(), "task05.pddl",
                                        domain))
    result = plan(task, time_limit=120)
    replay(task, result)
    assert result.stats.expanded < 2000
