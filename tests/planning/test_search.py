"""Every search x heuristic finds valid plans; optimal ones are optimal; failures say why."""

from __future__ import annotations


import pytest

from tooluse.errors import LimitReached, NoPlanFound, UnknownName
from tooluse.planning import HEURISTICS, SEARCHES, Task, plan

from .conftest import load_task, replay

CASES = [("gripper.pddl", "gripper-p2.pddl"), ("gripper.pddl", "gripper-p3.pddl"),
         ("blocks-neg.pddl", "blocks-neg-p3.pddl")]


def brute_force_length(task: Task) -> int:
    """Shortest plan length by exhaustive layer expansion over applicable()/apply()."""
    frontier, seen, depth = [task.init], {task.init}, 0
    while frontier:
        if any(task.is_goal(s) for s in frontier):
            return depth
        nxt = []
        for s in frontier:
            for op in task.operators:
                if (set(op.preconditions) <= task.atoms(s)
                        and not set(op.negative_preconditions) & task.atoms(s)):
                    t = task.state_from_atoms((task.atoms(s) - op.del_effects) | op.add_effects)
                    if t not in seen:
                        seen.add(t)
                        nxt.append(t)
        frontier, depth = nxt, depth + 1
    raise AssertionError("unsolvable")


@pytest.mark.parametrize("search", sorted(SEARCHES))
@pytest.mark.parametrize("heuristic", sorted(HEURISTICS))
@pytest.mark.parametrize("files", CASES, ids=[p for _, p in CASES])
def test_every_configuration_returns_a_valid_plan(search, heuristic, files):
    task = load_task(*files)
    result = plan(task, search=search, heuristic=heuristic)
    replay(task, result)
    assert result.stats.expanded >= 1
    assert result.stats.search_time_s >= 0


@pytest.mark.parametrize("files", CASES, ids=[p for _, p in CASES])
def test_bfs_is_length_optimal(files):
    task = load_task(*files)
    expected = brute_force_length(task)
    assert len(plan(task, search="bfs").actions) == expected


@pytest.mark.parametrize("files", CASES, ids=[p for _, p in CASES])
@pytest.mark.parametrize("heuristic", ["hmax", "blind"])
def test_astar_with_admissible_heuristic_is_optimal(files, heuristic):
    task = load_task(*files)
    assert plan(task, "astar", heuristic).cost == brute_force_length(task)


def test_known_optimal_lengths(gripper2, sussman):
    assert len(plan(gripper2, "bfs").actions) == 5  # pick, pick, move, drop, drop
    assert len(plan(sussman, "astar", "hmax").actions) == 6  # the Sussman anomaly


def test_wastar_cost_is_bounded_by_weight(gripper3):
    optimal = plan(gripper3, "astar", "hmax").cost
    for w in (1.5, 2.0, 5.0):
        assert plan(gripper3, "wastar", "hmax", weight=w).cost <= w * optimal


def test_hmax_guides_astar_better_than_blind(gripper3):
    blind = plan(gripper3, "astar", "blind").stats.expanded
    hmax = plan(gripper3, "astar", "hmax").stats.expanded
    assert hmax < blind


def test_relaxed_unreachable_goal_is_explained():
    task = load_task("locks.pddl", "locks-unreachable.pddl")
    with pytest.raises(NoPlanFound, match=r"goal fact \(open l2\) is unreachable even ignoring "
                                          r"delete effects"):
        plan(task)


@pytest.mark.parametrize("search", sorted(SEARCHES))
def test_unsolvable_task_exhausts_every_search(search):
    task = load_task("locks.pddl", "locks-unsolvable.pddl")
    with pytest.raises(NoPlanFound, match="explored all") as info:
        plan(task, search=search, heuristic="hff")
    assert info.value.exit_code == 3


def test_time_limit_raises_limit_reached():
    # 2 rooms and 14 balls: blind BFS needs millions of states.
    from tooluse.planning import make_problem, parse_domain
    from .conftest import DATA
    domain = parse_domain((DATA / "gripper.pddl").read_text())
    balls = [f"ball{i}" for i in range(14)]
    objects = {"rooma": "room", "roomb": "room", "left": "gripper", "right": "gripper"}
    objects.update({b: "ball" for b in balls})
    init = [("at-robby", "rooma"), ("free", "left"), ("free", "right")]
    init += [("at", b, "rooma") for b in balls]
    from tooluse.planning.pddl.ast import And, AtomFormula
    goal = And(tuple(AtomFormula("at", (b, "roomb")) for b in balls))
    from tooluse.planning import ground
    task = ground(domain, make_problem(domain, "big", objects, init, goal))
    with pytest.raises(LimitReached, match="time limit"):
        plan(task, search="bfs", time_limit=0.2)


