"""Ground bindings of schema variants -> operators, axioms and the :class:`~.task.Task`.

Static facts are checked and dropped, conditional effects are grounded into
``(condition, adds, deletes)`` triples, action costs are evaluated, and derived
predicates get their strata.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from .lazy_logger import get_logger
from .frozen_dataclass import frozen

from tooluse.errors import InputError, PDDLSemanticError

from .axiom_rules import relevant_axioms, undominated
from .instantiate import Literals, substitute
from .normalize import Conj, EffectEntry, conj_literals
from .pddl.ast import EQUALITY, Atom, AtomFormula, Domain, Increase, Problem, format_atom
from .task import Operator, Task

__all__ = ["Schema", "build_task"]

_log = get_logger("tooluse.planning.grounding")
_UNCONDITIONAL: tuple[frozenset[Atom], frozenset[Atom]] = (frozenset(), frozenset())


@frozen
class Schema:
    """One conjunctive variant of an action (or of a derived-predicate rule)."""

    name: str
    kind: str  # "action" or "axiom"
    params: tuple[str, ...]
    param_types: tuple[tuple[str, ...], ...]
    pre: Literals
    effects: tuple[EffectEntry, ...]
    adds: tuple[AtomFormula, ...]  # every positive effect atom (conditional ones too)
    costs: tuple[Increase, ...]


def _cost(s: Schema, binding: Mapping[str, str], problem: Problem) -> int | float:
    if not problem.metric:
        return 1
    total = 0.0
    for inc in s.costs:
        value = inc.value
        if isinstance(value, tuple):
            key = (value[0], *(binding.get(a, a) for a in value[1:]))
            number = problem.numeric_init.get(key)
            if number is None:
                raise InputError(f"{problem.filename}: the cost of action '{s.name}' needs "
                                 f"{format_atom(key)}, which has no value in :init")
            value = number
        if value < 0:
            raise InputError(f"{problem.filename}: action '{s.name}' has the negative cost "
                             f"{value:g} for arguments {format_atom(tuple(binding.values()))}")
        total += value
    return int(total) if total == int(total) else total


def build_task(domain: Domain, problem: Problem, schemas: list[Schema], goal: list[Conj],
                raw_ops: list[tuple[int, tuple[str, ...]]], reached: set[Atom],
                static_atoms: frozenset[Atom], fluent_preds: set[str], start: float,
                tick: Callable[[], None] = lambda: None) -> Task:
    goal_pos, goal_neg, contradictions = _ground_goal(goal, reached, static_atoms, fluent_preds)
    fluents = {a for a in reached if a[0] in fluent_preds}
    facts = sorted(fluents | goal_pos)
    fact_set = set(facts)
    ops: list[Operator] = []
    axioms: list[tuple[Atom, frozenset[Atom], frozenset[Atom]]] = []
    seen_axioms: set[tuple[Atom, frozenset[Atom], frozenset[Atom]]] = set()
    used = goal_pos | goal_neg  # the atoms of every precondition, effect condition, goal
    # per schema: its fluent positive preconditions, as (predicate, args)
    fluent_pre = [[(a.predicate, a.args) for a in s.pre.positive if a.predicate in fluent_preds]
                  for s in schemas]
    effects_of = [[(e.condition, e.positive, e.predicate, e.args) for e in s.effects]
                  for s in schemas]
    for si, args in raw_ops:
        tick()
        s = schemas[si]
        binding = dict(zip(s.params, args))
        get = binding.get
        pre = frozenset([(p, *[get(x, x) for x in xs]) for p, xs in fluent_pre[si]])
        neg = frozenset(g for g in (substitute(a, binding) for a in s.pre.negative)
                        if g in fact_set)
        if s.kind == "axiom":
            head = substitute(AtomFormula(s.effects[0].predicate, s.effects[0].args), binding)
            key = (head, pre, neg)
            if key not in seen_axioms:
                seen_axioms.add(key)
                axioms.append(key)
            continue
        adds, dels, cond_effects = _ground_effects(effects_of[si], binding, fluent_preds,
                                                   static_atoms, reached, fact_set)
        used.update(pre, neg, *(c for cpre, cneg, _a, _d in cond_effects for c in (cpre, cneg)))
        if not dels and not cond_effects and adds <= pre:
            continue  # changes no state (e.g. drive t x x): never useful in a plan
        ops.append(Operator(s.name, args, _cost(s, binding, problem), pre, frozenset(adds),
                            frozenset(dels), neg, cond_effects))
    ops.sort(key=lambda o: (o.schema, o.args))
    ops = _dedupe_operators(ops)
    if axioms:
        axioms = relevant_axioms(axioms, used)
        heads = {a[0] for a in axioms}
        axioms = undominated(axioms)
        derived = {s.name for s in schemas if s.kind == "axiom"}
        facts = [f for f in facts if f[0] not in derived or f in heads]
        fact_set = set(facts)
    init = [a for a in problem.init if a in fact_set]
    strata = _strata(domain, schemas, fluent_preds)
    task = Task.build(problem.name, facts, init, sorted(goal_pos), sorted(goal_neg), ops,
                      static_atoms, domain, problem, tuple(contradictions),
                      axioms=sorted(axioms, key=lambda a: (strata.get(a[0][0], 0), a[0],
                                                           sorted(a[1]), sorted(a[2]))),
                      strata=strata)
    _log.info("grounded %s: %d facts, %d operators, %d axioms in %.3fs", problem.name,
              len(facts), len(ops), len(axioms), time.perf_counter() - start)
    return task


def _ground_goal(goal: list[Conj], reached: set[Atom], static_atoms: frozenset[Atom],
                 fluent_preds: set[str]) -> tuple[set[Atom], set[Atom], list[str]]:
    """The goal's fluent ``(positive, negative)`` atoms, and why it is false if it must be (a
    false formula, a negated static fact, a false equality)."""
    contradictions: list[str] = []
    goal_pos: set[Atom] = set()
    goal_neg: set[Atom] = set()
    if not goal:
        contradictions.append("the goal formula is false whatever the state")
        goal = [()]
    goal_literals = conj_literals(goal[0])
    pos_goal, neg_goal, eq_goal = (goal_literals.positive, goal_literals.negative,
                                   goal_literals.equalities)
    for a in pos_goal:
        g = substitute(a, {})
        if g[0] in fluent_preds or g not in static_atoms:
            goal_pos.add(g)
    for a in neg_goal:
        g = substitute(a, {})
        if g[0] not in fluent_preds and g in static_atoms:
            contradictions.append(f"goal requires (not {format_atom(g)}) but {format_atom(g)} "
                                  f"is a static fact of the initial state")
        elif g in reached:
            goal_neg.add(g)
    for left, right, equal in eq_goal:
        if (left == right) != equal:
            text = f"(= {left} {right})" if equal else f"(not (= {left} {right}))"
            contradictions.append(f"goal requires {text}, which is false")
    return goal_pos, goal_neg, contradictions


def _ground_effects(effects: list[tuple[Conj, bool, str, tuple[str, ...]]], binding: dict[str, str],
                    fluent_preds: set[str], static_atoms: frozenset[Atom], reached: set[Atom],
                    fact_set: set[Atom]) -> tuple[set[Atom], set[Atom], tuple[tuple[frozenset[Atom],
                    frozenset[Atom], frozenset[Atom], frozenset[Atom]], ...]]:
    """One operator's ``(adds, deletes, conditional effects)`` under ``binding``: deletes of
    facts that never hold are dropped, an add wins over a delete, and each conditional effect
    is ``(condition+, condition-, adds, deletes)``, sorted by its condition."""
    get = binding.get
    adds: set[Atom] = set()
    dels: set[Atom] = set()
    conditional: dict[tuple[frozenset[Atom], frozenset[Atom]], tuple[set[Atom], set[Atom]]] = {}
    for condition, positive, predicate, eargs in effects:
        if condition:
            cond = _ground_condition(condition, binding, fluent_preds, static_atoms,
                                     reached, fact_set)
            if cond is None:
                continue
        else:
            cond = _UNCONDITIONAL
        atom = (predicate, *[get(a, a) for a in eargs])
        if not positive and atom not in fact_set:
            continue
        if cond is _UNCONDITIONAL or cond == _UNCONDITIONAL:
            (adds if positive else dels).add(atom)
        else:
            entry = conditional.setdefault(cond, (set(), set()))
            entry[0 if positive else 1].add(atom)
    dels -= adds
    cond_effects: tuple[tuple[frozenset[Atom], frozenset[Atom], frozenset[Atom],
                              frozenset[Atom]], ...] = ()
    if conditional:
        cond_effects = tuple(
            (cpre, cneg, frozenset(cadd - adds), frozenset(cdel - adds))
            for (cpre, cneg), (cadd, cdel) in sorted(
                conditional.items(), key=lambda kv: (sorted(kv[0][0]), sorted(kv[0][1]))))
        cond_effects = tuple(c for c in cond_effects if c[2] or c[3])
    return adds, dels, cond_effects


def _dedupe_operators(ops: list[Operator]) -> list[Operator]:
    """Drop exact duplicates (same name, preconditions and effects) of disjunctive copies."""
    out: list[Operator] = []
    seen: set[tuple] = set()
    for op in ops:
        key = (op.schema, op.args, op.cost, op.preconditions, op.negative_preconditions,
               op.add_effects, op.del_effects, op.conditional_effects)
        if key not in seen:
            seen.add(key)
            out.append(op)
    return out


def _ground_condition(cond: Conj, binding: Mapping[str, str], fluent_preds: set[str],
                      static_atoms: frozenset[Atom], reached: set[Atom], fact_set: set[Atom]
                      ) -> tuple[frozenset[Atom], frozenset[Atom]] | None:
    """The fluent ``(positive, negative)`` atoms of an effect condition; ``None`` if it can
    never hold (a false static literal or equality, or an unreachable fact)."""
    pos: set[Atom] = set()
    neg: set[Atom] = set()
    for positive, pred, args in cond:
        ground = tuple(binding.get(a, a) for a in args)
        if pred == EQUALITY:
            if (ground[0] == ground[1]) != positive:
                return None
            continue
        atom = (pred, *ground)
        if pred not in fluent_preds:
            if (atom in static_atoms) != positive:
                return None
        elif positive:
            if atom not in reached:
                return None
            pos.add(atom)
        elif atom in fact_set:
            neg.add(atom)
    if pos & neg:
        return None
    return frozenset(pos), frozenset(neg)


def _strata(domain: Domain, schemas: list[Schema], fluent_preds: set[str]) -> dict[str, int]:
    """Stratum of every derived predicate: a rule's head is at least as high as the derived
    predicates it uses positively and higher than those it uses negatively."""
    derived = sorted({s.name for s in schemas if s.kind == "axiom"})
    level = {p: 0 for p in derived}
    edges = []
    for s in schemas:
        if s.kind != "axiom":
            continue
        for a in s.pre.positive:
            if a.predicate in level:
                edges.append((s.name, a.predicate, 0))
        for a in s.pre.negative:
            if a.predicate in level:
                edges.append((s.name, a.predicate, 1))
    changed = True
    while changed:
        changed = False
        for head, body, strict in edges:
            need = level[body] + strict
            if need > level[head]:
                if need > len(derived):
                    raise PDDLSemanticError(
                        domain.filename, 0, 0, f"derived predicates are not stratifiable: "
                        f"'{head}' depends negatively on itself through '{body}'")
                level[head] = need
                changed = True
    return level
