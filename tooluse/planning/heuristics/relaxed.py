"""The delete relaxation of a task, compiled to integer lists for fast exploration.

Every operator becomes one *unary-effect group* (its unconditional adds) plus one
per conditional effect (its precondition and the condition, the effect's adds);
every derived-predicate rule becomes a zero-cost group. Negative conditions are
compiled away: a fact ``f`` tested false somewhere gets a complement fact
``not-f`` (bit ``n + f``), true in a state where ``f`` is false, added by the
operators that delete ``f`` (so dead ends such as "the hole is occupied for
ever" are seen by every relaxed heuristic); the complement of a derived fact
is added by zero-cost *negated rules* (:func:`.negated.negated_axioms`; also for the
negated literals of rule bodies, else such a rule would hold for free), as Fast
Downward's translator makes them, so a ``forall`` compiled into ``(not D)``
guides the heuristics. :meth:`RelaxedTask.explore` runs a generalized Dijkstra over facts
(as Fast Downward's additive/max heuristics do) with last-in first-out ties, which decide
h^FF's preferred operators (see :mod:`.relaxed_loops`).

The exploration is most of a greedy search's time, so with integer costs it runs in C
(``_explore.c``, built by pip where a C compiler is found: the same loop, the same
results); without the compiled module, with ``accelerated=False`` or past C's 64-bit
range, the Python loops of :mod:`.relaxed_loops` run.
"""

from __future__ import annotations

import weakref
from collections.abc import Sequence

from ..task import State, Task, bits
from .negated import negated_axioms
from .relaxed_loops import INF, Exploration, buckets, extract, heap, preferred_owners

try:
    from ._explore import Explorer
except ImportError:  # not compiled (no C compiler when installed): the Python loop runs
    Explorer = None  # type: ignore[misc, assignment]

__all__ = ["RelaxedTask", "Exploration", "reachable_facts", "INF"]

_SHARED: "weakref.WeakKeyDictionary[Task, RelaxedTask]" = weakref.WeakKeyDictionary()


