"""ADL formulas -> disjunctive normal form over schema-level literals.

Quantifiers are expanded over the typed objects of the problem, negations are
pushed to the atoms, ``=`` between two objects is decided, and the result is a
list of conjunctions (one *variant* per disjunct: a disjunctive precondition
becomes several operator copies). Effects become ``(condition, literal)``
pairs, ``forall`` effects expanded the same way. Sizes are guarded: a formula
whose expansion would exceed :data:`MAX_DNF` conjunctions raises
:class:`~tooluse.errors.LimitReached` naming where it happened.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from .frozen_dataclass import frozen

from tooluse.errors import InputError, LimitReached

from .pddl.ast import (EQUALITY, And, AtomFormula, Exists, Forall, Formula, Increase, Not, Or,
                       TypedName, When)

__all__ = ["Lit", "Conj", "MAX_DNF", "dnf", "effect_entries", "EffectEntry", "conj_literals"]

#: Most conjunctions one formula may expand into.
MAX_DNF = 20000

#: ``(positive, predicate, args)``; ``predicate == "="`` for (in)equalities.
Lit = tuple[bool, str, tuple[str, ...]]
Conj = tuple[Lit, ...]

_TRUE: list[Conj] = [()]
_FALSE: list[Conj] = []


@frozen
class EffectEntry:
    """One effect literal with the conjunction that conditions it (``()``: always)."""

    condition: Conj
    positive: bool
    predicate: str
    args: tuple[str, ...]


def _objects(params: Sequence[TypedName], members: Mapping[str, Sequence[str]]
             ) -> list[list[str]]:
    result = []
    for p in params:
        objs: set[str] = set()
        for t in p.types:
            objs.update(members.get(t, ()))
        result.append(sorted(objs))
    return result


def _bindings(params: Sequence[TypedName], binding: Mapping[str, str],
              members: Mapping[str, Sequence[str]], where: str) -> list[dict[str, str]]:
    domains = _objects(params, members)
    size = 1
    for d in domains:
        size *= len(d)
    if size > MAX_DNF:
        raise LimitReached(f"{where}: a quantifier over {size} object combinations exceeds the "
                           f"grounding limit of {MAX_DNF}")
    out = []
    for values in itertools.product(*domains):
        b = dict(binding)
        b.update(zip((p.name for p in params), values))
        out.append(b)
    return out


def _combine(left: list[Conj], right: list[Conj], where: str) -> list[Conj]:
    if len(left) * len(right) > MAX_DNF:
        raise LimitReached(f"{where}: the formula expands into more than {MAX_DNF} disjuncts "
                           f"(grounding limit)")
    result = []
    for a in left:
        for b in right:
            c = _simplify(a + b)
            if c is not None:
                result.append(c)
    return result


def _simplify(conj: Conj) -> Conj | None:
    """Drop repeated literals; ``None`` if the conjunction contains ``l`` and ``not l``."""
    seen: dict[tuple[str, tuple[str, ...]], bool] = {}
    out = []
    for lit in conj:
        key = (lit[1], lit[2])
        old = seen.get(key)
        if old is None:
            seen[key] = lit[0]
            out.append(lit)
        elif old != lit[0]:
            return None
    return tuple(out)


def _dedupe(conjs: list[Conj]) -> list[Conj]:
    seen: set[Conj] = set()
    out = []
    for c in conjs:
        key = tuple(sorted(c))
        if key not in seen:
            seen.add(key)
            out.append(c)
    return out


def dnf(formula: Formula, binding: Mapping[str, str], members: Mapping[str, Sequence[str]],
        where: str, positive: bool = True) -> list[Conj]:
    """The disjuncts of ``formula`` (negated if not ``positive``) under ``binding``; the
    empty list means false, ``[()]`` true. Variables not in ``binding`` stay as they are."""
    if isinstance(formula, AtomFormula):
        args = tuple(binding.get(a, a) for a in formula.args)
        if formula.predicate == EQUALITY and args[0][0] != "?" and args[1][0] != "?":
            return _TRUE if (args[0] == args[1]) == positive else _FALSE
        if formula.predicate == EQUALITY and args[0] == args[1]:
            return _TRUE if positive else _FALSE
        return [((positive, formula.predicate, args),)]
    if isinstance(formula, Not):
        return dnf(formula.arg, binding, members, where, not positive)
    if isinstance(formula, (And, Or)):
        conjunctive = isinstance(formula, And) == positive
        parts = [dnf(p, binding, members, where, positive) for p in formula.parts]
        return _join(parts, conjunctive, where)
    if isinstance(formula, (Forall, Exists)):
        conjunctive = isinstance(formula, Forall) == positive
        parts = [dnf(formula.body, b, members, where, positive)
                 for b in _bindings(formula.params, binding, members, where)]
        return _join(parts, conjunctive, where)
    loc = getattr(formula, "loc", None)
    raise InputError(f"{loc}: '{type(formula).__name__.lower()}' cannot appear in {where}")


def _join(parts: list[list[Conj]], conjunctive: bool, where: str) -> list[Conj]:
    if conjunctive:
        acc: list[Conj] = _TRUE
        for p in parts:
            if not p:
                return _FALSE
            acc = _combine(acc, p, where)
            if not acc:
                return _FALSE
        return _dedupe(acc)
    out: list[Conj] = []
    for p in parts:
        if p == _TRUE or () in p:
            return _TRUE
        out.extend(p)
        if len(out) > MAX_DNF:
            raise LimitReached(f"{where}: the formula expands into more than {MAX_DNF} "
                               f"disjuncts (grounding limit)")
    return _dedupe(out)


def effect_entries(effect: Formula, binding: Mapping[str, str],
                   members: Mapping[str, Sequence[str]], where: str
                   ) -> tuple[list[EffectEntry], list[Increase]]:
    """``(entries, costs)`` of an effect: literals with their conditions (one entry per
    disjunct of a condition) and the ``(increase (total-cost) ...)`` terms, with
    quantified variables replaced by objects."""
    entries: list[EffectEntry] = []
    costs: list[Increase] = []

    def walk(eff: Formula, b: Mapping[str, str], cond: list[Conj]) -> None:
        if isinstance(eff, And):
            for part in eff.parts:
                walk(part, b, cond)
        elif isinstance(eff, Forall):
            for nb in _bindings(eff.params, b, members, where):
                walk(eff.body, nb, cond)
        elif isinstance(eff, When):
            inner = _combine(cond, dnf(eff.condition, b, members, where), where)
            if inner:
                walk(eff.effect, b, inner)
        elif isinstance(eff, Increase):
            if cond != _TRUE:
                raise InputError(f"{eff.loc}: a cost inside 'when' is not supported in {where}")
            value = eff.value
            if isinstance(value, tuple):
                value = (value[0], *(b.get(a, a) for a in value[1:]))
            costs.append(Increase(value, eff.loc))
        else:
            positive = not isinstance(eff, Not)
            atom = eff if positive else eff.arg
            assert isinstance(atom, AtomFormula)
            args = tuple(b.get(a, a) for a in atom.args)
            for c in cond:
                entries.append(EffectEntry(c, positive, atom.predicate, args))

    walk(effect, binding, _TRUE)
    return entries, costs


def conj_literals(conj: Conj) -> tuple[list[AtomFormula], list[AtomFormula],
                                       list[tuple[str, str, bool]]]:
    """Split a conjunction into positive atoms, negative atoms and (in)equalities."""
    pos, neg, eqs = [], [], []
    for positive, pred, args in conj:
        if pred == EQUALITY:
            eqs.append((args[0], args[1], positive))
        else:
            (pos if positive else neg).append(AtomFormula(pred, args))
    return pos, neg, eqs
