"""Schemas and formulas made ground, on plain atom sets (no grounding-time pruning).

Used by grounding (flattening schemas into literals) and by plan validation,
which must judge any well-typed action against the real state.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Iterable, Mapping, Sequence
from .frozen_dataclass import frozen

from tooluse.errors import PDDLSemanticError

from .pddl.ast import (EQUALITY, Action, And, Atom, AtomFormula, Exists, Forall, Formula, Increase,
                       Not, Or, Problem, When)

__all__ = ["Literals", "flatten", "substitute", "holds", "unsatisfied", "ground_effects",
           "action_cost", "ground_text"]


@frozen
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


Members = Mapping[str, Sequence[str]]


def _bindings(params, binding: Mapping[str, str], members: Members) -> Iterable[dict[str, str]]:
    domains = []
    for p in params:
        objs: set[str] = set()
        for t in p.types:
            objs.update(members.get(t, ()))
        domains.append(sorted(objs))
    for values in itertools.product(*domains):
        b = dict(binding)
        b.update(zip((p.name for p in params), values))
        yield b


def holds(formula: Formula, binding: Mapping[str, str], atoms: frozenset[Atom] | set[Atom],
          members: Members) -> bool:
    """Whether ``formula`` is true in ``atoms`` (closed world), quantifiers over ``members``."""
    if isinstance(formula, AtomFormula):
        args = tuple(binding.get(a, a) for a in formula.args)
        if formula.predicate == EQUALITY:
            return args[0] == args[1]
        return (formula.predicate, *args) in atoms
    if isinstance(formula, Not):
        return not holds(formula.arg, binding, atoms, members)
    if isinstance(formula, And):
        return all(holds(p, binding, atoms, members) for p in formula.parts)
    if isinstance(formula, Or):
        return any(holds(p, binding, atoms, members) for p in formula.parts)
    if isinstance(formula, Forall):
        return all(holds(formula.body, b, atoms, members)
                   for b in _bindings(formula.params, binding, members))
    if isinstance(formula, Exists):
        return any(holds(formula.body, b, atoms, members)
                   for b in _bindings(formula.params, binding, members))
    raise TypeError(f"not a formula: {formula!r}")


def ground_text(formula: Formula, binding: Mapping[str, str]) -> str:
    """``formula`` as PDDL text with the variables of ``binding`` replaced."""
    return re.sub(_VAR, lambda m: binding.get(m.group(), m.group()), formula.to_pddl())


_VAR = r"\?[^\s()]+"  # compiled (and cached by re) on first use: only messages need it


def unsatisfied(formula: Formula, binding: Mapping[str, str], atoms: frozenset[Atom] | set[Atom],
                members: Members | None = None) -> list[str]:
    """The conjuncts of ``formula`` that are false in ``atoms`` (closed world), as PDDL text."""
    members = members or {}
    parts = formula.parts if isinstance(formula, And) else (formula,)
    missing: list[str] = []
    for part in parts:
        if isinstance(part, And):
            missing.extend(unsatisfied(part, binding, atoms, members))
        elif not holds(part, binding, atoms, members):
            missing.append(ground_text(part, binding))
    return missing


def ground_effects(action: Action, binding: Mapping[str, str],
                   atoms: frozenset[Atom] | set[Atom] = frozenset(), members: Members | None = None
                   ) -> tuple[set[Atom], set[Atom]]:
    """``(adds, deletes)`` of ``action`` under ``binding`` in the state ``atoms`` (which
    decides ``when`` conditions); an atom both added and deleted is added."""
    members = members or {}
    adds: set[Atom] = set()
    dels: set[Atom] = set()

    def walk(eff: Formula, b: Mapping[str, str]) -> None:
        if isinstance(eff, And):
            for part in eff.parts:
                walk(part, b)
        elif isinstance(eff, Forall):
            for nb in _bindings(eff.params, b, members):
                walk(eff.body, nb)
        elif isinstance(eff, When):
            if holds(eff.condition, b, atoms, members):
                walk(eff.effect, b)
        elif isinstance(eff, Not) and isinstance(eff.arg, AtomFormula):  # (the parser allows atoms only)
            dels.add(substitute(eff.arg, b))
        elif isinstance(eff, AtomFormula):
            adds.add(substitute(eff, b))

    walk(action.effect, binding)
    return adds, dels - adds


def action_cost(action: Action, binding: Mapping[str, str], problem: Problem) -> float:
    """The ``total-cost`` increase of ``action`` (1 when the problem has no cost metric)."""
    if not problem.metric:
        return 1
    total = 0.0

    def walk(eff: Formula) -> None:
        nonlocal total
        if isinstance(eff, And):
            for part in eff.parts:
                walk(part)
        elif isinstance(eff, Increase):
            value = eff.value
            if isinstance(value, tuple):
                key = (value[0], *(binding.get(a, a) for a in value[1:]))
                value = problem.numeric_init.get(key, 0.0)
            total += value

    walk(action.effect)
    return int(total) if total == int(total) else total
