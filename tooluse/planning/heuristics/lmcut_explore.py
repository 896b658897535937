"""The first h^max exploration of LM-cut, from scratch, over an :class:`~.lmcut_task.LMCutTask`.

Each function returns ``(hmax, pcf, indeg)``: the h^max of every fact (``inf``:
unreached), the precondition choice of every operator (the precondition settled
last, so one of largest h^max; ``never`` for an operator that did not fire) and
``indeg[f]``, the number of fired operators adding ``f`` (the justification
graph's edges into ``f``). The whole relaxed task is explored (an operator that
only fires above the goal's h^max still matters for the cut). The goal operator
is settled at the end, from its preconditions.
"""

from __future__ import annotations

import heapq
from typing import cast

from .lmcut_task import LMCutTask
from .relaxed import INF

__all__ = ["explore_unit", "explore_integer", "explore_heap"]

Exploration = tuple[list[float], list[int], list[int]]


def explore_unit(g: LMCutTask, init: list[int]) -> Exploration:
    """Every operator costs 1: breadth-first, layer by layer."""
    hmax: list[float] = [INF] * g.n_facts
    pcf = g.pcf0[:]
    unsat = g.n_pre[:]
    indeg = [0] * g.n_facts
    single_adds, multi, add = g.single_adds, g.multi, g.add
    for f in init:
        hmax[f] = 0
    key = g.rank.__getitem__
    layer = sorted(init, key=key)
    c = 1
    while layer:
        nxt = []
        for f in layer:
            for a in single_adds[f]:
                indeg[a] += 1
                if hmax[a] > c:
                    hmax[a] = c
                    nxt.append(a)
            for o in multi[f]:
                u = unsat[o] - 1
                unsat[o] = u
                if not u:
                    pcf[o] = f
                    for a in add[o]:
                        indeg[a] += 1
                        if hmax[a] > c:
                            hmax[a] = c
                            nxt.append(a)
        nxt.sort(key=key)
        layer = nxt
        c += 1
    _settle_goal(g, hmax, pcf, indeg)
    return hmax, pcf, indeg


def explore_integer(g: LMCutTask, init: list[int]) -> Exploration:
    """Integer costs (zero included): a bucket queue."""
    hmax: list[float] = [INF] * g.n_facts
    pcf = g.pcf0[:]
    unsat = g.n_pre[:]
    indeg = [0] * g.n_facts
    single, multi, add = g.single, g.multi, g.add
    cost = cast("list[int]", g.cost)  # this search is chosen only when every cost is an int
    for f in init:
        hmax[f] = 0
    buckets: list[list[int]] = [init[:]]
    key = g.rank.__getitem__
    c = 0
    while c < len(buckets):
        bucket = buckets[c]
        bucket.sort(key=key)
        for f in bucket:  # zero-cost operators append to the bucket being read
            if hmax[f] != c:
                continue
            for o in single[f]:
                nc = c + cost[o]
                for a in add[o]:
                    indeg[a] += 1
                    if nc < hmax[a]:
                        hmax[a] = nc
                        while len(buckets) <= nc:
                            buckets.append([])
                        buckets[nc].append(a)
            for o in multi[f]:
                u = unsat[o] - 1
                unsat[o] = u
                if not u:
                    pcf[o] = f
                    nc = c + cost[o]
                    for a in add[o]:
                        indeg[a] += 1
                        if nc < hmax[a]:
                            hmax[a] = nc
                            while len(buckets) <= nc:
                                buckets.append([])
                            buckets[nc].append(a)
        buckets[c] = []
        c += 1
    _settle_goal(g, hmax, pcf, indeg)
    return hmax, pcf, indeg


def explore_heap(g: LMCutTask, init: list[int]) -> Exploration:
    """Any non-negative costs: Dijkstra with a binary heap."""
    hmax: list[float] = [INF] * g.n_facts
    pcf = g.pcf0[:]
    unsat = g.n_pre[:]
    indeg = [0] * g.n_facts
    single, multi, add, cost = g.single, g.multi, g.add, g.cost
    heap: list[tuple[float, int, int]] = []
    rank = g.rank
    for f in init:
        hmax[f] = 0
        heap.append((0, rank[f], f))
    heapq.heapify(heap)
    settled = bytearray(g.n_facts)
    push, pop = heapq.heappush, heapq.heappop
    while heap:
        c, _, f = pop(heap)
        if settled[f] or c > hmax[f]:
            continue
        settled[f] = 1
        fired = list(single[f])
        for o in multi[f]:
            unsat[o] -= 1
            if not unsat[o]:
                pcf[o] = f
                fired.append(o)
        for o in fired:
            nc = c + cost[o]
            for a in add[o]:
                indeg[a] += 1
                if nc < hmax[a]:
                    hmax[a] = nc
                    push(heap, (nc, rank[a], a))
    _settle_goal(g, hmax, pcf, indeg)
    return hmax, pcf, indeg


def _settle_goal(g: LMCutTask, hmax: list[float], pcf: list[int], indeg: list[int]) -> None:
    best: float = -1
    choice = g.never
    rank = g.rank
    for p in g.pre[g.goal_op]:
        hp = hmax[p]
        if hp == INF:
            return
        if hp > best or (hp == best and rank[p] > rank[choice]):
            best, choice = hp, p
    hmax[g.goal] = best
    pcf[g.goal_op] = choice
    indeg[g.goal] = 1
