"""Open lists for greedy searches: a regular queue plus a preferred-operator queue.

Queues alternate; whenever the best heuristic value improves, the preferred
queue gets 1000 extra turns (Fast Downward's "boosted" dual queue). Entries are
``(h, insertion counter, payload)``, so ties break FIFO and deterministically.
"""

from __future__ import annotations

import heapq
from typing import Any

__all__ = ["AlternatingOpenList", "TieredOpenList", "BOOST"]

BOOST = 1000


class AlternatingOpenList:
    """Two heaps; ``push(h, payload, preferred)`` puts into the regular heap and, if
    ``preferred``, also into the preferred one. A payload can come out twice: callers
    skip closed states."""

    __slots__ = ("_heaps", "_priority", "_counter", "_best_h", "_use_preferred")

    def __init__(self, use_preferred: bool) -> None:
        self._heaps: tuple[list[tuple[float, int, Any]], list[tuple[float, int, Any]]] = ([], [])
        self._priority = [0, 0]
        self._counter = 0
        self._best_h = float("inf")
        self._use_preferred = use_preferred

    def __bool__(self) -> bool:
        return bool(self._heaps[0] or self._heaps[1])

    def push(self, h: float, payload: Any, preferred: bool = False) -> None:
        self._counter += 1
        entry = (h, self._counter, payload)
        heapq.heappush(self._heaps[0], entry)
        if preferred and self._use_preferred:
            heapq.heappush(self._heaps[1], entry)

    def report_h(self, h: float) -> None:
        """Tell the open list a new state's h; boosts preferred operators on progress."""
        if h < self._best_h:
            self._best_h = h
            if self._use_preferred:
                self._priority[1] -= BOOST

    def pop(self) -> tuple[float, Any]:
        """``(h, payload)`` from the queue whose turn it is (the non-empty one with the
        lowest priority count; the regular queue on ties)."""
        heaps, priority = self._heaps, self._priority
        if not heaps[1]:
            which = 0
        elif not heaps[0]:
            which = 1
        else:
            which = 0 if priority[0] <= priority[1] else 1
        priority[which] += 1
        h, _, payload = heapq.heappop(heaps[which])
        return h, payload


class TieredOpenList:
    """One heap per evaluator plus, per kind of preferred operator, one preferred heap per
    evaluator (LAMA's lazy search): ``push(hs, payload, preferred)`` orders the payload in
    heap ``i`` by ``hs[i]``; ``preferred`` is a bit mask of the kinds that prefer it (``True``
    is kind 0). All preferred heaps get ``BOOST`` extra turns whenever some evaluator
    reaches a new best value."""

    __slots__ = ("_heaps", "_priority", "_counter", "_best", "_n", "_kinds")

    def __init__(self, n_evaluators: int, use_preferred: bool, kinds: int = 1) -> None:
        self._n = n_evaluators
        self._kinds = kinds if use_preferred else 0
        count = n_evaluators * (1 + self._kinds)
        self._heaps: list[list[tuple[float, int, Any]]] = [[] for _ in range(count)]
        self._priority = [0] * count
        self._counter = 0
        self._best = [float("inf")] * n_evaluators

    def __bool__(self) -> bool:
        return any(self._heaps)

    def push(self, hs: tuple[float, ...], payload: Any, preferred: int = 0) -> None:
        self._counter += 1
        c, heaps, n = self._counter, self._heaps, self._n
        push = heapq.heappush
        for i in range(n):
            push(heaps[i], (hs[i], c, payload))
        if preferred and self._kinds:
            for k in range(self._kinds):
                if preferred >> k & 1:
                    base = n * (1 + k)
                    for i in range(n):
                        push(heaps[base + i], (hs[i], c, payload))

    def report(self, hs: tuple[float, ...]) -> None:
        progress = False
        for i, h in enumerate(hs):
            if h < self._best[i]:
                self._best[i] = h
                progress = True
        if progress:
            for i in range(self._n, len(self._heaps)):
                self._priority[i] -= BOOST

    def pop(self) -> tuple[float, Any]:
        heaps, priority = self._heaps, self._priority
        which = -1
        for i, heap in enumerate(heaps):
            if heap and (which < 0 or priority[i] < priority[which]):
                which = i
        priority[which] += 1
        h, _, payload = heapq.heappop(heaps[which])
        return h, payload
