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

``excluded`` ground actions (``"(pick screw1 tray1)"``, as :attr:`Operator.name` writes
them) are never built: a caller that learnt that an action cannot be executed (the
executor's refinement, docs/refinement.md) plans without it, whatever the domain.
"""

from __future__ import annotations

import itertools
import time
from collections import deque
from collections.abc import Callable, Iterable, Iterator, Mapping

from tooluse.errors import LimitReached

from .lazy_logger import get_logger
from .limits import Budget
from .instantiate import substitute
from .normalize import Compiler, Conj, DerivedRule, EffectEntry, conj_literals
from .pddl.ast import (And, Atom, AtomFormula, Domain, Forall, Formula, Not, Problem, When,
                       TypedName)
from .build_task import Schema as _Schema
from .build_task import build_task as _build_task
from .task import Task

__all__ = ["ground", "excluded_keys", "MAX_OPERATORS", "GOAL_PREDICATE"]

_log = get_logger(__name__)


#: Most ground operators (and axiom rules) a task may have before grounding gives up.
MAX_OPERATORS = 2_000_000

GOAL_PREDICATE = "__goal"


def _scope(params: tuple[TypedName, ...]) -> dict[str, tuple[str, ...]]:
    return {p.name: p.types for p in params}


def _schemas(domain: Domain, problem: Problem, members: Mapping[str, list[str]],
             check: Callable[[], None]) -> tuple[list[_Schema], list[Conj]]:
    """One schema per action and per derived-predicate rule (complex conditions compiled
    into new derived predicates, :mod:`.normalize`), and the goal as a conjunction."""
    changed = {a.predicate for a in domain.axioms}
    for action in domain.actions:
        _effect_predicates(action.effect, changed)
    compiler = Compiler(members, check, frozenset(domain.predicates) - changed)
    schemas: list[_Schema] = []
    for action in domain.actions:
        scope = _scope(action.params)
        effects, costs = compiler.effects(action.effect, scope,
                                          f"the effect of action '{action.name}'",
                                          action.precondition)
        pre = compiler.condition(action.precondition, scope,
                                 f"the precondition of action '{action.name}'")
        if pre is None:
            continue  # never applicable
        adds = tuple(AtomFormula(e.predicate, e.args) for e in effects if e.positive)
        schemas.append(_Schema(action.name, "action", tuple(p.name for p in action.params),
                               tuple(p.types for p in action.params), conj_literals(pre),
                               tuple(effects), adds, tuple(costs)))
        check()
    rules: list[DerivedRule] = []
    for axiom in domain.axioms:
        scope = _scope(axiom.params)
        names = tuple(p.name for p in axiom.params)
        types = tuple(p.types for p in axiom.params)
        for body, lifted in compiler.rules_for(axiom.body, scope,
                                               f"derived predicate '{axiom.predicate}'"):
            rules.append(DerivedRule(axiom.predicate, names + tuple(n for n, _t in lifted),
                                     types + tuple(t for _n, t in lifted), body, len(names)))
    goal_rules = compiler.rules_for(problem.goal, {}, "the goal", distribute=False)
    if len(goal_rules) <= 1 and not any(lifted for _b, lifted in goal_rules):
        goal: list[Conj] = [body for body, _l in goal_rules]  # a conjunction, or false
    else:  # a disjunctive goal (or none) becomes one derived fact with a rule per disjunct
        rules.extend(DerivedRule(GOAL_PREDICATE, tuple(n for n, _t in lifted),
                                 tuple(t for _n, t in lifted), body, 0)
                     for body, lifted in goal_rules)
        goal = [((True, GOAL_PREDICATE, ()),)]
    for rule in rules + compiler.rules:
        head = EffectEntry((), True, rule.predicate, rule.head_args)
        schemas.append(_Schema(rule.predicate, "axiom", rule.params, rule.param_types,
                               conj_literals(rule.body), (head,),
                               (AtomFormula(rule.predicate, rule.head_args),), ()))
    return schemas, goal


def _effect_predicates(effect: Formula, out: set[str]) -> None:
    if isinstance(effect, AtomFormula):
        out.add(effect.predicate)
    elif isinstance(effect, Not):
        _effect_predicates(effect.arg, out)
    elif isinstance(effect, And):
        for part in effect.parts:
            _effect_predicates(part, out)
    elif isinstance(effect, (Forall, When)):
        _effect_predicates(effect.body if isinstance(effect, Forall) else effect.effect, out)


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


def _allowed_values(s: _Schema, members: Mapping[str, frozenset[str]]) -> dict[str, frozenset[str]]:
    """Parameter -> the objects of its type(s)."""
    allowed: dict[str, frozenset[str]] = {}
    for name, types in zip(s.params, s.param_types):
        allowed[name] = frozenset().union(*(members.get(t, frozenset()) for t in types))
    return allowed


def _triggers(schemas: list[_Schema]) -> dict[str, list[tuple[int, tuple[str, ...], list[AtomFormula]]]]:
    """Predicate -> (schema, the triggering atom's arguments, the other positive atoms)."""
    triggers: dict[str, list[tuple[int, tuple[str, ...], list[AtomFormula]]]] = {}
    for si, s in enumerate(schemas):
        for ai, atom in enumerate(s.pre.positive):
            rest = list(s.pre.positive[:ai] + s.pre.positive[ai + 1:])
            triggers.setdefault(atom.predicate, []).append((si, atom.args, rest))
    return triggers


def _full_bindings(s: _Schema, binding: dict[str, str], allowed: Mapping[str, frozenset[str]]
                   ) -> Iterable[dict[str, str]]:
    """``binding`` extended by every combination of the objects of its free parameters."""
    free = [p for p in s.params if p not in binding]
    if free:
        domains = [sorted(allowed[p]) for p in free]
        return ({**binding, **dict(zip(free, values))} for values in itertools.product(*domains))
    return (binding,)  # every parameter bound by the preconditions (``full`` is only read)


def _static_preconditions_hold(s: _Schema, full: Mapping[str, str], fluent_preds: set[str],
                               static_atoms: frozenset[Atom]) -> bool:
    """The equalities hold and no negated static precondition is an initial fact."""
    if any((full.get(l, l) == full.get(r, r)) != eq for l, r, eq in s.pre.equalities):
        return False
    return not any(a.predicate not in fluent_preds and substitute(a, full) in static_atoms
                   for a in s.pre.negative)


def excluded_keys(excluded: Iterable[str]) -> frozenset[tuple[str, ...]]:
    """``"(pick screw1 tray1)"`` -> ``("pick", "screw1", "tray1")`` (case-folded, as names are)."""
    keys = set()
    for name in excluded:
        words = name.strip().lstrip("(").rstrip(")").lower().split()
        if words:
            keys.add(tuple(words))
    return frozenset(keys)


def ground(domain: Domain, problem: Problem, max_operators: int = MAX_OPERATORS,
           budget: Budget | None = None, excluded: Iterable[str] = ()) -> Task:
    """Ground ``problem`` of ``domain`` into a compact :class:`Task`, without the
    ``excluded`` ground actions (names such as ``"(pick screw1 tray1)"``).

    Raises :class:`~tooluse.errors.LimitReached` when more than ``max_operators``
    ground operators (or a quantifier over too many objects) would be built, or when
    ``budget``'s time or memory limit is reached in any step.
    """
    start = time.perf_counter()
    budget = budget or Budget()
    objects = problem.all_objects(domain)
    members = _objects_by_type(domain, objects)
    sorted_members = {t: sorted(m) for t, m in members.items()}
    schemas, goal = _schemas(domain, problem, sorted_members,
                             budget.ticker("normalizing conditions", 16))
    budget.check("normalizing conditions")
    tick = budget.ticker("grounding")
    fluent_preds = {e.predicate for s in schemas for e in s.effects}
    static_atoms = frozenset(a for a in problem.init if a[0] not in fluent_preds)

    allowed_of = [_allowed_values(s, members) for s in schemas]
    triggers = _triggers(schemas)

    reached: set[Atom] = set()
    done: dict[str, list[tuple[str, ...]]] = {}
    queue: deque[Atom] = deque()
    seen_bindings: set[tuple[int, tuple[str, ...]]] = set()
    raw_ops: list[tuple[int, tuple[str, ...]]] = []
    banned = excluded_keys(excluded)

    def push(atom: Atom) -> None:
        if atom not in reached:
            reached.add(atom)
            queue.append(atom)

    def emit(si: int, binding: dict[str, str]) -> None:
        s = schemas[si]
        for full in _full_bindings(s, binding, allowed_of[si]):
            tick()
            args = tuple([full[p] for p in s.params])
            if (si, args) in seen_bindings:
                continue
            seen_bindings.add((si, args))
            if banned and s.kind == "action" and (s.name, *args) in banned:
                continue
            if not _static_preconditions_hold(s, full, fluent_preds, static_atoms):
                continue
            raw_ops.append((si, args))
            if len(raw_ops) > max_operators:
                raise LimitReached(
                    f"grounding '{problem.name}': more than {max_operators} ground operators "
                    f"(grounding limit); the task is too large")
            for a in s.adds:
                push(substitute(a, full))

    for init_atom in sorted(problem.init):
        push(init_atom)
    for si, s in enumerate(schemas):
        if not s.pre.positive:
            emit(si, {})
    by_value: dict[tuple[str, int, str], list[tuple[str, ...]]] = {}
    while queue:
        tick()
        fact = queue.popleft()
        values = fact[1:]
        done.setdefault(fact[0], []).append(values)
        for k, v in enumerate(values):
            by_value.setdefault((fact[0], k, v), []).append(values)
        for si, trigger_args, rest in triggers.get(fact[0], ()):
            first = _match(trigger_args, values, {}, allowed_of[si])
            if first is None:
                continue
            for binding in _join(schemas[si], rest, first, done, allowed_of[si], by_value):
                emit(si, binding)

    budget.check("grounding")
    return _build_task(domain, problem, schemas, goal, raw_ops, reached, static_atoms,
                       fluent_preds, start, budget.ticker("building the task"))
