"""IPC plan files and plan validation straight from the schemas."""

from __future__ import annotations

import pytest

from tooluse.errors import PDDLSyntaxError, PlanFileError
from tooluse.planning import plan, read_plan, validate_plan, write_plan

from .conftest import load_task


def test_write_read_round_trip(gripper2):
    result = plan(gripper2, "bfs")
    text = write_plan(result.actions)
    lines = text.strip().split("\n")
    assert lines[-1] == "; cost = 5 (unit cost)"
    assert lines[:-1] == [op.name for op in result.actions]
    steps = read_plan(text, "plan.txt")
    assert steps == [(op.schema, op.args) for op in result.actions]
    assert validate_plan(gripper2, steps).valid


def test_read_plan_is_lenient_on_case_and_comments():
    assert read_plan("; a comment\n(PICK Ball1 rooma left)\n\n(move rooma roomb) ; go\n") == [
        ("pick", ("ball1", "rooma", "left")), ("move", ("rooma", "roomb"))]
    assert read_plan("") == []


@pytest.mark.parametrize("text,error,pattern", [
    ("(move a b)\n(pick x", PDDLSyntaxError, r"^p.plan:2:8: expected '\)' but found end of file"),
    ("(move a b))", PDDLSyntaxError, r"^p.plan:1:11: unexpected '\)'"),
    ("(move a b)\n  pick x", PlanFileError, r"^p.plan:2:3: expected '\(' starting an action but "
                                            r"found 'pick'"),
    ("(move a b)\n()", PlanFileError, r"^p.plan:2:1: empty action"),
    ("(move (a) b)", PlanFileError, r"^p.plan:1:7: expected an action name or an object"),
])
def test_read_plan_errors(text, error, pattern):
    with pytest.raises(error, match=pattern):
        read_plan(text, "p.plan")


def test_validate_reports_the_failing_step_and_precondition(gripper2):
    steps = [("pick", ("ball1", "rooma", "left")), ("drop", ("ball1", "roomb", "left"))]
    result = validate_plan(gripper2, steps)
    assert not result.valid and result.failed_step == 1
    assert result.reason == ("step 1 (drop ball1 roomb left): precondition (at-robby roomb) is "
                             "not satisfied")
    assert ("carry", "ball1", "left") in result.final_atoms


def test_validate_reports_unmet_goal(gripper2):
    result = validate_plan(gripper2, [("move", ("rooma", "roomb"))])
    assert not result.valid and result.failed_step is None
    assert result.reason == ("after 1 steps the goal is not reached: unmet goal facts "
                             "(at ball1 roomb), (at ball2 roomb)")
    assert ("at-robby", "roomb") in result.final_atoms


@pytest.mark.parametrize("step,pattern", [
    (("fly", ("rooma",)), r"step 0 \(fly rooma\): unknown action 'fly'; valid choices: drop, "
                          r"move, pick"),
    (("move", ("rooma",)), r"step 0 \(move rooma\): action 'move' takes 2 arguments"),
    (("move", ("rooma", "roomc")), r"unknown object 'roomc'"),
    (("move", ("rooma", "left")), r"argument 2 'left' is of type gripper but \?to must be of "
                                  r"type room"),
])
def test_validate_rejects_bad_steps(gripper2, step, pattern):
    result = validate_plan(gripper2, [step])
    assert not result.valid and result.failed_step == 0
    assert result.final_atoms == gripper2.problem.init
    import re
    assert re.search(pattern, result.reason), result.reason


def test_validate_checks_actions_pruned_at_grounding(tooluse_domain):
    """(engage driver2 screw1 hole1) is never grounded (driver2 does not fit screw1); the
    validator still instantiates the schema and names the static precondition that fails."""
    from tooluse.planning import ground, make_problem, parse_goal
    objects = {"screw1": "screw", "hole1": "hole", "driver1": "tool", "driver2": "tool",
               "spot1": "region", "rack1": "rack"}
    init = [("handempty",), ("at", "screw1", "spot1"), ("at", "driver1", "rack1"),
            ("at", "driver2", "rack1"), ("fits", "driver1", "screw1")]
    goal = parse_goal("(screwed screw1 hole1)", tooluse_domain, objects)
    task = ground(tooluse_domain, make_problem(tooluse_domain, "p", objects, init, goal))
    names = {op.name for op in task.operators}
    assert "(engage driver2 screw1 hole1)" not in names
    assert "(drive driver2 screw1 hole1)" not in names
    prefix = [("pick", ("screw1", "spot1")), ("insert", ("screw1", "hole1")),
              ("release", ("screw1", "hole1")), ("grasp-tool", ("driver2", "rack1"))]
    result = validate_plan(task, prefix + [("engage", ("driver2", "screw1", "hole1"))])
    assert result.failed_step == 4
    assert result.reason == ("step 4 (engage driver2 screw1 hole1): precondition "
                             "(fits driver2 screw1) is not satisfied")
    result = validate_plan(task, prefix + [("drive", ("driver2", "screw1", "hole1"))])
    assert result.reason == ("step 4 (drive driver2 screw1 hole1): precondition "
                             "(engaged driver2 screw1) is not satisfied")
    # a negative precondition: insert into an occupied hole
    result = validate_plan(task, prefix[:2] + [("insert", ("screw1", "hole1"))])
    assert result.reason == ("step 2 (insert screw1 hole1): precondition (not (occupied hole1)) "
                             "is not satisfied")


def test_validate_checks_equality():
    task = load_task("blocks-neg.pddl", "blocks-neg-p3.pddl")
    steps = [("unstack", ("c", "a")), ("stack", ("c", "c"))]
    result = validate_plan(task, steps)
    assert result.failed_step == 1
    assert "(not (= c c))" in result.reason
