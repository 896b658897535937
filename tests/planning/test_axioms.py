"""Derived facts: the axiom evaluator (from scratch and updated from the parent state)
against a brute-force fixpoint on random stratified programs, and on the public ADL tasks
against the domains' own formulas evaluated on plain atom sets."""

from __future__ import annotations

import random
from pathlib import Path

import pytest

from tooluse.planning import ground, parse_domain, parse_problem
from tooluse.planning import axiom_eval
from tooluse.planning.axiom_eval import AxiomEvaluator
from tooluse.planning.axiom_rules import relevant_axioms, undominated
from tooluse.planning.instantiate import holds
from tooluse.planning.literals import bindings
from tooluse.planning.pddl.ast import And, AtomFormula, Exists, Forall, Formula, Not, Or

from .conftest import REPO

ADL = REPO / "tools" / "data" / "adl"

Layers = list[list[tuple[int, int, int]]]


def brute_force(layers: Layers, state: int) -> int:
    """Per stratum, test every rule until none fires."""
    derived = 0
    for layer in layers:
        for head, _pre, _neg in layer:
            derived |= head
    s = state & ~derived
    for layer in layers:
        changed = True
        while changed:
            changed = False
            for head, pre, neg in layer:
                if not s & head and s & pre == pre and not s & neg:
                    s |= head
                    changed = True
    return s


def random_program(rng: random.Random) -> tuple[Layers, int]:
    """Basic facts ``0..B-1``, then derived facts in strata; a rule's positive body may use
    its own stratum (recursion), its negated body only basic facts and lower strata."""
    n_basic = rng.randint(1, 8)
    strata = rng.randint(1, 4)
    fact = n_basic
    below = list(range(n_basic))  # facts a negated body may use
    layers: Layers = []
    for _k in range(strata):
        own = list(range(fact, fact + rng.randint(1, 6)))
        fact += len(own)
        usable = below + own
        layer = []
        for h in own:
            for _r in range(rng.randint(0, 3)):
                pre = neg = 0
                for f in rng.sample(usable, min(len(usable), rng.randint(0, 3))):
                    pre |= 1 << f
                for f in rng.sample(below, min(len(below), rng.randint(0, 2))):
                    neg |= 1 << f
                layer.append((1 << h, pre, neg))
        layers.append(layer)
        below += own
    return layers, n_basic


def test_evaluator_agrees_with_brute_force_on_random_stratified_programs():
    rng = random.Random(7)
    fired = 0
    for _ in range(300):
        layers, n_basic = random_program(rng)
        ev = AxiomEvaluator(layers)
        for _s in range(12):
            basic = rng.getrandbits(n_basic)
            parent = ev.evaluate(basic)
            assert parent == brute_force(layers, basic)
            fired += parent != basic
            # a successor: some basic facts flipped, the parent's derived facts carried
            succ = parent ^ rng.getrandbits(n_basic)
            assert ev.update(parent, succ) == brute_force(layers, succ)
            assert ev.update(parent, parent) == parent
    assert fired > 1000  # the programs derive something


def test_update_recomputes_only_the_cone_of_the_changed_facts():
    # d2 :- b0 ; d3 :- d2, not b1 (stratum 1) ; d4 :- b1
    layers = [[(1 << 2, 1 << 0, 0), (1 << 4, 1 << 1, 0)], [(1 << 3, 1 << 2, 1 << 1)]]
    ev = AxiomEvaluator(layers)
    assert ev.cone(1 << 0) == (1 << 2) | (1 << 3)
    assert ev.cone(1 << 1) == (1 << 3) | (1 << 4)
    parent = ev.evaluate(1 << 0)
    assert parent == 0b1101
    # a wrong derived fact outside the cone is kept: only the cone is recomputed
    assert ev.update(parent | 1 << 4, parent | 1 << 4 | 1 << 1) == 0b10111
    assert ev.update(parent, parent ^ 1) == 0


def test_the_update_cache_is_bounded(monkeypatch):
    monkeypatch.setattr(axiom_eval, "MAX_CACHED_RULES", 20)
    rng = random.Random(3)
    layers, n_basic = random_program(random.Random(11))
    ev = AxiomEvaluator(layers)
    for _ in range(200):
        parent = ev.evaluate(rng.getrandbits(n_basic))
        succ = parent ^ rng.getrandbits(n_basic)
        assert ev.update(parent, succ) == brute_force(layers, succ)
        rules, programs = ev.cache_size
        assert rules <= 20 or programs == 1


