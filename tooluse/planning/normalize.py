"""ADL conditions -> conjunctions of literals, with new derived predicates for the rest.

As Fast Downward's translator does, no operator is ever multiplied out: a
precondition, effect condition, goal or derived-predicate body is compiled into
*one* conjunction of schema-level literals. What is not a literal becomes a new
derived predicate (an axiom, named ``__cond<N>``) over the free variables of the
subformula, evaluated in every state by the task's stratified fixpoint:

- ``(or a b ...)`` becomes ``D(free)`` with one rule per disjunct;
- ``(exists (?x ...) body)`` becomes ``D(free)`` with one rule whose parameters
  include ``?x``;
- ``(forall (?x ...) body)`` becomes ``(not D(free))`` with
  ``D(free) :- exists ?x: (not body)`` (grounded only where the body's positive
  atoms can hold, never expanded over every object).

The relaxed heuristics see ``(not D)`` through D's negated rules
(:mod:`.heuristics.relaxed`).

Negations are pushed to the atoms first (``not forall`` is ``exists not``,
``not or`` is ``and not``), ``=`` between two objects is decided, and the top
level of a goal or derived-predicate body that is a disjunction is split into
rules (rules of a derived predicate are not operators). Effects become
``(condition, literal)`` entries, ``forall`` effects expanded over their typed
objects. Sizes are guarded: a ``forall`` effect over more than
:data:`MAX_EXPANSION` object combinations raises :class:`~tooluse.errors.LimitReached` naming where.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

from tooluse.errors import InputError

from .frozen_dataclass import frozen
from .literals import (MAX_EXPANSION, Conj, Lit, Members, bindings, conj_literals,
                       free_variables, objects, simplify, substitute_conj)
from .pddl.ast import And, AtomFormula, Exists, Forall, Formula, Increase, Not, Or, When

__all__ = ["Lit", "Conj", "Disjunct", "MAX_EXPANSION", "MAX_RULE_DISJUNCTS", "EffectEntry", "DerivedRule", "Compiler",
           "conj_literals", "DERIVED_PREFIX"]

#: Prefix of the derived predicates made for complex conditions (PDDL names start with
#: a letter, so these never clash with a domain's own).
DERIVED_PREFIX = "__cond"

Scope = Mapping[str, tuple[str, ...]]  # variable -> its types
#: A rule body and the variables an ``exists`` lifted into the rule's parameters.
Disjunct = tuple[Conj, tuple[tuple[str, tuple[str, ...]], ...]]

#: Most disjuncts one derived rule body is distributed into (:meth:`Compiler._dnf`).
MAX_RULE_DISJUNCTS = 64


@frozen
class EffectEntry:
    """One effect literal with the conjunction that conditions it (``()``: always)."""

    condition: Conj
    positive: bool
    predicate: str
    args: tuple[str, ...]


@frozen
class DerivedRule:
    """One rule ``head(params[:arity]) :- body`` of a derived predicate (the domain's or a
    new one); the other parameters are existentially quantified."""

    predicate: str
    params: tuple[str, ...]
    param_types: tuple[tuple[str, ...], ...]
    body: Conj
    arity: int

    @property
    def head_args(self) -> tuple[str, ...]:
        return self.params[:self.arity]


class Compiler:
    """Compiles the formulas of one domain and problem; collects the new derived rules.

    ``check`` is called now and then (e.g. to honour a time or memory limit).

    *Guards*: a new derived predicate is consulted only where the conjunction around it
    holds, so the static atoms of that conjunction (``static``: predicates no action
    changes) over the new predicate's parameters are added to its rules. They are decided
    when grounding, so a rule is grounded only for the bindings where it can matter
    (e.g. only for the segments an airplane can move between, not for every segment)."""

    def __init__(self, members: Members, check: Callable[[], None] = lambda: None,
                 static: frozenset[str] = frozenset()) -> None:
        self.members = members
        self.rules: list[DerivedRule] = []
        self._check = check
        self._static = static
        self._guard: tuple[Lit, ...] = ()
        self._count = 0
        self._cache: dict[tuple[object, ...], Lit] = {}

    # -- public entry points -----------------------------------------------------------
    def condition(self, formula: Formula, scope: Scope, where: str) -> Conj | None:
        """``formula`` as one conjunction (``None``: false in every state)."""
        self._guard = self._guard_of(formula)
        return self._conj(formula, scope, True, where)

    def rules_for(self, formula: Formula, scope: Scope, where: str, distribute: bool = True
                  ) -> list[Disjunct]:
        """The rules ``(body, lifted variables)`` for a derived head defined by ``formula``:
        one rule per disjunct of its disjunctive normal form (:meth:`_dnf`), or with
        ``distribute=False`` one rule per disjunct of its top level, compiled as a
        condition (the goal keeps its conjunction of landmarks). No rule: never true."""
        out: list[Disjunct] = []
        for part in _disjuncts(formula):
            self._guard = self._guard_of(part)
            if distribute:
                out.extend(self._dnf(part, scope, True, where, frozenset(scope)))
            else:
                out.extend(self._literal(part, scope, True, where))
        return out

    def effects(self, effect: Formula, scope: Scope, where: str,
                precondition: Formula | None = None
                ) -> tuple[list[EffectEntry], list[Increase]]:
        """``(entries, costs)`` of an effect: literals with their compiled conditions and
        the ``(increase (total-cost) ...)`` terms, quantified variables replaced by objects.
        ``precondition`` (the action's) guards the conditions' new predicates."""
        entries: list[EffectEntry] = []
        costs: list[Increase] = []
        outer = self._guard_of(precondition) if precondition is not None else ()
        shadowed: set[str] = set()

        def walk(eff: Formula, scope: Scope, binding: Mapping[str, str], cond: Conj) -> None:
            if isinstance(eff, And):
                for part in eff.parts:
                    walk(part, scope, binding, cond)
            elif isinstance(eff, Forall):
                inner = {**scope, **{p.name: p.types for p in eff.params}}
                names = {p.name for p in eff.params}
                shadowed.update(names)
                for nb in bindings(eff.params, binding, self.members, where):
                    walk(eff.body, inner, nb, cond)
                shadowed.difference_update(names)
            elif isinstance(eff, When):
                self._guard = tuple(g for g in outer if not shadowed.intersection(g[2])) + \
                    self._guard_of(eff.condition)
                lifted = self._conj(eff.condition, scope, True, where)
                grounded = None if lifted is None else substitute_conj(lifted, binding)
                joined = None if grounded is None else simplify(cond + grounded)
                if joined is not None:
                    walk(eff.effect, scope, binding, joined)
            elif isinstance(eff, Increase):
                if cond:
                    raise InputError(f"{eff.loc}: a cost inside 'when' is not supported in "
                                     f"{where}")
                value = eff.value
                if isinstance(value, tuple):
                    value = (value[0], *(binding.get(a, a) for a in value[1:]))
                costs.append(Increase(value, eff.loc))
            else:
                positive = not isinstance(eff, Not)
                atom = eff if positive else eff.arg  # type: ignore[union-attr]
                if not isinstance(atom, AtomFormula):
                    loc = getattr(eff, "loc", None)
                    raise InputError(f"{loc}: '{type(eff).__name__.lower()}' cannot appear "
                                     f"in {where}")
                args = tuple(binding.get(a, a) for a in atom.args)
                entries.append(EffectEntry(cond, positive, atom.predicate, args))

        walk(effect, scope, {}, ())
        return entries, costs

    # -- the compilation ---------------------------------------------------------------
    def _conj(self, formula: Formula, scope: Scope, positive: bool, where: str
              ) -> Conj | None:
        if isinstance(formula, AtomFormula):
            return simplify([(positive, formula.predicate, formula.args)])
        if isinstance(formula, Not):
            return self._conj(formula.arg, scope, not positive, where)
        if isinstance(formula, (And, Or)):
            if isinstance(formula, And) == positive:
                acc: list[Lit] = []
                for part in formula.parts:
                    c = self._conj(part, scope, positive, where)
                    if c is None:
                        return None
                    acc.extend(c)
                return simplify(acc)
            return self._disjunction(formula, scope, positive, where)
        if isinstance(formula, (Forall, Exists)):
            if isinstance(formula, Forall) == positive:
                return self._universal(formula, scope, positive, where)
            return self._disjunction(formula, scope, positive, where)
        loc = getattr(formula, "loc", None)
        raise InputError(f"{loc}: '{type(formula).__name__.lower()}' cannot appear in {where}")

    def _universal(self, formula: Forall | Exists, scope: Scope, positive: bool, where: str
                   ) -> Conj | None:
        """``forall`` (or a negated ``exists``) as the negation of a new derived predicate:
        ``not D(free)`` with ``D(free) :- exists ?x: not body``. Its rules are grounded only
        where the body's positive atoms can hold, never over every object."""
        inner = self._disjunction(formula, scope, not positive, where)
        if inner is None:
            return ()
        if not inner:
            return None
        (lit,) = inner
        return ((not lit[0], lit[1], lit[2]),)

    def _disjunction(self, formula: Formula, scope: Scope, positive: bool, where: str
                     ) -> Conj | None:
        """A new derived predicate for ``or`` / ``exists`` (or a negated ``and``/``forall``)
        over the subformula's free variables; its rules are the disjuncts of its DNF."""
        free: dict[str, None] = {}
        free_variables(formula, frozenset(), free)
        params = tuple(v for v in free if v in scope)
        guard = tuple(g for g in self._guard if all(a[0] != "?" or a in params for a in g[2]))
        key = (formula, positive, tuple((v, scope[v]) for v in params), guard)
        known = self._cache.get(key)
        if known is not None:
            return (known,)
        disjuncts = self._dnf(formula, scope, positive, where, frozenset(params))
        if not disjuncts:
            return None
        if any(not body and not lifted for body, lifted in disjuncts):
            return ()
        if len(disjuncts) == 1 and not disjuncts[0][1]:
            return disjuncts[0][0]
        self._count += 1
        name = f"{DERIVED_PREFIX}{self._count}"
        types = tuple(scope[v] for v in params)
        for body, lifted in disjuncts:
            guarded = simplify(body + guard)
            if guarded is not None:
                self.rules.append(DerivedRule(name, params + tuple(n for n, _t in lifted),
                                              types + tuple(t for _n, t in lifted), guarded,
                                              len(params)))
        lit: Lit = (True, name, params)
        self._cache[key] = lit
        self._check()
        return (lit,)

    def _dnf(self, formula: Formula, scope: Scope, positive: bool, where: str,
             bound: frozenset[str]) -> list[Disjunct]:
        """``formula`` (negated unless ``positive``) as a disjunction of conjunctions, as
        Fast Downward's translator builds axiom bodies: ``or`` and ``exists`` are
        distributed to the top, an ``exists``' variables are lifted into the rule's
        parameters, a ``forall`` is a negated derived literal (:meth:`_universal`). A part
        whose distribution would give more than :data:`MAX_RULE_DISJUNCTS` disjuncts, or
        whose lifted variables would clash with the rule's (``bound``), becomes a derived
        literal instead. ``[]``: false."""
        if isinstance(formula, Not):
            return self._dnf(formula.arg, scope, not positive, where, bound)
        if isinstance(formula, (And, Or)) and isinstance(formula, And) == positive:
            return self._product(formula.parts, scope, positive, where, bound)
        if isinstance(formula, Or) or isinstance(formula, And):
            out: list[Disjunct] = []
            for part in formula.parts:
                out.extend(self._dnf(part, scope, positive, where, bound))
                if len(out) > MAX_RULE_DISJUNCTS:
                    return self._literal(formula, scope, positive, where)
            return out
        if isinstance(formula, (Exists, Forall)) and isinstance(formula, Exists) == positive:
            if any(p.name in bound for p in formula.params):
                return self._literal(formula, scope, positive, where)  # a shadowed name
            inner = {**scope, **{p.name: p.types for p in formula.params}}
            lifted = tuple((p.name, p.types) for p in formula.params)
            return [(body, lifted + more)
                    for body, more in self._dnf(formula.body, inner, positive, where,
                                                bound | {n for n, _t in lifted})]
        return self._literal(formula, scope, positive, where)

    def _product(self, parts: tuple[Formula, ...], scope: Scope, positive: bool, where: str,
                 bound: frozenset[str]) -> list[Disjunct]:
        """The DNF of a conjunction of ``parts``: every choice of one disjunct per part."""
        acc: list[Disjunct] = [((), ())]
        used: set[str] = set()
        for part in parts:
            choices = self._dnf(part, scope, positive, where, bound)
            names = {n for _b, lifted in choices for n, _t in lifted}
            if names & used or len(acc) * len(choices) > MAX_RULE_DISJUNCTS:
                choices, names = self._literal(part, scope, positive, where), set()
            used |= names
            acc = [(body, l1 + l2) for b1, l1 in acc for b2, l2 in choices
                   if (body := simplify(b1 + b2)) is not None]
            if not acc:
                return []
        return acc

    def _literal(self, formula: Formula, scope: Scope, positive: bool, where: str
                 ) -> list[Disjunct]:
        """``formula`` as one conjunction (new derived literals for what is not a literal)."""
        c = self._conj(formula, scope, positive, where)
        return [] if c is None else [(c, ())]

    def _guard_of(self, formula: Formula) -> tuple[Lit, ...]:
        """The static atoms of ``formula``'s top-level conjunction."""
        if isinstance(formula, And):
            return tuple(g for p in formula.parts for g in self._guard_of(p))
        if isinstance(formula, AtomFormula) and formula.predicate in self._static:
            return ((True, formula.predicate, formula.args),)
        return ()


def _disjuncts(formula: Formula) -> tuple[Formula, ...]:
    if isinstance(formula, Or):
        return tuple(d for p in formula.parts for d in _disjuncts(p))
    return (formula,)
