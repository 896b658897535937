"""The one replay on atom sets agrees with search's successor function and the validator,
conditional effects and derived predicates included."""

from __future__ import annotations

import random

import pytest

from tooluse.errors import PlanFileError
from tooluse.planning import operators_of, plan, validate_plan
from tooluse.planning.replay import Replay, atom_deriver, replay, successor_atoms

from .conftest import load_task

TASKS = {
    "briefcase": ("briefcase.pddl", "briefcase-p1.pddl"),  # forall + when effects
    "network": ("network-derived.pddl", "network-derived-p1.pddl"),  # derived predicates
    "gripper": ("gripper.pddl", "gripper-p2.pddl"),  # plain STRIPS
    "blocks-neg": ("blocks-neg.pddl", "blocks-neg-p3.pddl"),  # negative preconditions
}


@pytest.mark.parametrize("name", sorted(TASKS))
def test_replay_matches_the_search_successor_on_random_walks(name: str) -> None:
    task = load_task(*TASKS[name])
    derive = atom_deriver(task)
    rng = random.Random(0)
    conditional_fired = False
    for _walk in range(5):
        state = task.init
        atoms = task.atoms(state) | task.static_atoms
        for _step in range(25):
            applicable = task.applicable(state)
            # every operator's own precondition test on atoms agrees with the bit masks
            # (by identity: the branches of a disjunctive precondition are equal operators)
            ids = {id(o) for o in applicable}
            for op in task.operators:
                assert (not op.unmet(atoms)) == (id(op) in ids), op.name
            if not applicable:
                break
            op = rng.choice(applicable)
            succ = task.apply(op, state)
            after = derive(successor_atoms(op, atoms))
            assert after - task.static_atoms == task.atoms(succ), op.name
            plain = (atoms - op.del_effects) | op.add_effects
            conditional_fired |= derive(plain) != after
            state, atoms = succ, after
    if name == "briefcase":
        assert conditional_fired  # the walks did exercise a `when` effect


@pytest.mark.parametrize("name", sorted(TASKS))
def test_replay_of_operators_and_validation_of_schemas_agree(name: str) -> None:
    task = load_task(*TASKS[name])
    ops = list(plan(task, "gbfs", "hff").actions)
    init = task.atoms(task.init) | task.static_atoms
    derive = atom_deriver(task)
    for variant in (ops, ops[:-1], ops[1:], ops[::-1], ops[:1] + ops):
        mine = replay(variant, init, derive=derive)
        validator = validate_plan(task, [(op.schema, op.args) for op in variant])
        assert mine.failed_step == validator.failed_step, validator.reason
        assert mine.atoms == validator.final_atoms
        if mine.failed_step is None:
            assert mine.cost == validator.cost or not validator.valid


def test_replay_stops_at_the_first_failing_step_and_names_its_precondition() -> None:
    task = load_task(*TASKS["gripper"])
    ops = list(plan(task, "gbfs", "hff").actions)
    init = task.atoms(task.init) | task.static_atoms
    after_first = successor_atoms(ops[0], init)
    bad = next(op for op in ops if op.unmet(after_first))
    result = replay([ops[0], bad, ops[0]], init)
    assert isinstance(result, Replay) and result.failed_step == 1 and not result.ok
    assert result.unmet == tuple(bad.unmet(after_first)) and result.unmet
    assert result.atoms == after_first and result.cost == ops[0].cost


def test_unknown_perceived_atoms_are_carried_through() -> None:
    task = load_task(*TASKS["gripper"])
    op = list(plan(task, "gbfs", "hff").actions)[0]
    init = task.atoms(task.init) | task.static_atoms
    stray = ("dust", "on", "table")
    assert stray in successor_atoms(op, init | {stray})


@pytest.mark.parametrize("name", sorted(TASKS))
def test_operators_of_a_plan_file_are_the_applicable_ones(name: str) -> None:
    task = load_task(*TASKS[name])
    ops = plan(task, "gbfs", "hff").actions
    found = operators_of(task, [(op.schema.upper(), op.args) for op in ops])
    assert found == ops
    state = task.init
    for op in found:  # the branch chosen (of a disjunctive precondition) applies, by identity
        assert any(o is op for o in task.applicable(state)), op.name
        state = task.apply(op, state)
    assert task.is_goal(state)
    with pytest.raises(PlanFileError, match=r"step 0 \(no-such-action\): no action of the"):
        operators_of(task, [("no-such-action", ())])
    init = atom_deriver(task)(task.atoms(task.init) | task.static_atoms)
    # a step that cannot come first: no branch of its precondition holds initially
    late = next(op for op in ops if all(o.unmet(init) for o in task.operators if o == op))
    with pytest.raises(PlanFileError, match=rf"step 0 \({late.schema} .*\): no action of the"):
        operators_of(task, [(late.schema, late.args)])
