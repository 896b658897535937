"""The relaxed exploration's Python loops (:meth:`.RelaxedTask.explore` runs them when
the C loop of ``_explore.c`` is not compiled or not usable): a generalized Dijkstra over
facts, as Fast Downward's additive/max heuristics run it. A group fires when its last
precondition is settled, at the sum (``additive=True``) or the max of its precondition
costs plus its cost. Integer costs use a bucket queue whose buckets are last-in first-out,
as Fast Downward's: among supporters of equal cost the one reached through the latest
settled fact wins, which decides the relaxed plan and so h^FF's preferred operators
(first-found supporters are the operators listed first, e.g. every load into the truck
area nearest the door, which blocks the others). Fractional or huge costs use one heap
that settles facts in the same order."""

from __future__ import annotations

import heapq
import math
from typing import TYPE_CHECKING

from ..task import bits

if TYPE_CHECKING:
    from .relaxed import RelaxedTask

__all__ = ["Exploration", "INF", "MAX_BUCKETS", "buckets", "extract", "heap", "preferred_owners"]

INF = math.inf
MAX_BUCKETS = 1 << 16  # past this cost the buckets give way to the heap (one list per cost)


class Exploration:
    """Fact costs and best supporters (relaxed group indices; ``-1``: none or in the state)."""

    __slots__ = ("cost", "supporter")

    def __init__(self, cost: list[float], supporter: list[int]) -> None:
        self.cost, self.supporter = cost, supporter


def settle_state(relaxed: RelaxedTask, state: int, is_goal: bytes, remaining: int
                 ) -> tuple[list[float], list[int], list[int], list[int], int]:
    """Cost 0 for the state's facts (ascending): the costs, supporters, unsatisfied
    precondition counts, the groups that fire at once (groups without preconditions
    first) and the goal facts still to settle."""
    n = relaxed.n_facts
    cost: list[float] = [INF] * n
    unsat = relaxed.n_pre[:]
    pre_of = relaxed.pre_of
    fired = list(relaxed.no_pre)
    for f in bits(state):
        cost[f] = 0
        if is_goal[f]:
            remaining -= 1
        for o in pre_of[f]:
            u = unsat[o] - 1
            unsat[o] = u
            if not u:
                fired.append(o)
    return cost, [-1] * n, unsat, fired, remaining


def buckets(relaxed: RelaxedTask, state: int, additive: bool, is_goal: bytes, remaining: int
             ) -> Exploration | None:
    """Generalized Dijkstra with one last-in first-out bucket per integer cost;
    ``None`` when a cost passes ``MAX_BUCKETS``."""
    cost, supporter, unsat, fired, remaining = settle_state(relaxed, state, is_goal, remaining)
    acc = [0] * len(unsat)
    add, pre_of = relaxed.add, relaxed.pre_of
    op_cost: list[int] = relaxed.op_cost  # type: ignore[assignment]  # integer costs here
    buckets: list[list[int]] = [[] for _ in range(64)]
    if remaining == 0:
        return Exploration(cost, supporter)
    for o in fired:
        c = op_cost[o]
        for a in add[o]:
            if c < cost[a]:
                cost[a] = c
                supporter[a] = o
                if c > MAX_BUCKETS:
                    return None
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
                            if nc > MAX_BUCKETS:  # one list per cost value: too many
                                return None
                            while len(buckets) <= nc:
                                buckets.append([])
                            buckets[nc].append(a)
        c += 1
    return Exploration(cost, supporter)

def heap(relaxed: RelaxedTask, state: int, additive: bool, is_goal: bytes, remaining: int
         ) -> Exploration:
    """The loop of :func:`buckets` over one heap ordered by (cost, latest push first),
    which settles facts in the same order: for fractional or very large costs."""
    cost, supporter, unsat, fired, remaining = settle_state(relaxed, state, is_goal, remaining)
    acc: list[float] = [0] * len(unsat)
    add, op_cost, pre_of = relaxed.add, relaxed.op_cost, relaxed.pre_of
    if remaining == 0:
        return Exploration(cost, supporter)
    heap: list[tuple[float, int, int]] = []
    push, pop = heapq.heappush, heapq.heappop
    seq = 0
    for o in fired:
        for a in add[o]:
            if op_cost[o] < cost[a]:
                cost[a] = op_cost[o]
                supporter[a] = o
                seq -= 1
                push(heap, (op_cost[o], seq, a))
    while heap:
        c, _, f = pop(heap)
        if c != cost[f]:
            continue
        if is_goal[f]:
            remaining -= 1
            if remaining == 0:
                break
        for o in pre_of[f]:
            unsat[o] -= 1
            if additive:
                acc[o] += c
            if unsat[o]:
                continue
            nc = (acc[o] if additive else c) + op_cost[o]
            for a in add[o]:
                if nc < cost[a]:
                    cost[a] = nc
                    supporter[a] = o
                    seq -= 1
                    push(heap, (nc, seq, a))
    return Exploration(cost, supporter)


def extract(relaxed: RelaxedTask, result: Exploration) -> tuple[list[int], list[int]] | None:
    """``(relaxed plan groups, first subgoals)`` from h^add best supporters (``None``: a
    goal fact is unreachable): the first subgoals are the goal facts and relaxed-plan
    preconditions not true in the state whose supporter's preconditions all are (cost 0)."""
    cost, supporter, pre = result.cost, result.supporter, relaxed.pre
    stack = []
    for g in relaxed.goal:
        c = cost[g]
        if c == INF:
            return None
        if c > 0 or supporter[g] >= 0:
            stack.append(g)
    marked = bytearray(relaxed.n_facts)
    chosen: list[int] = []
    subgoals: list[int] = []
    used = set()
    while stack:
        f = stack.pop()
        if marked[f]:
            continue
        marked[f] = 1
        o = supporter[f]
        if o < 0:
            continue
        first = True
        for p in pre[o]:
            if cost[p] > 0:
                first = False
                break
        if first:
            subgoals.append(f)
        if o in used:
            continue
        used.add(o)
        chosen.append(o)
        for p in pre[o]:
            if not marked[p] and (cost[p] > 0 or supporter[p] >= 0):
                stack.append(p)
    return chosen, subgoals


def preferred_owners(relaxed: RelaxedTask, ext: int, plan: list[int], subgoals: list[int]
                     ) -> tuple[list[int], list[int]]:
    """Operator indices: the relaxed plan's (groups ``plan``) applicable in ``ext`` (a state
    with its complement facts), and FF's helpful actions, the applicable operators with a
    group adding one of ``subgoals``."""
    owner, pre_mask, adders = relaxed.owner, relaxed.pre_mask, relaxed.adders
    ops = relaxed.task.operators
    in_plan = {owner[g] for g in plan if owner[g] >= 0 and ext & pre_mask[g] == pre_mask[g]}
    helpful = set()
    for f in subgoals:
        for g in adders[f]:
            o = owner[g]
            if o >= 0 and ext & pre_mask[g] == pre_mask[g] and not ext & ops[o].neg_mask:
                helpful.add(o)
    return list(in_plan), list(helpful)