def test_relevance_keeps_what_conditions_use_and_dominance_drops_larger_bodies():
    d, e, g, u, b = ("d",), ("e",), ("g",), ("u",), ("b",)
    axioms = [(d, frozenset([b]), frozenset()), (d, frozenset([b, g]), frozenset()),
              (e, frozenset([d]), frozenset()), (g, frozenset(), frozenset([b])),
              (d, frozenset([d, b]), frozenset()), (u, frozenset(), frozenset([d]))]
    assert relevant_axioms(axioms, [g]) == [axioms[3]]
    assert relevant_axioms(axioms, [d, b]) == [axioms[0], axioms[1], axioms[3], axioms[4]]
    assert relevant_axioms(axioms, [u]) == [*axioms[:2], *axioms[3:]]  # through (not d)
    assert relevant_axioms(axioms, [b]) == []
    assert undominated(axioms) == [axioms[0], axioms[2], axioms[3], axioms[5]]


# -- the public ADL tasks --------------------------------------------------------------
def _polarities(formula: Formula, positive: bool, out: set[tuple[str, bool]]) -> None:
    if isinstance(formula, AtomFormula):
        out.add((formula.predicate, positive))
    elif isinstance(formula, Not):
        _polarities(formula.arg, not positive, out)
    elif isinstance(formula, (And, Or)):
        for part in formula.parts:
            _polarities(part, positive, out)
    elif isinstance(formula, (Exists, Forall)):
        _polarities(formula.body, positive, out)


def lifted_derived(domain, atoms: set, members) -> set:
    """``atoms`` with the domain's derived predicates added by their own formulas: per
    predicate stratum, every binding of every rule until none is new."""
    names = {a.predicate for a in domain.axioms}
    level = dict.fromkeys(names, 0)
    uses = {}
    for ax in domain.axioms:
        used: set[tuple[str, bool]] = set()
        _polarities(ax.body, True, used)
        uses.setdefault(ax.predicate, set()).update(u for u in used if u[0] in names)
    for _ in names:
        for head, used in uses.items():
            for pred, positive in used:
                level[head] = max(level[head], level[pred] + (not positive))
    atoms = set(atoms)
    for k in sorted(set(level.values())):
        changed = True
        while changed:
            changed = False
            for ax in (a for a in domain.axioms if level[a.predicate] == k):
                for b in bindings(ax.params, {}, members, "test"):
                    head = (ax.predicate, *(b[p.name] for p in ax.params))
                    if head not in atoms and holds(ax.body, b, atoms, members):
                        atoms.add(head)
                        changed = True
    return atoms


@pytest.mark.parametrize("folder", sorted(p.name for p in ADL.iterdir() if p.is_dir()))
def test_random_walks_on_public_adl_tasks_match_the_domain_formulas(folder):
    """Every step: the updated derived facts equal a fresh fixpoint; an operator applies
    exactly when its action's precondition holds on plain atoms (the domain's derived
    predicates computed from their own formulas); the goal test agrees with the goal's
    formula."""
    dpath, ppath = ADL / folder / "domain.pddl", ADL / folder / "task01.pddl"
    domain = parse_domain(dpath.read_text(), str(dpath))
    problem = parse_problem(ppath.read_text(), str(ppath), domain)
    task = ground(domain, problem)
    members: dict[str, list[str]] = {}
    for obj, typ in problem.all_objects(domain).items():
        for t in domain.ancestors(typ):
            members.setdefault(t, []).append(obj)
    actions = domain.action_map
    derived = {a.predicate for a in domain.axioms}
    rng = random.Random(folder)
    state = task.init
    seen_derived = 0
    for _step in range(6):
        assert task.derive(state) == state
        basic = {a for a in task.atoms(state) if a[0] not in derived
                 and not a[0].startswith("__")}
        atoms = lifted_derived(domain, basic | task.static_atoms, members)
        ours = task.atoms(state)
        ours_derived = {a for a in ours if a[0] in derived}
        assert ours_derived == {a for a in atoms
                                if a[0] in derived and task.fact_index(a) is not None}
        seen_derived += len(ours_derived)
        applicable = set(task.applicable(state))
        for op in task.operators:
            action = actions[op.schema]
            binding = dict(zip((p.name for p in action.params), op.args))
            assert (op in applicable) == holds(action.precondition, binding, atoms, members), \
                op.name
        assert task.is_goal(state) == holds(problem.goal, {}, atoms, members)
        if not applicable:
            break
        state = task.apply(rng.choice(sorted(applicable, key=lambda o: o.name)), state)
    assert seen_derived or not derived
