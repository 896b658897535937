"""Heuristic values against true goal distances on every reachable state of small tasks."""

from __future__ import annotations

import math
from collections import deque

import pytest

from tooluse.planning import HEURISTICS, Task, ground, parse_domain, parse_problem
from tooluse.planning.heuristics import HFFHeuristic, HMaxHeuristic, HAddHeuristic, BlindHeuristic
from tooluse.planning.heuristics.relaxed import RelaxedTask

from .conftest import load_task

CASES = [("gripper.pddl", "gripper-p2.pddl"), ("blocks-neg.pddl", "blocks-neg-p3.pddl"),
         ("gripper.pddl", "gripper-p3.pddl")]


def reachable_states(task: Task) -> list[int]:
    seen, queue = {task.init}, deque([task.init])
    while queue:
        s = queue.popleft()
        for _op, t in task.successors(s):
            if t not in seen:
                seen.add(t)
                queue.append(t)
    return sorted(seen)


def goal_distances(task: Task, states: list[int]) -> dict[int, float]:
    """True cost to the goal of every state, by backward BFS over the explicit graph."""
    preds: dict[int, list[int]] = {s: [] for s in states}
    for s in states:
        for _op, t in task.successors(s):
            preds[t].append(s)
    dist = {s: math.inf for s in states}
    queue = deque()
    for s in states:
        if task.is_goal(s):
            dist[s] = 0
            queue.append(s)
    while queue:
        t = queue.popleft()
        for s in preds[t]:
            if dist[s] == math.inf:
                dist[s] = dist[t] + 1
                queue.append(s)
    return dist


@pytest.mark.parametrize("files", CASES, ids=[p for _, p in CASES])
def test_hmax_admissible_and_ordered(files):
    task = load_task(*files)
    states = reachable_states(task)
    assert len(states) > 10
    dist = goal_distances(task, states)
    hmax, hadd, hff, blind = (HMaxHeuristic(task), HAddHeuristic(task), HFFHeuristic(task),
                              BlindHeuristic(task))
    informative = 0
    for s in states:
        vmax, vadd, vff = hmax(s), hadd(s), hff(s)
        assert vmax <= dist[s], (task.atoms(s), vmax, dist[s])
        assert blind(s) <= dist[s]
        assert vmax <= vff <= vadd
        if task.is_goal(s):
            assert vmax == vadd == vff == blind(s) == 0
        if vmax > 1:
            informative += 1
    assert informative > 0  # hmax is not trivially 0/1


def test_exact_values_on_gripper_init(gripper2):
    # drop needs (carry b g) [1: pick] and (at-robby roomb) [1: move]:
    # h^max(at b roomb) = 1 + max(1, 1) = 2, h^add = 1 + 1 + 1 = 3 per ball
    s = gripper2.init
    assert HMaxHeuristic(gripper2)(s) == 2
    assert HAddHeuristic(gripper2)(s) == 6
    assert HFFHeuristic(gripper2)(s) == 5  # pick, pick, move, drop, drop


def test_relaxation_sees_negative_preconditions_and_detects_dead_ends():
    task = load_task("locks.pddl", "locks-unsolvable.pddl")
    used = task.state_from_atoms([("used",), ("open", "l1")])
    # (not (used)) is a complement fact no action adds: the dead end is seen
    for name in ("hmax", "hadd", "hff", "lmcut"):
        assert HEURISTICS[name](task)(used) == math.inf, name
    unreachable = load_task("locks.pddl", "locks-unreachable.pddl")
    for name in ("hmax", "hadd", "hff"):
        assert HEURISTICS[name](unreachable)(unreachable.init) == math.inf, name


def test_helpful_actions_are_applicable_relaxed_plan_steps(gripper2):
    hff = HFFHeuristic(gripper2)
    h, helpful = hff.evaluate(gripper2.init)
    assert h == 5
    # the relaxed plan picks both balls and moves; the drops are not applicable yet
    assert {op.schema for op in helpful} == {"pick", "move"}
    assert sum(op.schema == "pick" for op in helpful) == 2
    applicable = set(gripper2.applicable(gripper2.init))
    assert set(helpful) <= applicable


def test_registry_builds_callables(gripper2):
    for name, factory in HEURISTICS.items():
        h = factory(gripper2)
        assert callable(h)
        assert h(gripper2.init) >= 0, name


def brute_force_hadd(relaxed, state: int) -> list[float]:
    """h^add's fact costs by Bellman-Ford over the relaxed groups (no queue, no ties)."""
    ext = relaxed.extend(state)
    cost = [0 if ext >> f & 1 else math.inf for f in range(relaxed.n_facts)]
    changed = True
    while changed:
        changed = False
        for pre, add, c in zip(relaxed.pre, relaxed.add, relaxed.op_cost):
            total = sum(cost[p] for p in pre) + c
            for a in add:
                if total < cost[a]:
                    cost[a], changed = total, True
    return cost


ADL_CASES = CASES + [("briefcase.pddl", "briefcase-p1.pddl"),
                     ("network-derived.pddl", "network-derived-p1.pddl"),
                     ("roads-costs.pddl", "roads-costs-p1.pddl")]


@pytest.mark.parametrize("files", ADL_CASES, ids=[p for _, p in ADL_CASES])
def test_hadd_costs_supporters_and_relaxed_plans_on_every_state(files):
    """Whatever order equal costs are settled in (it picks among tied supporters), the
    costs are h^add's, each supporter attains its fact's cost, and the relaxed plan
    reaches the goal ignoring deletes."""
    task = load_task(*files)
    hff = HFFHeuristic(task)
    relaxed = RelaxedTask.of(task)
    for s in reachable_states(task)[:400]:
        expected = brute_force_hadd(relaxed, s)
        found = relaxed.explore(s, additive=True, goals=())
        assert found.cost == expected
        for f, g in enumerate(found.supporter):
            if g >= 0:
                assert sum(expected[p] for p in relaxed.pre[g]) + relaxed.op_cost[g] == expected[f]
        plan = hff.relaxed_plan(s)
        if plan is None:
            assert any(expected[g] == math.inf for g in relaxed.goal)
            continue
        reached, todo = relaxed.extend(s), list(plan)
        while todo:  # every group of the plan becomes applicable in some order
            ready = [g for g in todo if all(reached >> p & 1 for p in relaxed.pre[g])]
            assert ready, (files, todo)
            for g in ready:
                todo.remove(g)
                for a in relaxed.add[g]:
                    reached |= 1 << a
        assert all(reached >> g & 1 for g in relaxed.goal)


def test_a_negated_derived_literal_in_a_rule_body_is_not_free():
    """``ok :- not bad`` and ``bad :- broken``: with ``broken`` true the goal ``ok`` needs a
    repair. Dropping the rule's negated literal from the relaxation made ``ok`` free
    (h = 0 in a state that is not a goal, so no guidance at all)."""
    domain = parse_domain("""(define (domain shop) (:requirements :strips :derived-predicates
      :negative-preconditions) (:predicates (broken) (bad) (ok) (tools))
      (:derived (bad) (broken)) (:derived (ok) (not (bad)))
      (:action fetch :parameters () :precondition (not (tools)) :effect (tools))
      (:action repair :parameters () :precondition (tools) :effect (not (broken))))""",
                          "shop.pddl")
    task = ground(domain, parse_problem("""(define (problem p) (:domain shop)
      (:init (broken)) (:goal (ok)))""", "p.pddl", domain))
    assert not task.is_goal(task.init)
    for name in ("hmax", "hadd", "hff", "lmcut"):
        assert HEURISTICS[name](task)(task.init) == 2, name  # fetch, repair
