"""Domain + problem -> :class:`~.task.Task` by relaxed reachability.

Every action (and derived-predicate rule) is first normalized into conjunctive
variants (:mod:`.normalize`: quantifiers expanded over typed objects,
disjunctions split into copies), then grounded as below. Conditional effects
become ``(condition, adds, deletes)`` triples of the operator; a disjunctive
goal becomes a derived fact ``(__goal)``.

Only operators whose preconditions are reachable from the initial state when
delete effects are ignored are built (a semi-naive fixpoint: a binding is found
when the last of its precondition facts is reached). Static facts (of
predicates no action changes) are checked here and removed from operators;
negative preconditions on facts that can never be true are dropped.
"""

from __future__ import annotations

import itertools
import time
from collections import deque
from collections.abc import Iterable, Iterator, Mapping

from tooluse.errors import LimitReached

from .lazy_logger import get_logger
from .instantiate import Literals, substitute
from .normalize import Conj, EffectEntry, conj_literals, dnf, effect_entries
from .pddl.ast import (EQUALITY, Atom, AtomFormula, Domain, Formula, Increase, Problem,
                       TypedName)
from .build_task import Schema as _Schema
from .build_task import build_task as _build_task
from .task import Task

__all__ = ["ground", "MAX_OPERATORS", "GOAL_PREDICATE"]

_log = get_logger(__name__)


#: Most ground operators (and axiom rules) a task may have before grounding gives up.
MAX_OPERATORS = 2_000_000

GOAL_PREDICATE = "__goal"


def _variants(name: str, kind: str, params: tuple[TypedName, ...], pre: Formula,
              effects: list[EffectEntry], costs: list[Increase],
              members: Mapping[str, list[str]]) -> list[_Schema]:
    where = f"the precondition of action '{name}'" if kind == "action" else \
        f"derived predicate '{name}'"
    out = []
    adds = tuple(AtomFormula(e.predicate, e.args) for e in effects if e.positive)
    for conj in dnf(pre, {}, members, where):
        pos, neg, eqs = conj_literals(conj)
        out.append(_Schema(name, kind, tuple(p.name for p in params),
                           tuple(p.types for p in params), Literals(tuple(pos), tuple(neg),
                                                                     tuple(eqs)),
                           tuple(effects), adds, tuple(costs)))
    return out


def _schemas(domain: Domain, problem: Problem, members: Mapping[str, list[str]]
             ) -> tuple[list[_Schema], list[Conj]]:
    schemas: list[_Schema] = []
    for action in domain.actions:
        effects, costs = effect_entries(action.effect, {}, members,
                                        f"the effect of action '{action.name}'")
        schemas.extend(_variants(action.name, "action", action.params, action.precondition,
                                 effects, costs, members))
    for axiom in domain.axioms:
        head = EffectEntry((), True, axiom.predicate, tuple(p.name for p in axiom.params))
        schemas.extend(_variants(axiom.predicate, "axiom", axiom.params, axiom.body, [head],
                                 [], members))
    goal = dnf(problem.goal, {}, members, "the goal")
    if len(goal) > 1 or any(any(lit[1] == EQUALITY and lit[2][0] == lit[2][1] for lit in c)
                            for c in goal):
        # a disjunctive goal becomes one derived fact with a rule per disjunct
        head = EffectEntry((), True, GOAL_PREDICATE, ())
        for conj in goal:
            pos, neg, eqs = conj_literals(conj)
            schemas.append(_Schema(GOAL_PREDICATE, "axiom", (), (),
                                   Literals(tuple(pos), tuple(neg), tuple(eqs)), (head,),
                                   (AtomFormula(GOAL_PREDICATE, ()),), ()))
        goal = [((True, GOAL_PREDICATE, ()),)]
    return schemas, goal


def _objects_by_type(domain: Domain, objects: Mapping[str, str]) -> dict[str, frozenset[str]]:
    members: dict[str, set[str]] = {t: set() for t in domain.types}
    for obj, typ in objects.items():
        for t in domain.ancestors(typ):
            members.setdefault(t, set()).add(obj)
    return {t: frozenset(m) for t, m in members.items()}


def _match(args: tuple[str, ...], values: tuple[str, ...], binding: dict[str, str],
           allowed: Mapping[str, frozenset[str]]) -> dict[str, str] | None:
    new = binding
    for a, v in zip(args, values):
        if a[0] == "?":
            bound = new.get(a)
            if bound is None:
                if v not in allowed[a]:
                    return None
                if new is binding:
                    new = dict(binding)
                new[a] = v
            elif bound != v:
                return None
        elif a != v:
            return None
    return new


