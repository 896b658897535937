"""Open lists for greedy searches: a regular queue plus a preferred-operator queue.

Queues alternate; whenever the best heuristic value improves, the preferred
queue gets 1000 extra turns (Fast Downward's "boosted" dual queue). Entries are
``(h, insertion counter, payload)``, so ties break FIFO and deterministically.
"""

from __future__ import annotations

import heapq
from typing import Any

__all__ = ["AlternatingOpenList", "BOOST"]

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