def test_unknown_search_and_heuristic_list_choices(gripper2):
    with pytest.raises(UnknownName, match=r"unknown search 'dfs'; valid choices: astar, bfs"):
        plan(gripper2, search="dfs")
    with pytest.raises(UnknownName, match=r"unknown heuristic 'pdb'; valid choices: blind, hadd, hff, hmax, lama, lama-plan, lmcount, lmcut"):
        plan(gripper2, heuristic="pdb")


def test_goal_already_true_gives_empty_plan(gripper2):
    from tooluse.planning.frozen_dataclass import replace
    goal_state = gripper2.state_from_atoms(
        [("at-robby", "roomb"), ("at", "ball1", "roomb"), ("at", "ball2", "roomb"),
         ("free", "left"), ("free", "right")])
    task = replace(gripper2, init=goal_state)
    for search in SEARCHES:
        assert plan(task, search=search).actions == ()


def test_searches_see_only_the_search_interface():
    """A toy state space (a line 0..5 with a shortcut) needs no Task at all."""
    from tooluse.planning.search import SearchOptions

    class Op:
        def __init__(self, name, cost):
            self.name, self.cost = name, cost

    class Line:
        initial_state = 0

        def is_goal(self, s):
            return s == 5

        def successors(self, s):
            out = [(Op(f"step{s}", 1), s + 1)] if s < 5 else []
            if s == 1:
                out.append((Op("jump", 2), 5))
            return out

    for name, search in SEARCHES.items():
        result = search(Line(), lambda s: 0 if s == 5 else 1, SearchOptions())
        assert result.path is not None
        assert [o.name for o in result.path][0] == "step0", name
    optimal = SEARCHES["astar"](Line(), None, SearchOptions()).path
    assert sum(o.cost for o in optimal) == 3
    assert [o.name for o in SEARCHES["bfs"](Line(), None, SearchOptions()).path] == ["step0", "jump"]


def test_lazy_search_tells_known_successors_by_their_basic_facts():
    """On a task with derived predicates the lazy search checks a popped successor's basic
    facts before it updates the derived ones: the same states and plan as a search that
    completes every successor, with fewer derived-fact updates."""
    from pathlib import Path

    from tooluse.planning import ground, parse_domain, parse_problem

    folder = Path(__file__).resolve().parents[2] / "tools" / "data" / "adl" / "optical-telegraphs"
    domain = parse_domain((folder / "domain.pddl").read_text(), "domain.pddl")

    def load() -> Task:
        return ground(domain, parse_problem((folder / "task02.pddl").read_text(), "p", domain))

    calls = {"complete": 0, "apply": 0}

    class Counting:
        """The task with its derived-fact updates counted (``plain``: no apply_basic)."""

        def __init__(self, task: Task, plain: bool) -> None:
            self._task, self.plain = task, plain

        def __getattr__(self, name):
            if self.plain and name in ("apply_basic", "complete"):
                raise AttributeError(name)
            return getattr(self._task, name)

        def complete(self, parent, succ):
            calls["complete"] += 1
            return self._task.complete(parent, succ)

        def apply(self, op, state):
            calls["apply"] += 1
            return self._task.apply(op, state)

    task = load()
    state = task.init
    for _ in range(30):  # apply == complete(apply_basic) along a walk
        ops = task.applicable(state)
        if not ops:
            break
        succ = task.apply(ops[len(ops) // 2], state)
        assert succ == task.complete(state, task.apply_basic(ops[len(ops) // 2], state))
        state = succ

    from tooluse.planning.heuristics import HEURISTICS as H
    from tooluse.planning.search import SearchOptions

    results = {}
    for plain in (False, True):
        t = load()
        results[plain] = SEARCHES["lazy-gbfs"](Counting(t, plain), H["lama"](t), SearchOptions())
    fast, slow = results[False], results[True]
    assert [o.name for o in fast.path] == [o.name for o in slow.path]
    assert fast.stats.expanded == slow.stats.expanded and fast.stats.evaluated == slow.stats.evaluated
    # every completed successor is a new state: evaluated once, except the goal state
    # (returned at once), as the initial state is evaluated but never completed
    assert calls["complete"] == fast.stats.evaluated
    assert calls["complete"] < calls["apply"] / 2