def _join(schema: _Schema, remaining: list[AtomFormula], binding: dict[str, str],
          reached: Mapping[str, list[tuple[str, ...]]], allowed: Mapping[str, frozenset[str]],
          by_value: Mapping[tuple[str, int, str], list[tuple[str, ...]]]
          ) -> Iterator[dict[str, str]]:
    if not remaining:
        yield binding
        return
    # the atom with the most bound arguments first
    best = 0 if len(remaining) == 1 else max(
        range(len(remaining)),
        key=lambda k: sum(1 for a in remaining[k].args if a[0] != "?" or a in binding))
    atom = remaining[best]
    rest = remaining[:best] + remaining[best + 1:]
    # candidates: the reached tuples agreeing with one bound argument (the rarest value)
    candidates = reached.get(atom.predicate, ())
    for k, a in enumerate(atom.args):
        value = binding.get(a) if a[0] == "?" else a
        if value is not None:
            found = by_value.get((atom.predicate, k, value), ())
            if len(found) < len(candidates):
                candidates = found
    for values in candidates:
        extended = _match(atom.args, values, binding, allowed)
        if extended is not None:
            yield from _join(schema, rest, extended, reached, allowed, by_value)


def ground(domain: Domain, problem: Problem, max_operators: int = MAX_OPERATORS) -> Task:
    """Ground ``problem`` of ``domain`` into a compact :class:`Task`.

    Raises :class:`~tooluse.errors.LimitReached` when more than ``max_operators``
    ground operators (or a formula expanding into too many disjuncts) would be built.
    """
    start = time.perf_counter()
    objects = problem.all_objects(domain)
    members = _objects_by_type(domain, objects)
    sorted_members = {t: sorted(m) for t, m in members.items()}
    schemas, goal = _schemas(domain, problem, sorted_members)
    fluent_preds = {e.predicate for s in schemas for e in s.effects}
    static_atoms = frozenset(a for a in problem.init if a[0] not in fluent_preds)

    allowed_of: list[dict[str, frozenset[str]]] = []
    for s in schemas:
        allowed: dict[str, frozenset[str]] = {}
        for name, types in zip(s.params, s.param_types):
            allowed[name] = frozenset().union(*(members.get(t, frozenset()) for t in types))
        allowed_of.append(allowed)
    # predicate -> (schema, the triggering atom's arguments, the other positive atoms)
    triggers: dict[str, list[tuple[int, tuple[str, ...], list[AtomFormula]]]] = {}
    for si, s in enumerate(schemas):
        for ai, atom in enumerate(s.pre.positive):
            rest = list(s.pre.positive[:ai] + s.pre.positive[ai + 1:])
            triggers.setdefault(atom.predicate, []).append((si, atom.args, rest))

    reached: set[Atom] = set()
    done: dict[str, list[tuple[str, ...]]] = {}
    queue: deque[Atom] = deque()
    seen_bindings: set[tuple[int, tuple[str, ...]]] = set()
    raw_ops: list[tuple[int, tuple[str, ...]]] = []

    def push(atom: Atom) -> None:
        if atom not in reached:
            reached.add(atom)
            queue.append(atom)

    def emit(si: int, binding: dict[str, str]) -> None:
        s = schemas[si]
        free = [p for p in s.params if p not in binding]
        if free:
            domains = [sorted(allowed_of[si][p]) for p in free]
            fulls: Iterable[dict[str, str]] = (
                {**binding, **dict(zip(free, values))} for values in itertools.product(*domains))
        else:  # every parameter bound by the preconditions (``full`` is only read)
            fulls = (binding,)
        for full in fulls:
            args = tuple([full[p] for p in s.params])
            if (si, args) in seen_bindings:
                continue
            seen_bindings.add((si, args))
            if any((full.get(l, l) == full.get(r, r)) != eq for l, r, eq in s.pre.equalities):
                continue
            if any(a.predicate not in fluent_preds and substitute(a, full) in static_atoms
                   for a in s.pre.negative):
                continue
            raw_ops.append((si, args))
            if len(raw_ops) > max_operators:
                raise LimitReached(
                    f"grounding '{problem.name}': more than {max_operators} ground operators "
                    f"(grounding limit); the task is too large")
            for a in s.adds:
                push(substitute(a, full))

    for atom in sorted(problem.init):
        push(atom)
    for si, s in enumerate(schemas):
        if not s.pre.positive:
            emit(si, {})
    by_value: dict[tuple[str, int, str], list[tuple[str, ...]]] = {}
    while queue:
        atom = queue.popleft()
        values = atom[1:]
        done.setdefault(atom[0], []).append(values)
        for k, v in enumerate(values):
            by_value.setdefault((atom[0], k, v), []).append(values)
        for si, trigger_args, rest in triggers.get(atom[0], ()):
            first = _match(trigger_args, values, {}, allowed_of[si])
            if first is None:
                continue
            for binding in _join(schemas[si], rest, first, done, allowed_of[si], by_value):
                emit(si, binding)

    return _build_task(domain, problem, schemas, goal, raw_ops, reached, static_atoms,
                       fluent_preds, start)
