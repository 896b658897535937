"""Grounding: reachability, static pruning, types, constants, negative preconditions."""

from __future__ import annotations

import pytest

from tooluse.errors import UnknownName
from tooluse.planning import ground, make_problem, parse_goal

from .conftest import load_task


def test_gripper_counts(gripper2):
    # facts: at-robby x2, at x4, free x2, carry x4; ops: move x2 (the self-loops
    # move rooma rooma / roomb roomb change nothing and are dropped), pick x8, drop x8
    assert len(gripper2.facts) == 12
    assert len(gripper2.operators) == 18
    assert sorted(gripper2.atoms(gripper2.init)) == [
        ("at", "ball1", "rooma"), ("at", "ball2", "rooma"), ("at-robby", "rooma"),
        ("free", "left"), ("free", "right")]
    assert gripper2.goal == {("at", "ball1", "roomb"), ("at", "ball2", "roomb")}


def test_operators_are_sorted_values(gripper2):
    names = [(op.schema, op.args) for op in gripper2.operators]
    assert names == sorted(names)
    op = next(o for o in gripper2.operators if o.name == "(pick ball1 rooma left)")
    assert op.preconditions == {("at", "ball1", "rooma"), ("at-robby", "rooma"), ("free", "left")}
    assert op.add_effects == {("carry", "ball1", "left")}
    assert op.del_effects == {("at", "ball1", "rooma"), ("free", "left")}
    assert op.cost == 1 and hash(op) == hash(type(op)("pick", ("ball1", "rooma", "left")))


def test_apply_and_applicable(gripper2):
    init = gripper2.init
    applicable = {op.name for op in gripper2.applicable(init)}
    assert "(pick ball1 rooma left)" in applicable
    assert "(drop ball1 rooma left)" not in applicable
    op = next(o for o in gripper2.operators if o.name == "(pick ball1 rooma left)")
    after = gripper2.atoms(gripper2.apply(op, init))
    assert after == (gripper2.atoms(init) - {("at", "ball1", "rooma"), ("free", "left")}) | {
        ("carry", "ball1", "left")}
    assert gripper2.state_from_atoms(after) == gripper2.apply(op, init)


def test_state_from_unknown_atom_raises(gripper2):
    with pytest.raises(UnknownName, match=r"unknown fact '\(at ball9 rooma\)'"):
        gripper2.state_from_atoms([("at", "ball9", "rooma")])


def test_constants_equality_and_negative_preconditions(sussman):
    names = {op.name for op in sussman.operators}
    assert not any(n.startswith("(unstack table") for n in names)  # (not (= ?x table))
    assert "(stack a a)" not in names  # (not (= ?x ?y))
    stack = next(o for o in sussman.operators if o.name == "(stack a b)")
    assert stack.negative_preconditions == {("covered", "b")}


def test_static_facts_are_checked_and_removed(tooluse_domain):
    objects = {"s1": "screw", "s2": "screw", "h1": "hole", "t1": "tool", "t2": "tool",
               "r1": "rack"}
    init = [("handempty",), ("at", "s1", "r1"), ("at", "s2", "r1"), ("at", "t1", "r1"),
            ("at", "t2", "r1"), ("fits", "t1", "s1"), ("fits", "t2", "s2")]
    goal = parse_goal("(and (screwed s1 h1))", tooluse_domain, objects)
    task = ground(tooluse_domain, make_problem(tooluse_domain, "p", objects, init, goal))
    assert ("fits", "t1", "s1") in task.static_atoms
    assert not any(f[0] == "fits" for f in task.facts)
    engages = sorted(op.name for op in task.operators if op.schema == "engage")
    assert engages == ["(engage t1 s1 h1)", "(engage t2 s2 h1)"]
    assert all(not any(a[0] == "fits" for a in op.preconditions) for op in task.operators)
    # (in-use s1) is ill-typed, so never true: the negative precondition is dropped
    for op in task.operators:
        assert ("in-use", "s1") not in op.negative_preconditions
    insert = next(op for op in task.operators if op.name == "(insert s1 h1)")
    assert ("occupied", "h1") in insert.negative_preconditions


def test_unreachable_operators_are_not_built():
    task = load_task("locks.pddl", "locks-unreachable.pddl")
    assert [op.name for op in task.operators] == ["(use k1 l1)"]
    assert ("open", "l2") in task.facts and task.fact_index(("open", "l2")) is not None


def test_subtypes_ground_parameters_of_supertypes(tooluse_domain):
    objects = {"s1": "screw", "t1": "tool", "r1": "rack"}
    goal = parse_goal("(holding t1)", tooluse_domain, objects)
    task = ground(tooluse_domain, make_problem(tooluse_domain, "p", objects,
                                               [("handempty",), ("at", "t1", "r1")], goal))
    assert "(grasp-tool t1 r1)" in {op.name for op in task.operators}
    assert not any(op.schema == "pick" for op in task.operators)  # s1 is nowhere


def test_operators_that_change_no_state_are_dropped_but_still_validate(gripper2):
    from tooluse.planning import validate_plan
    moves = sorted(op.name for op in gripper2.operators if op.schema == "move")
    assert moves == ["(move rooma roomb)", "(move roomb rooma)"]
    # A plan that uses the dropped self-loop is still a valid PDDL plan.
    steps = [("move", ("rooma", "rooma")), ("pick", ("ball1", "rooma", "left")),
             ("pick", ("ball2", "rooma", "right")), ("move", ("rooma", "roomb")),
             ("drop", ("ball1", "roomb", "left")), ("drop", ("ball2", "roomb", "right"))]
    assert validate_plan(gripper2, steps).valid


def test_bits_lists_the_set_bits_of_small_and_large_masks() -> None:
    import random

    from tooluse.planning.task import bits

    rng = random.Random(3)
    assert bits(0) == [] and bits(1) == [0] and bits(1 << 500) == [500]
    for width, count in [(8, 3), (64, 16), (64, 17), (300, 5), (300, 200), (5000, 40)]:
        for _ in range(50):
            chosen = sorted(rng.sample(range(width), count))
            assert bits(sum(1 << i for i in chosen)) == chosen
