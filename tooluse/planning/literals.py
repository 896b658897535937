"""Conjunctions of schema-level literals: simplified, substituted, split by kind; the
free variables and the object bindings of quantifiers (for :mod:`.normalize`)."""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence

from tooluse.errors import LimitReached

from .instantiate import Literals
from .pddl.ast import EQUALITY, And, AtomFormula, Exists, Forall, Formula, Not, Or, TypedName

__all__ = ["Lit", "Conj", "Members", "MAX_EXPANSION", "conj_literals", "simplify",
           "substitute_conj", "free_variables", "objects", "bindings"]

#: Most object combinations one quantifier may be expanded over.
MAX_EXPANSION = 200_000

#: ``(positive, predicate, args)``; ``predicate == "="`` for (in)equalities.
Lit = tuple[bool, str, tuple[str, ...]]
Conj = tuple[Lit, ...]

Members = Mapping[str, Sequence[str]]


def conj_literals(conj: Conj) -> Literals:
    """Split a conjunction into positive atoms, negative atoms and (in)equalities."""
    pos: list[AtomFormula] = []
    neg: list[AtomFormula] = []
    eqs: list[tuple[str, str, bool]] = []
    for positive, pred, args in conj:
        if pred == EQUALITY:
            eqs.append((args[0], args[1], positive))
        else:
            (pos if positive else neg).append(AtomFormula(pred, args))
    return Literals(tuple(pos), tuple(neg), tuple(eqs))


def simplify(conj: Sequence[Lit]) -> Conj | None:
    """Drop repeated and decided literals; ``None`` if the conjunction is false."""
    seen: dict[tuple[str, tuple[str, ...]], bool] = {}
    out = []
    for lit in conj:
        positive, pred, args = lit
        if pred == EQUALITY and (args[0] == args[1] or (args[0][0] != "?" and args[1][0] != "?")):
            if (args[0] == args[1]) != positive:
                return None
            continue
        key = (pred, args)
        old = seen.get(key)
        if old is None:
            seen[key] = positive
            out.append(lit)
        elif old != positive:
            return None
    return tuple(out)


def substitute_conj(conj: Conj, binding: Mapping[str, str]) -> Conj | None:
    return simplify([(p, pred, tuple(binding.get(a, a) for a in args))
                      for p, pred, args in conj])


def free_variables(formula: Formula, bound: frozenset[str], out: dict[str, None]) -> None:
    if isinstance(formula, AtomFormula):
        for a in formula.args:
            if a[0] == "?" and a not in bound:
                out[a] = None
    elif isinstance(formula, Not):
        free_variables(formula.arg, bound, out)
    elif isinstance(formula, (And, Or)):
        for p in formula.parts:
            free_variables(p, bound, out)
    elif isinstance(formula, (Exists, Forall)):
        free_variables(formula.body, bound | {p.name for p in formula.params}, out)


def objects(params: Sequence[TypedName], members: Members, where: str) -> list[list[str]]:
    domains = []
    size = 1
    for p in params:
        objs: set[str] = set()
        for t in p.types:
            objs.update(members.get(t, ()))
        domains.append(sorted(objs))
        size *= len(objs)
    if size > MAX_EXPANSION:
        raise LimitReached(f"{where}: a quantifier over {size} object combinations exceeds the "
                           f"grounding limit of {MAX_EXPANSION}")
    return domains


def bindings(params: Sequence[TypedName], binding: Mapping[str, str], members: Members,
              where: str) -> list[dict[str, str]]:
    out = []
    names = [p.name for p in params]
    for values in itertools.product(*objects(params, members, where)):
        b = dict(binding)
        b.update(zip(names, values))
        out.append(b)
    return out
