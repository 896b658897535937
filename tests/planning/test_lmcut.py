"""LM-cut: never above the true cost to the goal (with action costs, zero costs and derived
predicates), at least h^max, and A* with it returns cost-optimal plans."""

from __future__ import annotations

import heapq
import math

import pytest

from tooluse.planning import Task, ground, parse_domain, parse_problem, plan
from tooluse.planning.heuristics import HMaxHeuristic, LMCutHeuristic
from tooluse.errors import InputError
from tooluse.planning.heuristics.lmcut_task import TIE_BREAKING, LMCutTask

from .conftest import load_task, replay

# Action costs, zero-cost actions and a detour: sending the parcel by the cheap truck
# needs a zero-cost load and unload and two drives; the plane is one costly flight.
FREIGHT = """
(define (domain freight)
  (:requirements :typing :action-costs)
  (:types place parcel)
  (:predicates (truck-at ?p - place) (at ?x - parcel ?p - place) (in ?x - parcel)
               (road ?a ?b - place))
  (:functions (total-cost) - number (toll ?a ?b - place) - number)
  (:action drive :parameters (?a ?b - place)
    :precondition (and (truck-at ?a) (road ?a ?b))
    :effect (and (truck-at ?b) (not (truck-at ?a)) (increase (total-cost) (toll ?a ?b))))
  (:action load :parameters (?x - parcel ?p - place)
    :precondition (and (truck-at ?p) (at ?x ?p))
    :effect (and (in ?x) (not (at ?x ?p))))
  (:action unload :parameters (?x - parcel ?p - place)
    :precondition (and (truck-at ?p) (in ?x))
    :effect (and (at ?x ?p) (not (in ?x))))
  (:action fly :parameters (?x - parcel ?a ?b - place)
    :precondition (at ?x ?a)
    :effect (and (at ?x ?b) (not (at ?x ?a)) (increase (total-cost) 7))))
"""

FREIGHT_PROBLEM = """
(define (problem two-parcels) (:domain freight)
  (:objects a b c d - place p q - parcel)
  (:init (truck-at a) (at p a) (at q c) (road a b) (road b a) (road b c) (road c b)
         (road c d) (road d c) (road a d) (road d a)
         (= (toll a b) 1) (= (toll b a) 1) (= (toll b c) 1) (= (toll c b) 1)
         (= (toll c d) 1) (= (toll d c) 1) (= (toll a d) 6) (= (toll d a) 6)
         (= (total-cost) 0))
  (:goal (and (at p d) (at q a)))
  (:metric minimize (total-cost)))
"""


def freight(problem: str = FREIGHT_PROBLEM) -> Task:
    domain = parse_domain(FREIGHT, "freight.pddl")
    return ground(domain, parse_problem(problem, "two-parcels.pddl", domain))


def freight_fractional() -> Task:
    """Non-integer tolls: h^max is explored with a heap instead of buckets."""
    return freight(FREIGHT_PROBLEM.replace("(= (toll a b) 1)", "(= (toll a b) 1.5)")
                   .replace("(= (toll c d) 1)", "(= (toll c d) 0.25)"))


def reachable(task: Task) -> list[int]:
    seen, stack = {task.init}, [task.init]
    while stack:
        s = stack.pop()
        for _op, t in task.successors(s):
            if t not in seen:
                seen.add(t)
                stack.append(t)
    return sorted(seen)


def cost_to_goal(task: Task, states: list[int]) -> dict[int, float]:
    """h*: Dijkstra from the goal states over the reversed transitions, with action costs."""
    preds: dict[int, list[tuple[int, float]]] = {s: [] for s in states}
    for s in states:
        for op, t in task.successors(s):
            preds[t].append((s, op.cost))
    dist = {s: math.inf for s in states}
    heap = []
    for s in states:
        if task.is_goal(s):
            dist[s] = 0
            heap.append((0, s))
    while heap:
        d, t = heapq.heappop(heap)
        if d > dist[t]:
            continue
        for s, c in preds[t]:
            if d + c < dist[s]:
                dist[s] = d + c
                heapq.heappush(heap, (d + c, s))
    return dist


TASKS = {
    "gripper-p3": lambda: load_task("gripper.pddl", "gripper-p3.pddl"),
    "blocks-neg-p3": lambda: load_task("blocks-neg.pddl", "blocks-neg-p3.pddl"),
    "roads-costs": lambda: load_task("roads-costs.pddl", "roads-costs-p1.pddl"),
    "network-derived": lambda: load_task("network-derived.pddl", "network-derived-p1.pddl"),
    "freight": freight,
    "freight-fractional": freight_fractional,
}


@pytest.fixture(params=sorted(TASKS))
def task(request) -> Task:
    return TASKS[request.param]()


@pytest.mark.parametrize("ties", TIE_BREAKING)
@pytest.mark.parametrize("exact", [False, True], ids=["zone-side-cut", "forward-cut"])
def test_lmcut_is_admissible_and_dominates_hmax(task, exact, ties):
    states = reachable(task)
    dist = cost_to_goal(task, states)
    lmcut, hmax = LMCutHeuristic(task, exact=exact, ties=ties), HMaxHeuristic(task)
    for s in states:
        h = lmcut(s)
        assert h <= dist[s], (sorted(task.atoms(s)), h, dist[s])
        assert h >= hmax(s), (sorted(task.atoms(s)), h, hmax(s))
        if task.is_goal(s):
            assert h == 0


