"""Plans as IPC plan files: one ``(action arg ...)`` per line, then ``; cost = N``.

The plan file is the seam between the symbolic and the geometric layers:
``tooluse plan`` writes it, ``tooluse run`` reads it back.
"""

from __future__ import annotations

from collections.abc import Iterable

from tooluse.errors import PlanFileError

from .pddl.lexer import Token
from .pddl.sexpr import SList, read_sexprs
from .task import Operator

__all__ = ["write_plan", "read_plan", "PlanStep"]

PlanStep = tuple[str, tuple[str, ...]]


def write_plan(actions: Iterable[Operator]) -> str:
    """The IPC text of a plan, ending with ``; cost = N (unit cost)`` (or ``general cost``)."""
    ops = list(actions)
    lines = [op.name for op in ops]
    cost = sum(op.cost for op in ops)
    kind = "unit cost" if all(op.cost == 1 for op in ops) else "general cost"
    lines.append(f"; cost = {cost} ({kind})")
    return "\n".join(lines) + "\n"


def read_plan(text: str, filename: str = "<string>") -> list[PlanStep]:
    """Read an IPC plan: ``[(action, (arg, ...)), ...]``, names lowercased.

    Unbalanced parentheses raise :class:`~tooluse.errors.PDDLSyntaxError`; anything
    that is not a flat ``(name arg ...)`` list raises :class:`PlanFileError`; both
    name ``filename:line:column``.
    """
    steps: list[PlanStep] = []
    for expr in read_sexprs(text, filename):
        if isinstance(expr, Token):
            raise PlanFileError(f"{filename}:{expr.line}:{expr.column}: expected '(' starting an "
                                f"action but found '{expr.text}'")
        assert isinstance(expr, SList)
        if not expr.items:
            raise PlanFileError(f"{filename}:{expr.line}:{expr.column}: empty action '()'")
        for item in expr.items:
            if isinstance(item, SList):
                raise PlanFileError(f"{filename}:{item.line}:{item.column}: expected an action "
                                    f"name or an object but found '('")
        names = [item.text for item in expr.items if isinstance(item, Token)]
        steps.append((names[0], tuple(names[1:])))
    return steps
