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
guides the heuristics. :meth:`RelaxedTask.explore` runs a generalized Dijkstra over facts (as
Fast Downward's additive/max heuristics do): a group fires when its last
precondition is settled, at the sum (``additive=True``) or the max of its
precondition costs plus its cost. Integer costs use a bucket queue (no heap) whose
buckets are last-in first-out, as Fast Downward's: among supporters of equal cost the
one reached through the latest settled fact wins, which decides the relaxed plan and so
h^FF's preferred operators (first-found supporters are the operators listed first,
e.g. every load into the truck area nearest the door, which blocks the others).
"""

from __future__ import annotations

import heapq
import math
import weakref
from collections.abc import Sequence

from ..task import State, Task, bits
from .negated import negated_axioms

__all__ = ["RelaxedTask", "Exploration", "reachable_facts", "INF"]

INF = math.inf
_SHARED: "weakref.WeakKeyDictionary[Task, RelaxedTask]" = weakref.WeakKeyDictionary()


class Exploration:
    """Fact costs and best supporters (relaxed group indices; ``-1``: none or in the state)."""

    __slots__ = ("cost", "supporter")

    def __init__(self, cost: list[float], supporter: list[int]) -> None:
        self.cost, self.supporter = cost, supporter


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

    def __init__(self, task: Task) -> None:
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

    def extend(self, state: int) -> int:
        """``state`` with its complement facts set."""
        negmask = self.negmask
        return state | ((~state & negmask) << self.n_base) if negmask else state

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
        if self.integer_costs:
            return self._buckets(state, additive, is_goal, remaining)
        return self._heap(state, additive, is_goal, remaining)

    def _buckets(self, state: int, additive: bool, is_goal: bytes, remaining: int
                 ) -> Exploration:
        n = self.n_facts
        cost: list[float] = [INF] * n
        supporter = [-1] * n
        unsat = self.n_pre[:]
        acc = [0] * len(unsat)
        add, pre_of = self.add, self.pre_of
        op_cost: list[int] = self.op_cost  # type: ignore[assignment]  # integer costs here
        buckets: list[list[int]] = [[] for _ in range(64)]
        # cost 0: the state's facts; a group whose preconditions all hold fires at its cost
        fired = list(self.no_pre)
        for f in bits(state):
            cost[f] = 0
            if is_goal[f]:
                remaining -= 1
            for o in pre_of[f]:
                u = unsat[o] - 1
                unsat[o] = u
                if not u:
                    fired.append(o)
        if remaining == 0:
            return Exploration(cost, supporter)
        for o in fired:
            c = op_cost[o]
            for a in add[o]:
                if c < cost[a]:
                    cost[a] = c
                    supporter[a] = o
                    while len(buckets) <= c:
                        buckets.append([])
                    buckets[c].append(a)
        c = 0
        while c < len(buckets):
            bucket = buckets[c]
            while bucket:  # last in, first out (zero-cost groups add to this bucket)
                f = bucket.pop()
                if cost[f] != c:
                    continue
                if is_goal[f]:
                    remaining -= 1
                    if remaining == 0:
                        return Exploration(cost, supporter)
                # h^add sums the precondition costs, h^max takes the largest (the one
                # settled last: buckets are settled in increasing cost)
                for o in pre_of[f]:
                    u = unsat[o] - 1
                    unsat[o] = u
                    if additive:
                        acc[o] += c
                        if u:
                            continue
                        nc = acc[o] + op_cost[o]
                    elif u:
                        continue
                    else:
                        nc = c + op_cost[o]
                    for a in add[o]:
                        if nc < cost[a]:
                            cost[a] = nc
                            supporter[a] = o
                            try:
                                buckets[nc].append(a)
                            except IndexError:
                                while len(buckets) <= nc:
                                    buckets.append([])
                                buckets[nc].append(a)
            c += 1
        return Exploration(cost, supporter)

    def _heap(self, state: int, additive: bool, is_goal: bytes, remaining: int) -> Exploration:
        n = self.n_facts
        cost: list[float] = [INF] * n
        supporter = [-1] * n
        unsat = self.n_pre[:]
        acc = [0.0] * len(unsat)
        heap: list[tuple[float, int]] = []
        for f in bits(state):
            cost[f] = 0
            heap.append((0, f))
        add, op_cost, pre_of = self.add, self.op_cost, self.pre_of
        push, pop = heapq.heappush, heapq.heappop
        for o in self.no_pre:
            c = op_cost[o]
            for a in add[o]:
                if c < cost[a]:
                    cost[a] = c
                    supporter[a] = o
                    push(heap, (c, a))
        settled = bytearray(n)
        while heap:
            c, f = pop(heap)
            if c > cost[f] or settled[f]:
                continue
            settled[f] = 1
            if is_goal[f]:
                remaining -= 1
                if remaining == 0:
                    break
            for o in pre_of[f]:
                if additive:
                    acc[o] += c
                elif c > acc[o]:
                    acc[o] = c
                unsat[o] -= 1
                if unsat[o] == 0:
                    nc = acc[o] + op_cost[o]
                    for a in add[o]:
                        if nc < cost[a]:
                            cost[a] = nc
                            supporter[a] = o
                            push(heap, (nc, a))
        return Exploration(cost, supporter)


def reachable_facts(task: Task, state: State | None = None) -> frozenset[int]:
    """Indices of the facts reachable from ``state`` (default: init) ignoring deletes."""
    relaxed = RelaxedTask.of(task)
    result = relaxed.explore(task.init if state is None else state, additive=False, goals=())
    return frozenset(i for i, c in enumerate(result.cost[:relaxed.n_base]) if c < INF)
