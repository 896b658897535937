"""Schemas and formulas made ground, on plain atom sets (no grounding-time pruning).

Used by grounding (flattening schemas into literals) and by plan validation,
which must judge any well-typed action against the real state.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from tooluse.errors import PDDLSemanticError

from .pddl.ast import EQUALITY, Action, And, Atom, AtomFormula, Formula, Not, format_atom

__all__ = ["Literals", "flatten", "substitute", "unsatisfied", "ground_effects"]


@dataclass(frozen=True)
class Literals:
    """A conjunction split by kind: positive atoms, negated atoms, (in)equalities."""

    positive: tuple[AtomFormula, ...]
    negative: tuple[AtomFormula, ...]
    equalities: tuple[tuple[str, str, bool], ...]  # (left, right, must_be_equal)


def flatten(formula: Formula, where: str = "formula") -> Literals:
    """Split a conjunction of literals; anything else is a semantic error."""
    pos: list[AtomFormula] = []
    neg: list[AtomFormula] = []
    eqs: list[tuple[str, str, bool]] = []

    def walk(f: Formula, positive: bool) -> None:
        if isinstance(f, And) and positive:
            for part in f.parts:
                walk(part, True)
        elif isinstance(f, Not) and positive:
            walk(f.arg, False)
        elif isinstance(f, AtomFormula):
            if f.predicate == EQUALITY:
                eqs.append((f.args[0], f.args[1], positive))
            else:
                (pos if positive else neg).append(f)
        else:
            loc = getattr(f, "loc")
            raise PDDLSemanticError(loc.file, loc.line, loc.column,
                                    f"only conjunctions of literals are supported in {where}")

    walk(formula, True)
    return Literals(tuple(pos), tuple(neg), tuple(eqs))


def substitute(atom: AtomFormula, binding: Mapping[str, str]) -> Atom:
    """The ground atom of ``atom`` under ``binding`` (constants stay as they are)."""
    return (atom.predicate, *(binding.get(a, a) for a in atom.args))


def unsatisfied(formula: Formula, binding: Mapping[str, str], atoms: frozenset[Atom] | set[Atom]
                ) -> list[str]:
    """The literals of ``formula`` that are false in ``atoms`` (closed world), as PDDL text."""
    lits = flatten(formula)
    missing: list[str] = []
    for a in lits.positive:
        g = substitute(a, binding)
        if g not in atoms:
            missing.append(format_atom(g))
    for a in lits.negative:
        g = substitute(a, binding)
        if g in atoms:
            missing.append(f"(not {format_atom(g)})")
    for left, right, equal in lits.equalities:
        lv, rv = binding.get(left, left), binding.get(right, right)
        if (lv == rv) != equal:
            text = f"(= {lv} {rv})"
            missing.append(text if equal else f"(not {text})")
    return missing


def ground_effects(action: Action, binding: Mapping[str, str]) -> tuple[set[Atom], set[Atom]]:
    """``(adds, deletes)`` of ``action`` under ``binding``; an atom both added and deleted
    is added (deletes apply first)."""
    lits = flatten(action.effect, f"the effect of action '{action.name}'")
    adds = {substitute(a, binding) for a in lits.positive}
    dels = {substitute(a, binding) for a in lits.negative} - adds
    return adds, dels


def apply_to_atoms(atoms: Iterable[Atom], adds: set[Atom], dels: set[Atom]) -> frozenset[Atom]:
    """The atom set after deleting ``dels`` and adding ``adds``."""
    return frozenset((set(atoms) - dels) | adds)
