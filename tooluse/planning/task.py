"""The grounded task: facts numbered, states as integer bit sets, operators as masks.

A :data:`State` is a plain ``int`` (bit ``i`` set = fact ``task.facts[i]`` true):
immutable, hashable, and the fastest value Python has for set operations.
Static facts (never changed by any action) are not part of states; they are in
``task.static_atoms``.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from .lazy_logger import get_logger
from .frozen_dataclass import field, frozen
from typing import NewType

from tooluse.errors import UnknownName

from .pddl.ast import Atom, Domain, Problem, format_atom
from .axiom_eval import AxiomEvaluator
from .task_index import bits, successor_index

__all__ = ["State", "Operator", "Task", "bits"]

_log = get_logger(__name__)

State = NewType("State", int)


@frozen
class Operator:
    """A ground action. Equal (and hashed) by schema, arguments and cost.

    ``preconditions`` are the positive fluent preconditions (static ones were
    checked at grounding time); the ``*_mask`` fields are the same sets as bit
    masks over the task's facts.
    """

    schema: str
    args: tuple[str, ...]
    cost: int | float = 1
    preconditions: frozenset[Atom] = field(default=frozenset(), compare=False, repr=False)
    add_effects: frozenset[Atom] = field(default=frozenset(), compare=False, repr=False)
    del_effects: frozenset[Atom] = field(default=frozenset(), compare=False, repr=False)
    negative_preconditions: frozenset[Atom] = field(default=frozenset(), compare=False, repr=False)
    #: ``(condition atoms, negated condition atoms, adds, deletes)`` of each ``when``.
    conditional_effects: tuple[tuple[frozenset[Atom], frozenset[Atom], frozenset[Atom],
                                     frozenset[Atom]], ...] = field(default=(), compare=False,
                                                                    repr=False)
    index: int = field(default=-1, compare=False, repr=False)
    pre_mask: int = field(default=0, compare=False, repr=False)
    neg_mask: int = field(default=0, compare=False, repr=False)
    add_mask: int = field(default=0, compare=False, repr=False)
    keep_mask: int = field(default=-1, compare=False, repr=False)  # ~del_mask
    #: ``conditional_effects`` as ``(pre_mask, neg_mask, add_mask, del_mask)``.
    cond_masks: tuple[tuple[int, int, int, int], ...] = field(default=(), compare=False,
                                                              repr=False)

    @property
    def name(self) -> str:
        """``(pick screw1 spot1)``."""
        return format_atom((self.schema, *self.args))

    def __str__(self) -> str:
        return self.name

    # -- on atom sets (see :mod:`.replay`) -----------------------------------------------
    def unmet(self, atoms: frozenset[Atom]) -> list[str]:
        """The fluent preconditions false in ``atoms``, as PDDL text (empty when it applies)."""
        bad = [format_atom(a) for a in sorted(self.preconditions) if a not in atoms]
        bad += [f"(not {format_atom(a)})" for a in sorted(self.negative_preconditions)
                if a in atoms]
        return bad

    def effects(self, atoms: frozenset[Atom]) -> tuple[frozenset[Atom], frozenset[Atom]]:
        """``(adds, deletes)`` in ``atoms``: the ``when`` effects whose conditions hold there
        included; an atom both added and deleted is added (as :meth:`Task.apply` does)."""
        if not self.conditional_effects:
            return self.add_effects, self.del_effects - self.add_effects
        adds, dels = set(self.add_effects), set(self.del_effects)
        for cond, neg, add, delete in self.conditional_effects:
            if cond <= atoms and not neg & atoms:
                adds |= add
                dels |= delete
        return frozenset(adds), frozenset(dels - adds)


@frozen(eq=False)
class Task:
    """A grounded planning task (see :func:`tooluse.planning.ground`)."""

    name: str
    facts: tuple[Atom, ...] = field(repr=False)
    init: State = field(repr=False)
    goal: frozenset[Atom] = field(repr=False)
    negative_goal: frozenset[Atom] = field(repr=False)
    operators: tuple[Operator, ...] = field(repr=False)
    static_atoms: frozenset[Atom] = field(repr=False)
    domain: Domain = field(repr=False)
    problem: Problem = field(repr=False)
    #: Reasons the goal can never hold, found while grounding (e.g. a false ``=``).
    goal_contradictions: tuple[str, ...] = field(default=(), repr=False)
    _index: Mapping[Atom, int] = field(default_factory=dict, repr=False)
    _goal_mask: int = field(default=0, repr=False)
    _neg_goal_mask: int = field(default=0, repr=False)
    _by_key: Mapping[int, tuple[Operator, ...]] = field(default_factory=dict, repr=False)
    _unkeyed: tuple[Operator, ...] = field(default=(), repr=False)
    #: The facts ``_by_key`` is keyed by.
    _key_mask: int = field(default=0, repr=False)
    #: Ground derived-predicate rules ``(head, body, negated body)``, by stratum.
    axioms: tuple[tuple[Atom, frozenset[Atom], frozenset[Atom]], ...] = field(default=(),
                                                                            repr=False)
    #: ``(head_bit, pre_mask, neg_mask)`` of the axioms, grouped by stratum.
    axiom_layers: tuple[tuple[tuple[int, int, int], ...], ...] = field(default=(), repr=False)
    derived_mask: int = field(default=0, repr=False)
    has_conditional_effects: bool = field(default=False, repr=False)
    #: Evaluates the axioms for :meth:`derive` and :meth:`apply` (``None``: no axioms).
    _axiom_eval: AxiomEvaluator | None = field(default=None, repr=False)

    @staticmethod
    def build(name: str, facts: Iterable[Atom], init: Iterable[Atom], goal: Iterable[Atom],
              negative_goal: Iterable[Atom], operators: Iterable[Operator],
              static_atoms: frozenset[Atom], domain: Domain, problem: Problem,
              goal_contradictions: tuple[str, ...] = (),
              axioms: Iterable[tuple[Atom, frozenset[Atom], frozenset[Atom]]] = (),
              strata: Mapping[str, int] | None = None) -> "Task":
        """Number the facts (in the given order) and compile operators to masks."""
        fact_list = tuple(facts)
        index = {f: i for i, f in enumerate(fact_list)}

        def mask(atoms: Iterable[Atom]) -> int:
            m = 0
            for a in atoms:
                m |= 1 << index[a]
            return m

        ops = []
        for i, op in enumerate(operators):
            cond = tuple((mask(c), mask(n), mask(a), mask(d))
                         for c, n, a, d in op.conditional_effects)
            ops.append(Operator(
                op.schema, op.args, op.cost, op.preconditions, op.add_effects, op.del_effects,
                op.negative_preconditions, op.conditional_effects, i, mask(op.preconditions),
                mask(op.negative_preconditions), mask(op.add_effects), ~mask(op.del_effects),
                cond))
        goal_set, neg_set = frozenset(goal), frozenset(negative_goal)
        by_key, unkeyed = successor_index(fact_list, ops)
        axiom_list = tuple(axioms)
        strata = strata or {}
        layers: dict[int, list[tuple[int, int, int]]] = {}
        derived = 0
        for head, body, neg in axiom_list:
            layers.setdefault(strata.get(head[0], 0), []).append(
                (1 << index[head], mask(body), mask(neg)))
            derived |= 1 << index[head]
        axiom_layers = tuple(tuple(layers[k]) for k in sorted(layers))
        task = Task(name, fact_list, State(mask(init)), goal_set, neg_set, tuple(ops),
                    static_atoms, domain, problem, goal_contradictions, index, mask(goal_set),
                    mask(neg_set), dict(by_key), unkeyed, sum(1 << k for k, _o in by_key),
                    axiom_list, axiom_layers, derived,
                    any(op.cond_masks for op in ops),
                    AxiomEvaluator(axiom_layers) if axiom_layers else None)
        if axiom_layers:
            object.__setattr__(task, "init", task.derive(task.init))
        return task

    def __repr__(self) -> str:
        return (f"Task(name={self.name!r}, facts={len(self.facts)}, "
                f"operators={len(self.operators)}, goal={len(self.goal)} facts)")

    # -- the search interface ------------------------------------------------------------
    @property
    def initial_state(self) -> State:
        return self.init

    def is_goal(self, state: State) -> bool:
        gm = self._goal_mask
        return (state & gm == gm and not state & self._neg_goal_mask
                and not self.goal_contradictions)

    def applicable(self, state: State) -> list[Operator]:
        """Operators applicable in ``state``, in a deterministic order."""
        result = [op for op in self._unkeyed
                  if state & op.pre_mask == op.pre_mask and not state & op.neg_mask]
        by_key = self._by_key
        for i in bits(state & self._key_mask):
            group = by_key.get(i)
            if group:
                result.extend(op for op in group
                              if state & op.pre_mask == op.pre_mask and not state & op.neg_mask)
        return result

    def apply(self, op: Operator, state: State) -> State:
        """The successor of ``state`` by ``op``: the effects whose conditions hold in
        ``state`` are applied, deletes first, then adds; derived facts are updated from
        ``state``'s (those the changed facts can affect are recomputed), so ``state`` must
        have its derived facts right (as every state of the task has: the initial state,
        successors, :meth:`derive`'s results)."""
        succ = self.apply_basic(op, state)
        if self._axiom_eval is not None:
            succ = self._axiom_eval.update(state, succ)
        return State(succ)

    def apply_basic(self, op: Operator, state: State) -> int:
        """The basic facts of ``op``'s successor of ``state``; its derived facts are still
        ``state``'s (:meth:`complete` updates them). The basic facts alone decide the state:
        a search can tell a known successor before it pays for the derived facts."""
        if op.cond_masks:
            add, keep = op.add_mask, op.keep_mask
            for pre, neg, a, d in op.cond_masks:
                if state & pre == pre and not state & neg:
                    add |= a
                    keep &= ~d
            return (state & keep) | add
        return (state & op.keep_mask) | op.add_mask

    def complete(self, parent: State, succ: int) -> State:
        """``succ`` (from :meth:`apply_basic` on ``parent``) with its derived facts updated."""
        if self._axiom_eval is None:
            return State(succ)
        return State(self._axiom_eval.update(parent, succ))

    def successors(self, state: State) -> list[tuple[Operator, State]]:
        """``(operator, successor)`` for every applicable operator."""
        if self.has_conditional_effects or self.axiom_layers:
            apply = self.apply
            return [(op, apply(op, state)) for op in self.applicable(state)]
        return [(op, State((state & op.keep_mask) | op.add_mask)) for op in self.applicable(state)]

    def derive(self, state: int) -> State:
        """``state`` with its derived facts recomputed from its basic facts: the stratified
        fixpoint of the axioms (:class:`~.axiom_eval.AxiomEvaluator`)."""
        if self._axiom_eval is None:
            return State(state)
        return State(self._axiom_eval.evaluate(state))

    # -- atom views ----------------------------------------------------------------------
    def atoms(self, state: State) -> frozenset[Atom]:
        """The fluent facts true in ``state`` (static facts are in ``static_atoms``)."""
        facts = self.facts
        return frozenset(facts[i] for i in bits(state))

    def basic_atoms(self, state: State) -> frozenset[Atom]:
        """The fluent facts true in ``state`` other than derived ones (what a problem's
        ``:init`` or a perception states)."""
        return self.atoms(State(state & ~self.derived_mask))

    def state_from_atoms(self, atoms: Iterable[Atom]) -> State:
        """The state where exactly ``atoms`` hold; static atoms given must be true ones."""
        m = 0
        for a in atoms:
            a = tuple(a)
            i = self._index.get(a)
            if i is not None:
                m |= 1 << i
            elif a not in self.static_atoms:
                raise UnknownName("fact", format_atom(a), (format_atom(f) for f in self.facts),
                                  where=f"task '{self.name}'")
        return State(m)

    def fact_index(self, atom: Atom) -> int | None:
        """The bit of ``atom`` in states, or ``None`` if it is not a fluent fact of the task."""
        return self._index.get(atom)

    @property
    def goal_mask(self) -> int:
        return self._goal_mask
