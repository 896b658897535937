"""Planning-specific subclasses of the :mod:`tooluse.errors` hierarchy.

They add no new exit codes: each one *is* one of the classes of
:mod:`tooluse.errors` (so ``except UnknownName`` and ``except PDDLSemanticError``
both catch :class:`UnknownPDDLName`), with extra attributes for callers.
"""

from __future__ import annotations

from collections.abc import Iterable

from tooluse.errors import InputError, PDDLError, PDDLSemanticError, UnknownName, format_choices

__all__ = ["UnknownPDDLName", "PDDLFileError", "ProblemDefinitionError"]


class UnknownPDDLName(PDDLSemanticError, UnknownName):
    """An unknown name at a known place of a PDDL text (or a user goal).

    Both a :class:`PDDLSemanticError` (``file``, ``line``, ``column``) and an
    :class:`UnknownName` (``kind``, ``name``, ``available``). Message:
    ``file:line:col: unknown predicate 'holdin' in precondition of action 'pick';
    valid choices: ...``.
    """

    def __init__(
        self,
        file: str,
        line: int,
        column: int,
        kind: str,
        name: str,
        available: Iterable[str],
        context: str = "",
    ) -> None:
        self.file, self.line, self.column = file, line, column
        self.kind, self.name, self.available = kind, name, sorted(set(available))
        where = f" in {context}" if context else ""
        self.detail = (
            f"unknown {kind} '{name}'{where}; valid choices: {format_choices(self.available)}"
        )
        Exception.__init__(self, f"{file}:{line}:{column}: {self.detail}")


class PDDLFileError(PDDLError):
    """A PDDL or plan file cannot be read (missing, unreadable, not text)."""

    def __init__(self, file: str, reason: str) -> None:
        self.file, self.reason = file, reason
        super().__init__(f"{file}: cannot read file: {reason}")


class ProblemDefinitionError(InputError):
    """A programmatically built problem is invalid (wrong arity, wrong type, bad name)."""
