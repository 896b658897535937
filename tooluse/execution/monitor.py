"""Execution monitoring on perceived facts: does the rest of the plan still work?

Everything here works on sets of ground atoms, so it checks a plan against
what perception saw, not against the planner's internal state. The replay is
the planner's own (:func:`tooluse.planning.replay.replay`: conditional effects
and derived predicates included), so monitoring and plan validation agree on
what every action does.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from tooluse.atoms import Atom, format_atom
from tooluse.planning import Operator, Task
from tooluse.planning.replay import atom_deriver, branches, replay, successor_atoms

__all__ = ["Check", "check_rest", "expected_after", "fact_diff", "goal_holds", "replan_entry"]


@dataclass(frozen=True)
class Check:
    """Result of replaying the rest of a plan on perceived facts."""

    ok: bool
    failed_index: int | None = None  # index into the replayed operators
    reason: str = ""


def expected_after(op: Operator, facts: frozenset[Atom]) -> frozenset[Atom]:
    """The facts an action should leave, applied to the facts it started from."""
    return successor_atoms(op, facts)


def goal_holds(task: Task, facts: Iterable[Atom]) -> bool:
    facts = frozenset(facts)
    return task.goal <= facts and not (task.negative_goal & facts)


def check_rest(task: Task, ops: Sequence[Operator], facts: frozenset[Atom]) -> Check:
    """Replay ``ops`` from ``facts``: each must apply (any branch of a disjunctive
    precondition), and the goal must hold at the end."""
    table = branches(task)
    result = replay([table.get((op.schema, op.args)) or op for op in ops], facts,
                    derive=atom_deriver(task))
    if result.failed_step is not None:
        op = ops[result.failed_step]
        return Check(False, result.failed_step,
                     f"{op.name} would fail: {' '.join(result.unmet)} not perceived as needed")
    state = result.atoms
    if not goal_holds(task, state):
        missing = sorted(format_atom(a) for a in task.goal - state)
        extra = sorted(format_atom(a) for a in task.negative_goal & state)
        parts = []
        if missing:
            parts.append("missing " + " ".join(missing))
        if extra:
            parts.append("still true " + " ".join(extra))
        return Check(False, len(ops), "the plan would not reach the goal: " + "; ".join(parts))
    return Check(True)


def fact_diff(expected: frozenset[Atom], perceived: frozenset[Atom]) -> tuple[list[str], list[str]]:
    """(expected but not perceived, perceived but not expected), as PDDL strings."""
    missing = sorted(format_atom(a) for a in expected - perceived)
    unexpected = sorted(format_atom(a) for a in perceived - expected)
    return missing, unexpected


def replan_entry(at_step: int, sim_time_s: float, reason: str, predicted: frozenset[Atom],
                 perceived: frozenset[Atom]) -> dict[str, object]:
    """The report's record of a replan (its ``plan`` filled in once one is found)."""
    missing, unexpected = fact_diff(predicted, perceived)
    return {"at_step": at_step, "sim_time_s": sim_time_s, "reason": reason, "facts_missing": missing,
            "facts_unexpected": unexpected, "plan": []}
