"""Monitoring on perceived facts, with operators grounded from a small PDDL domain."""

from __future__ import annotations

import pytest

from tooluse.execution.monitor import check_rest, expected_after, fact_diff, goal_holds
from tooluse.planning import Task, ground, parse_domain, parse_problem, plan, validate_plan
from tooluse.planning.replay import successor_atoms

DOMAIN = """
(define (domain carry)
  (:requirements :typing :negative-preconditions :conditional-effects)
  (:types thing place)
  (:predicates (at ?a - thing ?p - place) (holding ?a - thing) (handempty) (blocked ?p - place)
               (lit ?p - place) (lamp ?a - thing))
  (:action pick :parameters (?a - thing ?p - place)
    :precondition (and (at ?a ?p) (handempty))
    :effect (and (holding ?a) (not (at ?a ?p)) (not (handempty))))
  (:action put :parameters (?a - thing ?p - place)
    :precondition (and (holding ?a) (not (blocked ?p)))
    :effect (and (at ?a ?p) (handempty) (not (holding ?a)) (when (lamp ?a) (lit ?p))))
  (:action smash :parameters (?a - thing)  ; makes (lamp ?a) a fluent, so the when stays
    :precondition (lamp ?a) :effect (not (lamp ?a)))
  (:action block :parameters (?p - place) :effect (blocked ?p)))  ; (blocked ?p) a fluent too
"""
PROBLEM = """
(define (problem carry-1) (:domain carry)
  (:objects a - thing p q - place)
  (:init (at a p) (handempty) (lamp a))
  (:goal (and (at a q) (lit q))))
"""


@pytest.fixture(scope="module")
def task() -> Task:
    domain = parse_domain(DOMAIN, "carry.pddl")
    return ground(domain, parse_problem(PROBLEM, "carry-1.pddl", domain))


def _op(task: Task, name: str):  # type: ignore[no-untyped-def]
    return next(o for o in task.operators if o.name == name)


INIT = frozenset({("at", "a", "p"), ("handempty",), ("lamp", "a")})


def test_expected_after_applies_deletes_then_adds(task: Task) -> None:
    assert expected_after(_op(task, "(pick a p)"), INIT) == frozenset({("holding", "a"), ("lamp", "a")})


def test_expected_after_includes_conditional_effects(task: Task) -> None:
    put = _op(task, "(put a q)")
    held = frozenset({("holding", "a"), ("lamp", "a")})
    assert ("lit", "q") in expected_after(put, held)
    assert ("lit", "q") not in expected_after(put, frozenset({("holding", "a")}))  # not a lamp


def test_a_valid_rest_of_plan_passes(task: Task) -> None:
    pick, put = _op(task, "(pick a p)"), _op(task, "(put a q)")
    assert check_rest(task, [pick, put], INIT).ok
    assert check_rest(task, [put], frozenset({("holding", "a"), ("lamp", "a")})).ok


def test_a_missing_precondition_names_the_action_and_the_fact(task: Task) -> None:
    check = check_rest(task, [_op(task, "(pick a p)"), _op(task, "(put a q)")],
                       frozenset({("handempty",), ("lamp", "a")}))
    assert not check.ok and check.failed_index == 0
    assert "(pick a p)" in check.reason and "(at a p)" in check.reason


def test_a_violated_negative_precondition_is_named(task: Task) -> None:
    check = check_rest(task, [_op(task, "(pick a p)"), _op(task, "(put a q)")],
                       INIT | {("blocked", "q")})
    assert not check.ok and check.failed_index == 1
    assert "(not (blocked q))" in check.reason


def test_a_plan_that_ends_short_of_the_goal_fails(task: Task) -> None:
    check = check_rest(task, [_op(task, "(pick a p)")], INIT)
    assert not check.ok and check.failed_index == 1
    assert "(at a q)" in check.reason


def test_the_goal_needs_the_conditional_effect(task: Task) -> None:
    # without (lamp a) the put does not light q: the rest of the plan no longer reaches the goal
    check = check_rest(task, [_op(task, "(pick a p)"), _op(task, "(put a q)")],
                       INIT - {("lamp", "a")})
    assert not check.ok and check.failed_index == 2 and "missing (lit q)" in check.reason


def test_empty_rest_passes_only_when_the_goal_holds(task: Task) -> None:
    assert check_rest(task, [], frozenset({("at", "a", "q"), ("lit", "q")})).ok
    assert not check_rest(task, [], INIT).ok
    assert not goal_holds(task, INIT)


def test_monitor_and_validator_agree_on_plans_and_broken_plans(task: Task) -> None:
    ops = list(plan(task, "gbfs", "hff").actions)
    init = task.atoms(task.init) | task.static_atoms
    for variant in (ops, ops[:-1], ops[1:], ops[::-1], ops[:1] + ops):
        monitor = check_rest(task, variant, init)
        validator = validate_plan(task, [(op.schema, op.args) for op in variant])
        assert monitor.ok == validator.valid, (monitor.reason, validator.reason)
        expected = validator.failed_step if validator.failed_step is not None else len(variant)
        assert monitor.ok or monitor.failed_index == expected
    atoms = init
    for op in ops:  # the monitor's expectation is the replay's successor
        assert expected_after(op, atoms) == successor_atoms(op, atoms)
        atoms = expected_after(op, atoms)
    assert goal_holds(task, atoms)


def test_fact_diff_lists_both_directions_as_pddl() -> None:
    missing, unexpected = fact_diff(frozenset({("holding", "a")}), frozenset({("handempty",)}))
    assert missing == ["(holding a)"] and unexpected == ["(handempty)"]


def test_a_disjunctive_precondition_is_judged_as_the_task_judges_it() -> None:
    """``(imply (open) ...)`` is compiled into a derived predicate (no operator copies): the
    monitor, on atom sets, must say a step applies exactly when the grounded task does."""
    from tests.planning.conftest import load_task

    briefcase = load_task("briefcase.pddl", "briefcase-p1.pddl")
    names = [o.name for o in briefcase.operators]
    assert len(names) == len(set(names))  # one operator per ground action
    assert briefcase.axioms  # the disjunction became derived facts
    state = briefcase.init
    for op in plan(briefcase, "gbfs", "hff").actions:
        atoms = briefcase.atoms(state) | briefcase.static_atoms
        applies = {o.name for o in briefcase.applicable(state)}
        for other in briefcase.operators:  # each branch, as a plan would name it
            check = check_rest(briefcase, [other], atoms)
            assert (check.failed_index != 0) == (other.name in applies), other.name
        state = briefcase.apply(op, state)