@pytest.mark.parametrize("name", ["freight", "gripper-p3", "blocks-neg-p3"])
def test_lmcut_is_more_informed_than_hmax(name):
    task = TASKS[name]()
    states = reachable(task)
    lmcut, hmax = LMCutHeuristic(task), HMaxHeuristic(task)
    assert lmcut(task.init) >= hmax(task.init)
    assert sum(map(lmcut, states)) > sum(map(hmax, states))


@pytest.mark.parametrize("name", sorted(TASKS))
def test_astar_with_lmcut_is_cost_optimal(name):
    task = TASKS[name]()
    ucs = plan(task, "ucs", "blind")
    result = plan(task, config="optimal")
    assert result.cost == ucs.cost == cost_to_goal(task, reachable(task))[task.init]
    if all(op.cost == 1 for op in result.actions):
        replay(task, result)


def test_values_are_the_same_in_a_fresh_heuristic(task):
    """Round stamps kept between calls never leak into a later evaluation."""
    states = reachable(task)
    shared = LMCutHeuristic(task)
    first = [shared(s) for s in states]
    assert [shared(s) for s in reversed(states)] == first[::-1]
    assert [LMCutHeuristic(task)(s) for s in states[:5]] == first[:5]


def test_operators_that_cannot_reach_the_goal_are_dropped():
    graph = LMCutTask(load_task("gripper.pddl", "gripper-p2.pddl"))
    # every relevant operator adds a fact some other relevant operator (or the goal) needs
    needed = {f for pre in graph.pre for f in pre}
    for o, add in enumerate(graph.add):
        assert add, o
        assert set(add) & (needed | {graph.goal}), o
        assert not set(add) & set(graph.pre[o])


def test_each_cost_kind_has_its_exploration():
    explorations = {name: LMCutHeuristic(TASKS[name]()).exploration for name in TASKS}
    assert explorations["gripper-p3"] == "explore_unit"
    assert explorations["freight"] == "explore_integer"  # zero-cost load/unload
    assert explorations["network-derived"] == "explore_integer"  # zero-cost axioms
    assert explorations["freight-fractional"] == "explore_heap"


def test_dead_end_is_infinite():
    task = load_task("locks.pddl", "locks-unsolvable.pddl")
    used = task.state_from_atoms([("used",), ("open", "l1")])
    assert LMCutHeuristic(task)(used) == math.inf
    assert LMCutHeuristic(task, exact=True)(used) == math.inf


ELEVATOR = """
(define (domain lift)
  (:requirements :typing)
  (:types floor person)
  (:predicates (lift-at ?f - floor) (at ?p - person ?f - floor) (in ?p - person)
               (next ?a ?b - floor) (empty) (full))
  (:action move :parameters (?a ?b - floor)
    :precondition (and (lift-at ?a) (next ?a ?b))
    :effect (and (lift-at ?b) (not (lift-at ?a))))
  (:action board :parameters (?p - person ?f - floor)
    :precondition (and (lift-at ?f) (at ?p ?f) (empty))
    :effect (and (in ?p) (full) (not (empty)) (not (at ?p ?f))))
  (:action leave :parameters (?p - person ?f - floor)
    :precondition (and (lift-at ?f) (in ?p) (full))
    :effect (and (at ?p ?f) (empty) (not (full)) (not (in ?p)))))
"""


def lift() -> Task:
    """One lift for one person at a time: tied preconditions everywhere."""
    domain = parse_domain(ELEVATOR, "lift.pddl")
    return ground(domain, parse_problem("""
    (define (problem p) (:domain lift)
      (:objects f1 f2 f3 - floor a b - person)
      (:init (lift-at f2) (at a f1) (at b f3) (empty)
             (next f1 f2) (next f2 f1) (next f2 f3) (next f3 f2))
      (:goal (and (at a f3) (at b f1))))""", "p.pddl", domain))


def test_the_tie_breaking_rule_changes_values_and_auto_takes_the_larger():
    task = lift()
    states = reachable(task)
    dist = cost_to_goal(task, states)
    values = {}
    for ties in TIE_BREAKING:
        h = LMCutHeuristic(task, ties=ties)
        values[ties] = [h(s) for s in states]
        assert all(v <= dist[s] for v, s in zip(values[ties], states))
    assert values["fewest-achievers"] != values["most-achievers"]
    auto = LMCutHeuristic(task)
    at_init = {ties: LMCutHeuristic(task, ties=ties)(task.init) for ties in TIE_BREAKING}
    assert auto(task.init) == max(at_init.values())
    assert auto.ties == max(TIE_BREAKING, key=lambda t: (at_init[t], -TIE_BREAKING.index(t)))
    assert auto.evaluations == 1  # the choice itself is not counted


def test_unknown_tie_breaking_lists_the_choices(gripper2):
    with pytest.raises(InputError, match=r"unknown LM-cut tie-breaking 'random'; valid "
                                         r"choices: auto, fewest-achievers, most-achievers"):
        LMCutHeuristic(gripper2, ties="random")
    with pytest.raises(InputError, match=r"unknown LM-cut tie-breaking 'auto'"):
        LMCutTask(gripper2).rank_ties("auto")  # "auto" is the heuristic's choice, not a rule
