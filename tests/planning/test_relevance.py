"""Irrelevant facts are left out of the search space, and nothing else changes."""

from __future__ import annotations

import pytest

from tooluse.planning import Task, ground, parse_domain, parse_problem, plan
from tooluse.planning.relevance import RelevantProblem, relevant_facts, without_irrelevant_facts
from tooluse.planning.search import SearchOptions, breadth_first_search

from .conftest import load_task, replay

#: A courier that records every delivery under a label of its choice (``logged``: never a
#: condition, so irrelevant) and can ring a bell (an action that changes only ``rung``).
DOMAIN = """(define (domain courier) (:requirements :strips :typing)
  (:types place parcel label)
  (:constants home - place)
  (:predicates (at ?p - place) (road ?a ?b - place) (parcel-at ?x - parcel ?p - place)
               (carrying ?x - parcel) (delivered ?x - parcel) (logged ?x - parcel ?l - label)
               (rung))
  (:action drive :parameters (?a ?b - place) :precondition (and (at ?a) (road ?a ?b))
   :effect (and (not (at ?a)) (at ?b)))
  (:action take :parameters (?x - parcel ?p - place)
   :precondition (and (at ?p) (parcel-at ?x ?p))
   :effect (and (not (parcel-at ?x ?p)) (carrying ?x)))
  (:action hand-over :parameters (?x - parcel ?l - label)
   :precondition (and (at home) (carrying ?x))
   :effect (and (not (carrying ?x)) (delivered ?x) (logged ?x ?l)))
  (:action ring :parameters () :precondition (at home) :effect (rung)))"""

PROBLEM = """(define (problem two) (:domain courier)
  (:objects depot - place p1 p2 - parcel l1 l2 l3 - label)
  (:init (at depot) (road depot home) (road home depot) (parcel-at p1 depot)
         (parcel-at p2 depot))
  (:goal (and (delivered p1) (delivered p2))))"""


@pytest.fixture
def courier() -> Task:
    domain = parse_domain(DOMAIN, "courier.pddl")
    return ground(domain, parse_problem(PROBLEM, "two.pddl", domain))


def names(task: Task, mask: int) -> set[str]:
    return {f[0] for i, f in enumerate(task.facts) if mask >> i & 1}


def reachable(problem) -> int:
    seen, todo = {problem.initial_state}, [problem.initial_state]
    while todo:
        for _op, succ in problem.successors(todo.pop()):
            if succ not in seen:
                seen.add(succ)
                todo.append(succ)
    return len(seen)


def test_facts_that_are_never_a_condition_are_irrelevant(courier):
    relevant = relevant_facts(courier)
    assert names(courier, relevant) == {"at", "parcel-at", "carrying", "delivered"}
    problem = without_irrelevant_facts(courier)
    assert isinstance(problem, RelevantProblem)
    # ringing the bell changes nothing relevant: never applied
    home = next(s for _op, s in problem.successors(problem.initial_state))
    assert "ring" in {op.schema for op in courier.applicable(home)}
    assert "ring" not in {op.schema for op in problem.applicable(home)}
    # one state per delivery, not one per label and bell
    assert reachable(problem) < reachable(courier) / 4


def test_a_task_whose_facts_all_matter_is_searched_as_it_is(gripper2):
    assert without_irrelevant_facts(gripper2) is gripper2


CASES = [("gripper.pddl", "gripper-p2.pddl"), ("blocks-neg.pddl", "blocks-neg-p3.pddl"),
         ("briefcase.pddl", "briefcase-p1.pddl"), ("network-derived.pddl",
                                                   "network-derived-p1.pddl"),
         ("roads-costs.pddl", "roads-costs-p1.pddl"), ("ferry-crlf.pddl", "ferry-crlf-p1.pddl")]


@pytest.mark.parametrize("files", CASES, ids=[p for _, p in CASES])
def test_shortest_plans_keep_their_length(files):
    task = load_task(*files)
    full = breadth_first_search(task, None, SearchOptions())
    reduced = breadth_first_search(without_irrelevant_facts(task), None, SearchOptions())
    assert full.path is not None and reduced.path is not None
    assert len(reduced.path) == len(full.path)


def test_plans_found_without_irrelevant_facts_are_plans_of_the_task(courier):
    for config in ("lama-first", "ff", "optimal", "ucs"):
        result = plan(courier, config=config)
        replay(courier, result)
        # take, take, drive, hand-over, hand-over: the bell is never rung
        assert len(result.actions) == 5, config
        assert "ring" not in {op.schema for op in result.actions}


@pytest.mark.parametrize("name, pruned", [("airport-adl", True), ("psr-middle", True),
                                          ("optical-telegraphs", False)])
def test_basic_successor_then_derived_facts_is_the_successor(name, pruned):
    """``complete(s, apply_basic(op, s)) == apply(op, s)`` along random walks on public
    ADL tasks with derived predicates (the lazy search relies on it)."""
    import random
    from pathlib import Path

    folder = Path(__file__).resolve().parents[2] / "tools" / "data" / "adl" / name
    domain = parse_domain((folder / "domain.pddl").read_text(), "domain.pddl")
    task = ground(domain, parse_problem((folder / "task02.pddl").read_text(), "p", domain))
    assert task.axiom_layers
    problem = without_irrelevant_facts(task)
    assert isinstance(problem, RelevantProblem) == pruned
    rng = random.Random(5)
    state, steps = problem.initial_state, 0
    while steps < 300:
        ops = problem.applicable(state)
        if not ops:
            state = problem.initial_state
            continue
        op = rng.choice(ops)
        succ = problem.apply(op, state)
        assert problem.complete(state, problem.apply_basic(op, state)) == succ
        state, steps = succ, steps + 1
