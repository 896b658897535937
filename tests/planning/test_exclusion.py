"""Planner knowledge from failed motions: excluded ground actions and `obstructs` facts
(docs/refinement.md)."""

from __future__ import annotations

import pytest

from tooluse.errors import NoPlanFound
from tooluse.planning import ground, make_problem, parse_domain, parse_goal, plan, solve_problem

from .conftest import replay

OBJECTS = {"screw1": "screw", "screw2": "screw", "hole1": "hole", "driver1": "tool",
           "tray1": "spot", "spot1": "spot", "spot2": "spot", "rack1": "rack", "rack2": "rack"}
GOAL = "(and (screwed screw1 hole1) (handempty))"


def problem(domain, extra=()):
    init = [("handempty",), ("at", "screw1", "tray1"), ("at", "screw2", "spot1"),
            ("at", "driver1", "rack1"), ("clear", "spot2"), ("clear", "rack2"),
            ("fits", "driver1", "screw1"), *extra]
    return make_problem(domain, "p", OBJECTS, init, parse_goal(GOAL, domain, OBJECTS))


def names(result):
    return [op.name for op in result.actions]


def test_an_excluded_action_is_never_planned(tooluse_domain):
    _, first = solve_problem(tooluse_domain, problem(tooluse_domain))
    assert "(return-tool driver1 rack1)" in names(first)
    task, second = solve_problem(tooluse_domain, problem(tooluse_domain),
                                 excluded={"(return-tool driver1 rack1)"})
    assert "(return-tool driver1 rack1)" not in names(second)
    assert "(return-tool driver1 rack2)" in names(second)  # the other rack
    assert all(op.name != "(return-tool driver1 rack1)" for op in task.operators)
    replay(task, second)


def test_exclusion_is_case_folded_and_any_domain_works(tooluse_domain):
    text = "(define (domain d) (:predicates (p) (q)) (:action a :effect (p)) " \
           "(:action b :effect (and (p) (q))))"
    domain = parse_domain(text, "d.pddl")
    prob = make_problem(domain, "p", {}, [], parse_goal("(p)", domain, {}))
    _, result = solve_problem(domain, prob, excluded={"(A)"})
    assert names(result) == ["(b)"]
    with pytest.raises(NoPlanFound):
        solve_problem(domain, prob, excluded={"(a)", "( b )"})


def test_an_obstructing_screw_is_moved_away_first(tooluse_domain):
    facts = [("obstructs", "screw2", "hole1")]
    task = ground(tooluse_domain, problem(tooluse_domain, facts))
    result = plan(task)
    steps = names(result)
    assert steps[0] == "(pick screw2 spot1)"
    assert steps[1].startswith("(place screw2 ")
    assert steps.index("(insert screw1 hole1)") > 1
    replay(task, result)


def test_picking_the_obstructing_object_itself_is_allowed(tooluse_domain):
    # screw1 is in the way of the tray it stands in: it can still be taken from it
    task = ground(tooluse_domain, problem(tooluse_domain, [("obstructs", "screw1", "tray1")]))
    assert "(pick screw1 tray1)" in {op.name for op in task.operators}
