"""User goals, programmatic problems, and writing problems back to PDDL."""

from __future__ import annotations

import pytest

from tooluse.errors import PDDLSemanticError, PDDLSyntaxError, UnknownName
from tooluse.planning import (ProblemDefinitionError, ground, make_problem, parse_domain,
                              parse_goal, parse_problem, write_problem)
from tooluse.planning.pddl.ast import And, AtomFormula, Not

from .conftest import DATA

OBJECTS = {"screw1": "screw", "screw2": "screw", "hole1": "hole", "driver1": "tool",
           "spot1": "region", "rack1": "rack"}
INIT = [("handempty",), ("at", "screw1", "spot1"), ("at", "screw2", "spot1"),
        ("at", "driver1", "rack1"), ("fits", "driver1", "screw1")]


def test_parse_goal_builds_the_formula(tooluse_domain):
    goal = parse_goal("(and (screwed screw1 hole1) (not (holding driver1)) (handempty))",
                      tooluse_domain, OBJECTS)
    assert goal == And((AtomFormula("screwed", ("screw1", "hole1")),
                        Not(AtomFormula("holding", ("driver1",))), AtomFormula("handempty", ())))
    assert parse_goal("(HandEmpty)", tooluse_domain, OBJECTS) == AtomFormula("handempty", ())


def test_goal_unknown_object_lists_objects(tooluse_domain):
    with pytest.raises(UnknownName) as info:
        parse_goal("(and (screwed screw9 hole1))", tooluse_domain, OBJECTS, source="cli goal")
    err = info.value
    assert err.kind == "object" and err.name == "screw9"
    assert err.available == sorted(OBJECTS)
    assert str(err) == ("cli goal:1:15: unknown object 'screw9' in goal; valid choices: driver1, "
                        "hole1, rack1, screw1, screw2, spot1")
    assert (err.file, err.line, err.column) == ("cli goal", 1, 15)


def test_goal_unknown_predicate_lists_predicates(tooluse_domain):
    with pytest.raises(UnknownName) as info:
        parse_goal("(and (scrwed screw1 hole1))", tooluse_domain, OBJECTS)
    choices = sorted(tooluse_domain.predicates)
    assert {"screwed", "holding", "at", "handempty"} <= set(choices)
    assert str(info.value) == (f"goal:1:7: unknown predicate 'scrwed' in goal; valid choices: "
                               f"{', '.join(choices)}")
    assert info.value.available == choices


def test_goal_wrong_type_names_expected_type_and_its_objects(tooluse_domain):
    with pytest.raises(PDDLSemanticError, match=r"^goal:1:10: argument 1 of \(screwed \?s - screw "
                                                r"\?h - hole\) must be of type screw, but 'hole1' "
                                                r"is of type hole \(objects of type screw: screw1, "
                                                r"screw2\)"):
        parse_goal("(screwed hole1 hole1)", tooluse_domain, OBJECTS)


def test_goal_wrong_arity(tooluse_domain):
    with pytest.raises(PDDLSemanticError, match=r"^goal:1:6: predicate 'screwed' takes 2 arguments"):
        parse_goal("(and (screwed screw1))", tooluse_domain, OBJECTS)


@pytest.mark.parametrize("text,pattern", [
    ("(and (screwed screw1 hole1)", r"^goal:1:28: expected '\)' but found end of file"),
    ("(screwed screw1 hole1))", r"^goal:1:23: unexpected '\)'"),
    ("screwed", r"^goal:1:1: expected '\(' starting a formula but found 'screwed'"),
    ("", r"^goal:1:1: expected a goal"),
    ("(handempty) (handempty)", r"^goal:1:13: expected one goal formula"),
])
def test_goal_syntax_errors(tooluse_domain, text, pattern):
    with pytest.raises(PDDLSyntaxError, match=pattern):
        parse_goal(text, tooluse_domain, OBJECTS)


def test_make_problem_validates(tooluse_domain):
    goal = parse_goal("(screwed screw1 hole1)", tooluse_domain, OBJECTS)
    with pytest.raises(UnknownName, match=r"unknown type 'screww'; valid choices: hole, movable"):
        make_problem(tooluse_domain, "p", {"s": "screww"}, [], goal)
    with pytest.raises(UnknownName, match=r"unknown predicate 'hold'"):
        make_problem(tooluse_domain, "p", OBJECTS, INIT + [("hold", "screw1")], goal)
    with pytest.raises(UnknownName, match=r"unknown object 'spot2'"):
        make_problem(tooluse_domain, "p", OBJECTS, [("at", "screw1", "spot2")], goal)
    with pytest.raises(ProblemDefinitionError, match=r"takes 2 arguments"):
        make_problem(tooluse_domain, "p", OBJECTS, [("at", "screw1")], goal)
    with pytest.raises(ProblemDefinitionError, match=r"must be of type region, but 'hole1' is of "
                                                     r"type hole \(objects of type region: rack1, spot1\)"):
        make_problem(tooluse_domain, "p", OBJECTS, [("at", "screw1", "hole1")], goal)
    with pytest.raises(ProblemDefinitionError, match=r"invalid object name 'my screw'"):
        make_problem(tooluse_domain, "p", {"my screw": "screw"}, [], goal)


def same_ground_task(a, b) -> None:
    assert a.facts == b.facts
    assert a.init == b.init
    assert a.goal == b.goal and a.negative_goal == b.negative_goal
    assert [(o.name, o.preconditions, o.add_effects, o.del_effects, o.negative_preconditions)
            for o in a.operators] == [(o.name, o.preconditions, o.add_effects, o.del_effects,
                                       o.negative_preconditions) for o in b.operators]
    assert a.static_atoms == b.static_atoms


def test_write_problem_round_trip(tooluse_domain):
    goal = parse_goal("(and (screwed screw1 hole1) (not (holding screw2)) (at driver1 rack1))",
                      tooluse_domain, OBJECTS)
    problem = make_problem(tooluse_domain, "Round-Trip", OBJECTS, INIT, goal)
    text = write_problem(problem)
    again = parse_problem(text, "written.pddl", tooluse_domain)
    assert again.name == "round-trip"
    assert again.objects == problem.objects and again.init == problem.init
    assert again.goal == problem.goal
    assert write_problem(again) == text
    same_ground_task(ground(tooluse_domain, problem), ground(tooluse_domain, again))


def test_write_problem_round_trip_of_parsed_files():
    domain = parse_domain((DATA / "blocks-neg.pddl").read_text())
    problem = parse_problem((DATA / "blocks-neg-p3.pddl").read_text(), "p3", domain)
    again = parse_problem(write_problem(problem), "again", domain)
    same_ground_task(ground(domain, problem), ground(domain, again))
