"""Execution monitoring on perceived facts: does the rest of the plan still work?

Everything here works on sets of ground atoms, so it checks a plan against
what perception saw, not against the planner's internal state. Static facts
(``fits``) are part of what perception reports, so they are checked too.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from tooluse.planning import format_atom

__all__ = ["Check", "check_rest", "expected_after", "fact_diff", "goal_holds"]

Atom = tuple[str, ...]


@dataclass(frozen=True)
class Check:
    """Result of replaying the rest of a plan on perceived facts."""

    ok: bool
    failed_index: int | None = None  # index into the replayed operators
    reason: str = ""


def applicable(op, facts: frozenset[Atom]) -> list[str]:  # type: ignore[no-untyped-def]
    """The preconditions of ``op`` that ``facts`` violate (empty when it applies)."""
    bad = [format_atom(a) for a in sorted(op.preconditions) if a not in facts]
    bad += ["(not " + format_atom(a) + ")" for a in sorted(op.negative_preconditions) if a in facts]
    return bad


def expected_after(op, facts: frozenset[Atom]) -> frozenset[Atom]:  # type: ignore[no-untyped-def]
    """The facts an action should leave, applied to the facts it started from."""
    return frozenset((facts - op.del_effects) | op.add_effects)


def goal_holds(task, facts: Iterable[Atom]) -> bool:  # type: ignore[no-untyped-def]
    facts = frozenset(facts)
    return task.goal <= facts and not (task.negative_goal & facts)


def check_rest(task, ops: Sequence, facts: frozenset[Atom]) -> Check:  # type: ignore[no-untyped-def]
    """Replay ``ops`` from ``facts``: each must apply, and the goal must hold at the end."""
    state = facts
    for i, op in enumerate(ops):
        bad = applicable(op, state)
        if bad:
            return Check(False, i, f"{op.name} would fail: {' '.join(bad)} not perceived as needed")
        state = expected_after(op, state)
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
