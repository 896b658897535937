"""Domain + problem -> :class:`~.task.Task` by relaxed reachability.

Only operators whose preconditions are reachable from the initial state when
delete effects are ignored are built (a semi-naive fixpoint: a binding is found
when the last of its precondition facts is reached). Static facts (of
predicates no action changes) are checked here and removed from operators;
negative preconditions on facts that can never be true are dropped.
"""

from __future__ import annotations

import itertools
import logging
import time
from collections import deque
from collections.abc import Iterator, Mapping
from dataclasses import dataclass

from .instantiate import Literals, flatten, substitute
from .pddl.ast import Action, Atom, AtomFormula, Domain, Problem, format_atom
from .task import Operator, Task

__all__ = ["ground"]

_log = logging.getLogger(__name__)


@dataclass(frozen=True)
class _Schema:
    action: Action
    params: tuple[str, ...]
    pre: Literals
    adds: tuple[AtomFormula, ...]
    dels: tuple[AtomFormula, ...]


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
          reached: Mapping[str, list[tuple[str, ...]]], allowed: Mapping[str, frozenset[str]]
          ) -> Iterator[dict[str, str]]:
    if not remaining:
        yield binding
        return
    # the atom with the most bound arguments first
    best = max(range(len(remaining)),
               key=lambda k: sum(1 for a in remaining[k].args if a[0] != "?" or a in binding))
    atom = remaining[best]
    rest = remaining[:best] + remaining[best + 1:]
    for values in reached.get(atom.predicate, ()):
        extended = _match(atom.args, values, binding, allowed)
        if extended is not None:
            yield from _join(schema, rest, extended, reached, allowed)


def ground(domain: Domain, problem: Problem) -> Task:
    """Ground ``problem`` of ``domain`` into a compact :class:`Task`."""
    start = time.perf_counter()
    objects = problem.all_objects(domain)
    members = _objects_by_type(domain, objects)
    schemas = []
    for action in domain.actions:
        pre = flatten(action.precondition, f"the precondition of action '{action.name}'")
        eff = flatten(action.effect, f"the effect of action '{action.name}'")
        schemas.append(_Schema(action, tuple(p.name for p in action.params), pre,
                               eff.positive, eff.negative))
    fluent_preds = {a.predicate for s in schemas for a in s.adds + s.dels}
    static_atoms = frozenset(a for a in problem.init if a[0] not in fluent_preds)

    allowed_of: list[dict[str, frozenset[str]]] = []
    for s in schemas:
        allowed: dict[str, frozenset[str]] = {}
        for p in s.action.params:
            allowed[p.name] = frozenset().union(*(members.get(t, frozenset()) for t in p.types))
        allowed_of.append(allowed)
    triggers: dict[str, list[tuple[int, int]]] = {}
    for si, s in enumerate(schemas):
        for ai, atom in enumerate(s.pre.positive):
            triggers.setdefault(atom.predicate, []).append((si, ai))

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
        domains = [sorted(allowed_of[si][p]) for p in free]
        for values in itertools.product(*domains):
            full = dict(binding)
            full.update(zip(free, values))
            args = tuple(full[p] for p in s.params)
            if (si, args) in seen_bindings:
                continue
            seen_bindings.add((si, args))
            if any((full.get(l, l) == full.get(r, r)) != eq for l, r, eq in s.pre.equalities):
                continue
            if any(a.predicate not in fluent_preds and substitute(a, full) in static_atoms
                   for a in s.pre.negative):
                continue
            raw_ops.append((si, args))
            for a in s.adds:
                push(substitute(a, full))

    for atom in sorted(problem.init):
        push(atom)
    for si, s in enumerate(schemas):
        if not s.pre.positive:
            emit(si, {})
    while queue:
        atom = queue.popleft()
        done.setdefault(atom[0], []).append(atom[1:])
        for si, ai in triggers.get(atom[0], ()):
            s = schemas[si]
            first = _match(s.pre.positive[ai].args, atom[1:], {}, allowed_of[si])
            if first is None:
                continue
            rest = list(s.pre.positive[:ai] + s.pre.positive[ai + 1:])
            for binding in _join(s, rest, first, done, allowed_of[si]):
                emit(si, binding)

    return _build_task(domain, problem, schemas, raw_ops, reached, static_atoms, fluent_preds,
                       objects, start)


def _build_task(domain: Domain, problem: Problem, schemas: list[_Schema],
                raw_ops: list[tuple[int, tuple[str, ...]]], reached: set[Atom],
                static_atoms: frozenset[Atom], fluent_preds: set[str], objects: Mapping[str, str],
                start: float) -> Task:
    goal = flatten(problem.goal, "the goal")
    contradictions: list[str] = []
    goal_pos: set[Atom] = set()
    goal_neg: set[Atom] = set()
    for a in goal.positive:
        g = substitute(a, {})
        if g[0] in fluent_preds or g not in static_atoms:
            goal_pos.add(g)
    for a in goal.negative:
        g = substitute(a, {})
        if g[0] not in fluent_preds and g in static_atoms:
            contradictions.append(f"goal requires (not {format_atom(g)}) but {format_atom(g)} "
                                  f"is a static fact of the initial state")
        elif g in reached:
            goal_neg.add(g)
    for left, right, equal in goal.equalities:
        if (left == right) != equal:
            text = f"(= {left} {right})" if equal else f"(not (= {left} {right}))"
            contradictions.append(f"goal requires {text}, which is false")
    fluents = {a for a in reached if a[0] in fluent_preds}
    facts = sorted(fluents | goal_pos)
    fact_set = set(facts)
    ops: list[Operator] = []
    for si, args in raw_ops:
        s = schemas[si]
        binding = dict(zip(s.params, args))
        pre = frozenset(g for g in (substitute(a, binding) for a in s.pre.positive)
                        if g[0] in fluent_preds)
        neg = frozenset(g for g in (substitute(a, binding) for a in s.pre.negative)
                        if g in fact_set)
        adds = frozenset(substitute(a, binding) for a in s.adds)
        dels = frozenset(g for g in (substitute(a, binding) for a in s.dels)
                         if g in fact_set) - adds
        ops.append(Operator(s.action.name, args, 1, pre, adds, dels, neg))
    ops.sort(key=lambda o: (o.schema, o.args))
    init = [a for a in problem.init if a in fact_set]
    task = Task.build(problem.name, facts, init, sorted(goal_pos), sorted(goal_neg), ops,
                      static_atoms, domain, problem, tuple(contradictions))
    _log.info("grounded %s: %d facts, %d operators in %.3fs", problem.name, len(facts),
              len(ops), time.perf_counter() - start)
    return task
