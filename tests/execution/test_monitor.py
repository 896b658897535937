"""Monitoring on perceived facts, with hand-made operators."""

from __future__ import annotations

from dataclasses import dataclass

from tooluse.execution.monitor import check_rest, expected_after, fact_diff, goal_holds


@dataclass(frozen=True)
class Op:
    name: str
    preconditions: frozenset
    add_effects: frozenset
    del_effects: frozenset
    negative_preconditions: frozenset = frozenset()


@dataclass(frozen=True)
class Task:
    goal: frozenset
    negative_goal: frozenset = frozenset()


PICK = Op("(pick a p)", frozenset({("at", "a", "p"), ("handempty",)}), frozenset({("holding", "a")}),
          frozenset({("at", "a", "p"), ("handempty",)}))
PUT = Op("(put a q)", frozenset({("holding", "a")}), frozenset({("at", "a", "q"), ("handempty",)}),
         frozenset({("holding", "a")}), negative_preconditions=frozenset({("blocked", "q")}))
TASK = Task(frozenset({("at", "a", "q")}))
INIT = frozenset({("at", "a", "p"), ("handempty",)})


def test_expected_after_applies_deletes_then_adds() -> None:
    assert expected_after(PICK, INIT) == frozenset({("holding", "a")})


def test_a_valid_rest_of_plan_passes() -> None:
    assert check_rest(TASK, [PICK, PUT], INIT).ok
    assert check_rest(TASK, [PUT], frozenset({("holding", "a")})).ok


def test_a_missing_precondition_names_the_action_and_the_fact() -> None:
    check = check_rest(TASK, [PICK, PUT], frozenset({("handempty",)}))
    assert not check.ok and check.failed_index == 0
    assert "(pick a p)" in check.reason and "(at a p)" in check.reason


def test_a_violated_negative_precondition_is_named() -> None:
    check = check_rest(TASK, [PICK, PUT], INIT | {("blocked", "q")})
    assert not check.ok and check.failed_index == 1
    assert "(not (blocked q))" in check.reason


def test_a_plan_that_ends_short_of_the_goal_fails() -> None:
    check = check_rest(TASK, [PICK], INIT)
    assert not check.ok and check.failed_index == 1
    assert "(at a q)" in check.reason


def test_empty_rest_passes_only_when_the_goal_holds() -> None:
    assert check_rest(TASK, [], frozenset({("at", "a", "q")})).ok
    assert not check_rest(TASK, [], INIT).ok
    assert not goal_holds(Task(frozenset(), frozenset({("handempty",)})), INIT)


def test_fact_diff_lists_both_directions_as_pddl() -> None:
    missing, unexpected = fact_diff(frozenset({("holding", "a")}), frozenset({("handempty",)}))
    assert missing == ["(holding a)"] and unexpected == ["(handempty)"]
