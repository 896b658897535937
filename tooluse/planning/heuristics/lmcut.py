"""LM-cut (Helmert & Domshlak 2009): an admissible landmark heuristic.

Each round computes h^max under the current (reduced) costs, picks for every
relaxed operator its precondition choice function (the precondition of largest
h^max), finds the goal zone (facts that reach the goal through zero-cost
operators of the justification graph), and cuts the operators leaving the part
reachable from the state without entering the goal zone. The cut's cheapest
cost is added to h and subtracted from the cut's operators; stop when the
goal's h^max is 0. Derived-predicate rules are zero-cost relaxed operators.
Conditional effects would make the per-effect split inadmissible, so tasks with
them are refused.
"""

from __future__ import annotations

import heapq

from tooluse.errors import InputError

from ..task import State, Task, bits
from .relaxed import INF, RelaxedTask

__all__ = ["LMCutHeuristic"]


class LMCutHeuristic:
    """``h(state)``: the LM-cut value (``inf`` on relaxed dead ends). Admissible."""

    def __init__(self, task: Task) -> None:
        if task.has_conditional_effects:
            raise InputError("heuristic 'lmcut' does not support conditional effects; valid "
                             "choices for this task: blind, hmax (admissible), hadd, hff")
        relaxed = RelaxedTask(task)
        self._extend = relaxed.extend
        n = relaxed.n_facts
        self._true, self._goal = n, n + 1
        self._pre = [p if p else (n,) for p in relaxed.pre] + [relaxed.goal or (n,)]
        self._add = list(relaxed.add) + [(n + 1,)]
        self._cost = list(relaxed.op_cost) + [0]
        self._n_facts = n + 2
        self._pre_of: list[list[int]] = [[] for _ in range(n + 2)]
        for o, pre in enumerate(self._pre):
            for f in pre:
                self._pre_of[f].append(o)
        self._n_pre = [len(p) for p in self._pre]
        self._integer = all(float(c).is_integer() for c in self._cost)
        if self._integer:
            self._cost = [int(c) for c in self._cost]
        self._adders: list[list[int]] = [[] for _ in range(n + 2)]
        for o, add in enumerate(self._add):
            for f in add:
                self._adders[f].append(o)

    def _hmax_buckets(self, init: list[int], cost: list[int]) -> tuple[list[float], list[int]]:
        """:meth:`_hmax` with a bucket queue (integer costs)."""
        hmax: list[float] = [INF] * self._n_facts
        pcf = [-1] * len(self._pre)
        unsat = self._n_pre[:]
        for f in init:
            hmax[f] = 0
        buckets: list[list[int]] = [list(init)]
        pre_of, add = self._pre_of, self._add
        c = 0
        while c < len(buckets):
            for f in buckets[c]:
                if hmax[f] != c:
                    continue
                for o in pre_of[f]:
                    u = unsat[o] - 1
                    unsat[o] = u
                    if not u:
                        pcf[o] = f
                        nc = c + cost[o]
                        for a in add[o]:
                            if nc < hmax[a]:
                                hmax[a] = nc
                                while len(buckets) <= nc:
                                    buckets.append([])
                                buckets[nc].append(a)
            buckets[c] = []
            c += 1
        return hmax, pcf

    def _hmax(self, init: list[int], cost: list[float]) -> tuple[list[float], list[int]]:
        """h^max of every fact and the precondition choice (``-1``: not reached) of every
        operator."""
        hmax: list[float] = [INF] * self._n_facts
        pcf = [-1] * len(self._pre)
        unsat = [len(p) for p in self._pre]
        heap = [(0, f) for f in init]
        for f in init:
            hmax[f] = 0
        pre_of, add = self._pre_of, self._add
        push, pop = heapq.heappush, heapq.heappop
        while heap:
            c, f = pop(heap)
            if c > hmax[f]:
                continue
            for o in pre_of[f]:
                unsat[o] -= 1
                if unsat[o] == 0:
                    pcf[o] = f  # the last precondition settled has the largest h^max
                    nc = c + cost[o]
                    for a in add[o]:
                        if nc < hmax[a]:
                            hmax[a] = nc
                            push(heap, (nc, a))
        return hmax, pcf

    def __call__(self, state: State) -> float:
        init = [*bits(self._extend(state)), self._true]
        cost = self._cost[:]
        goal, add, adders = self._goal, self._add, self._adders
        total = 0.0
        hmax_of = self._hmax_buckets if self._integer else self._hmax
        while True:
            hmax, pcf = hmax_of(init, cost)
            if hmax[goal] == INF:
                return INF
            if hmax[goal] == 0:
                return total
            zone = {goal}
            stack = [goal]
            while stack:
                f = stack.pop()
                for o in adders[f]:
                    p = pcf[o]
                    if p >= 0 and cost[o] == 0 and p not in zone:
                        zone.add(p)
                        stack.append(p)
            by_pcf: dict[int, list[int]] = {}
            for o, p in enumerate(pcf):
                if p >= 0:
                    by_pcf.setdefault(p, []).append(o)
            seen = set(init)
            stack = list(init)
            cut: list[int] = []
            in_cut = set()
            while stack:
                f = stack.pop()
                for o in by_pcf.get(f, ()):
                    for a in add[o]:
                        if a in zone:
                            if o not in in_cut:
                                in_cut.add(o)
                                cut.append(o)
                        elif a not in seen:
                            seen.add(a)
                            stack.append(a)
            m = min(cost[o] for o in cut)
            total += m
            for o in cut:
                cost[o] -= m
