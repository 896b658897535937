"""The project's own domain (domain/tooluse.pddl): screw driving plans."""

from __future__ import annotations

import pytest

from tooluse.planning import ground, make_problem, parse_goal, plan, validate_plan, write_problem

from .conftest import replay


def spot_type(domain) -> str:
    return "spot" if "spot" in domain.types else "place"


def one_screw_task(domain):
    objects = {"screw1": "screw", "hole1": "hole", "driver1": "tool", "spot1": spot_type(domain),
               "rack1": "rack"}
    init = [("handempty",), ("at", "screw1", "spot1"), ("at", "driver1", "rack1"),
            ("fits", "driver1", "screw1")]
    goal = parse_goal("(and (screwed screw1 hole1) (at driver1 rack1) (handempty))", domain,
                      objects)
    return ground(domain, make_problem(domain, "one-screw", objects, init, goal))


EXPECTED = ["(pick screw1 spot1)", "(insert screw1 hole1)", "(release screw1 hole1)",
            "(grasp-tool driver1 rack1)", "(engage driver1 screw1 hole1)",
            "(drive driver1 screw1 hole1)", "(disengage driver1 screw1)",
            "(return-tool driver1 rack1)"]


def test_one_screw_gives_the_expected_eight_actions(tooluse_domain):
    task = one_screw_task(tooluse_domain)
    result = plan(task)  # default: gbfs + hff
    assert [op.name for op in result.actions] == EXPECTED
    assert result.cost == 8
    replay(task, result)


@pytest.mark.parametrize("search,heuristic", [("bfs", "blind"), ("astar", "hmax"),
                                              ("lazy-gbfs", "hff"), ("wastar", "hadd")])
def test_one_screw_is_optimal_at_eight(tooluse_domain, search, heuristic):
    task = one_screw_task(tooluse_domain)
    result = plan(task, search, heuristic)
    assert len(result.actions) == 8
    replay(task, result)


def three_screw_task(domain):
    spot = spot_type(domain)
    objects = {"screw1": "screw", "screw2": "screw", "screw3": "screw", "hole1": "hole",
               "hole2": "hole", "hole3": "hole", "phillips": "tool", "torx": "tool",
               "tray": spot, "rack1": "rack", "rack2": "rack"}
    init = [("handempty",), ("at", "phillips", "rack1"), ("at", "torx", "rack2"),
            ("fits", "phillips", "screw1"), ("fits", "torx", "screw2"),
            ("fits", "phillips", "screw3")]
    init += [("at", f"screw{i}", "tray") for i in (1, 2, 3)]
    goal = parse_goal("(and (screwed screw1 hole1) (screwed screw2 hole2) (screwed screw3 hole3)"
                      " (at phillips rack1) (at torx rack2) (handempty))", domain, objects)
    return ground(domain, make_problem(domain, "three-screws", objects, init, goal))


@pytest.mark.parametrize("search", ["gbfs", "lazy-gbfs", "wastar"])
def test_three_screws_use_fitting_tools(tooluse_domain, search):
    task = three_screw_task(tooluse_domain)
    result = plan(task, search, "hff")
    replay(task, result)
    drives = [op for op in result.actions if op.schema == "drive"]
    assert sorted((op.args[1], op.args[2]) for op in drives) == [
        ("screw1", "hole1"), ("screw2", "hole2"), ("screw3", "hole3")]
    for op in drives:
        tool, screw, _hole = op.args
        assert ("fits", tool, screw) in task.static_atoms, op.name
    assert {op.args[0] for op in drives} == {"phillips", "torx"}
    # no operator of the task drives a screw with a tool that does not fit it
    for op in task.operators:
        if op.schema in ("engage", "drive"):
            assert ("fits", op.args[0], op.args[1]) in task.static_atoms


def test_problem_text_is_readable_by_the_parser(tooluse_domain):
    from tooluse.planning import parse_problem
    task = three_screw_task(tooluse_domain)
    again = parse_problem(write_problem(task.problem), "three.pddl", tooluse_domain)
    assert ground(tooluse_domain, again).facts == task.facts


def test_unfitting_tool_makes_the_goal_unreachable(tooluse_domain):
    from tooluse.errors import NoPlanFound
    objects = {"screw1": "screw", "hole1": "hole", "driver1": "tool", "rack1": "rack",
               "spot1": spot_type(tooluse_domain)}
    init = [("handempty",), ("at", "screw1", "spot1"), ("at", "driver1", "rack1")]
    goal = parse_goal("(screwed screw1 hole1)", tooluse_domain, objects)
    task = ground(tooluse_domain, make_problem(tooluse_domain, "nofit", objects, init, goal))
    with pytest.raises(NoPlanFound, match=r"goal fact \(screwed screw1 hole1\) is unreachable "
                                          r"even ignoring delete effects"):
        plan(task)
    assert validate_plan(task, []).reason.endswith("unmet goal fact (screwed screw1 hole1)")