class RelaxedTask:
    """Relaxed groups as index lists; ``pre_of[f]`` lists the groups with precondition ``f``;
    ``owner[g]`` is the operator index of group ``g`` (``-1`` for an axiom)."""

    @classmethod
    def of(cls, task: Task) -> "RelaxedTask":
        """The relaxed task of ``task``, built once and shared (it is never modified)."""
        relaxed = _SHARED.get(task)
        if relaxed is None:
            relaxed = _SHARED[task] = cls(task)
        return relaxed

    def __init__(self, task: Task, accelerated: bool = True) -> None:
        self.task = task
        base = len(task.facts)
        negmask = task._neg_goal_mask
        for op in task.operators:
            negmask |= op.neg_mask
            for _c, cneg, _a, _d in op.cond_masks:
                negmask |= cneg
        for layer in task.axiom_layers:  # a rule's negated body facts: kept, not relaxed away
            for _h, _b, neg in layer:
                negmask |= neg
        negated, negmask, n_aux = negated_axioms(task, negmask)
        #: Facts with a complement fact at bit ``n_base + f`` (derived ones included).
        self.negmask = negmask
        self.n_base = base
        self.n_facts = n = (2 * base if negmask else base) + n_aux
        full = (1 << base) - 1

        def pos(mask: int, neg: int) -> int:
            return mask | ((neg & negmask) << base)

        pre: list[tuple[int, ...]] = []
        add: list[tuple[int, ...]] = []
        cost: list[float] = []
        owner: list[int] = []
        pre_mask: list[int] = []
        for op in task.operators:
            op_pre = pos(op.pre_mask, op.neg_mask)
            op_add = pos(op.add_mask, ~op.keep_mask & full)
            if op_add or not op.cond_masks:
                pre.append(tuple(bits(op_pre)))
                add.append(tuple(bits(op_add)))
                cost.append(op.cost)
                owner.append(op.index)
                pre_mask.append(op_pre)
            for cpre, cneg, cadd, cdel in op.cond_masks:
                c_add = pos(cadd, cdel)
                if c_add:
                    m = op_pre | pos(cpre, cneg)
                    pre.append(tuple(bits(m)))
                    add.append(tuple(bits(c_add)))
                    cost.append(op.cost)
                    owner.append(op.index)
                    pre_mask.append(m)
        for layer in task.axiom_layers:
            for head, body, neg in layer:
                m = pos(body, neg)
                pre.append(tuple(bits(m)))
                add.append((head.bit_length() - 1,))
                cost.append(0)
                owner.append(-1)
                pre_mask.append(m)
        for body, added in negated:  # (not D): D's negated rules
            pre.append(tuple(bits(body)))
            add.append((added,))
            cost.append(0)
            owner.append(-1)
            pre_mask.append(body)
        self.pre, self.add, self.op_cost, self.owner, self.pre_mask = pre, add, cost, owner, pre_mask
        self.n_pre: list[int] = [len(p) for p in pre]
        self.pre_of: list[list[int]] = [[] for _ in range(n)]
        for o, p in enumerate(pre):
            for f in p:
                self.pre_of[f].append(o)
        self.no_pre: list[int] = [o for o, k in enumerate(self.n_pre) if k == 0]
        self.goal_mask = pos(task.goal_mask, task._neg_goal_mask)
        self.goal: tuple[int, ...] = tuple(bits(self.goal_mask))
        is_goal = bytearray(n)
        for g in self.goal:
            is_goal[g] = 1
        self.is_goal = bytes(is_goal)
        self.integer_costs = all(isinstance(c, int) or float(c).is_integer() for c in cost)
        if self.integer_costs:
            self.op_cost = [int(c) for c in cost]
        self._adders: list[list[int]] | None = None
        self._n_bytes = (n + 7) // 8
        self._explorer = self._compiled() if accelerated else None

    def _compiled(self) -> Explorer | None:
        """The C exploration of this task, where it is built and the costs are integers
        in 0..2^40."""
        costs = self.op_cost
        if Explorer is None or not self.integer_costs or \
                max(costs, default=0) > 1 << 40 or min(costs, default=0) < 0:
            return None
        return Explorer(self.pre_of, self.add, [int(c) for c in costs], self.owner)

    @property
    def adders(self) -> list[list[int]]:
        """``adders[f]``: the groups adding fact ``f``, ascending (built when first asked)."""
        if self._adders is None:
            self._adders = [[] for _ in range(self.n_facts)]
            for g, adds in enumerate(self.add):
                for a in adds:
                    self._adders[a].append(g)
        return self._adders

    @property
    def accelerated(self) -> bool:
        """Whether :meth:`explore` runs in C (``_explore.c``)."""
        return self._explorer is not None

    def extend(self, state: int) -> int:
        """``state`` with its complement facts set."""
        negmask = self.negmask
        return state | ((~state & negmask) << self.n_base) if negmask else state

    def relaxed_plan(self, state: State) -> tuple[list[int], list[int]] | None:
        """``(relaxed plan groups, first subgoals)`` of the h^add best supporters from
        ``state`` to the goal (:func:`.relaxed_loops.extract`); ``None``: a dead end."""
        args = self._c_plan_args(state)
        if self._explorer is not None and args is not None:
            try:
                return self._explorer.plan(*args)
            except OverflowError:  # a sum over 2^62: the Python loops below
                pass
        return extract(self, self.explore(state, additive=True))

    def relaxed_plan_preferred(self, state: State
                               ) -> tuple[list[int], list[int], list[int], list[int]] | None:
        """:meth:`relaxed_plan` and the indices of two kinds of preferred operators: the
        relaxed plan's operators applicable in ``state`` (Fast Downward's) and FF's helpful
        actions (applicable operators with a group adding a first subgoal)."""
        args = self._c_plan_args(state)
        if self._explorer is not None and args is not None:
            try:
                return self._explorer.plan(*args, True)
            except OverflowError:
                pass
        found = extract(self, self.explore(state, additive=True))
        if found is None:
            return None
        return (*found, *preferred_owners(self, self.extend(state), *found))

    def _c_plan_args(self, state: State) -> tuple[bytes, bytes, int, tuple[int, ...]] | None:
        """The C relaxed plan's arguments for ``state`` (``None``: the Python loops run)."""
        if self._explorer is None or not self.goal:
            return None
        ext = self.extend(state)
        left = len(self.goal) - (ext & self.goal_mask).bit_count()
        return ext.to_bytes(self._n_bytes, "little"), self.is_goal, left, self.goal

    def explore(self, state: State, additive: bool, goals: Sequence[int] | None = None
                ) -> Exploration:
        """Costs of reaching facts from ``state`` (a task state; complement facts are
        added here); stops once every goal fact is settled (``goals=()`` explores
        everything)."""
        state = State(self.extend(state))
        if goals is None:
            is_goal, remaining = self.is_goal, len(self.goal)
        else:
            marks = bytearray(self.n_facts)
            for g in goals:
                marks[g] = 1
            is_goal, remaining = bytes(marks), len(set(goals))
        if remaining == 0 and goals is None:
            return Exploration([0 if state >> f & 1 else INF for f in range(self.n_facts)],
                               [-1] * self.n_facts)
        if remaining == 0:
            remaining = -1  # explore everything
        if self._explorer is not None:
            left = remaining  # C counts down only the goal facts it settles
            if left > 0:
                mask = self.goal_mask if goals is None else sum(1 << g for g in set(goals))
                left -= (state & mask).bit_count()
            try:
                cost, supporter = self._explorer.run(state.to_bytes(self._n_bytes, "little"),
                                                     additive, is_goal, left)
                return Exploration(cost, supporter)
            except OverflowError:  # a sum over 2^62: the heap, with Python's integers
                return heap(self, state, additive, is_goal, remaining)
        if self.integer_costs:
            found = buckets(self, state, additive, is_goal, remaining)
            if found is not None:
                return found
        return heap(self, state, additive, is_goal, remaining)

def reachable_facts(task: Task, state: State | None = None) -> frozenset[int]:
    """Indices of the facts reachable from ``state`` (default: init) ignoring deletes."""
    relaxed = RelaxedTask.of(task)
    result = relaxed.explore(task.init if state is None else state, additive=False, goals=())
    return frozenset(i for i, c in enumerate(result.cost[:relaxed.n_base]) if c < INF)
