"""Shared helpers for the planning tests: data files, loading, plan replay."""

from __future__ import annotations

from pathlib import Path

import pytest

from tooluse.planning import Plan, Task, ground, parse_domain, parse_problem, validate_plan

DATA = Path(__file__).parent / "data"
REPO = Path(__file__).resolve().parents[2]
TOOLUSE_DOMAIN = REPO / "domain" / "tooluse.pddl"


def load_task(domain_file: str, problem_file: str) -> Task:
    """Ground a domain/problem pair from tests/planning/data."""
    domain = parse_domain((DATA / domain_file).read_text(), domain_file)
    problem = parse_problem((DATA / problem_file).read_text(), problem_file, domain)
    return ground(domain, problem)


def replay(task: Task, plan: Plan) -> None:
    """Apply the plan step by step, checking each step against the validator and the
    task's own successor function, and the goal at the end."""
    state = task.init
    steps = []
    for i, op in enumerate(plan.actions):
        assert op in task.applicable(state), f"step {i} {op.name} not applicable"
        state = task.apply(op, state)
        steps.append((op.schema, op.args))
        partial = validate_plan(task, steps)
        # a prefix is valid up to its last step: only the goal may be unmet
        assert partial.failed_step is None, partial.reason
        assert partial.final_atoms - task.static_atoms == task.atoms(state)
    assert task.is_goal(state)
    result = validate_plan(task, steps)
    assert result.valid, result.reason
    assert result.failed_step is None
    assert plan.cost == sum(op.cost for op in plan.actions) == len(plan.actions)


@pytest.fixture
def gripper2() -> Task:
    return load_task("gripper.pddl", "gripper-p2.pddl")


@pytest.fixture
def gripper3() -> Task:
    return load_task("gripper.pddl", "gripper-p3.pddl")


@pytest.fixture
def sussman() -> Task:
    return load_task("blocks-neg.pddl", "blocks-neg-p3.pddl")


@pytest.fixture
def tooluse_domain():
    return parse_domain(TOOLUSE_DOMAIN.read_text(), str(TOOLUSE_DOMAIN))
