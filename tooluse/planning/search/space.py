"""What every search shares: the problem protocol, options, statistics, plan extraction.

A search sees only ``initial_state``, ``is_goal(state)`` and
``successors(state) -> [(operator, state)]`` (operators carry ``.cost``), plus
an optional heuristic callable. Ties are broken by insertion order, so results
never depend on hashing.
"""

from __future__ import annotations

import resource
import sys
import time
from collections.abc import Callable, Hashable, Iterable
from ..frozen_dataclass import frozen
from typing import Any, Protocol

from tooluse.errors import LimitReached

__all__ = [
    "SearchProblem", "SearchOptions", "SearchStats", "SearchResult", "Counters", "Search",
    "extract_path", "Progress",
]


class SearchProblem(Protocol):
    """The state space a search explores."""

    @property
    def initial_state(self) -> Hashable: ...

    def is_goal(self, state: Any) -> bool: ...

    def successors(self, state: Any) -> Iterable[tuple[Any, Any]]: ...


#: ``progress(expanded, generated)``, called every ``progress_every`` expansions.
Progress = Callable[[int, int], None]


@frozen
class SearchOptions:
    """``weight`` for weighted A*; ``time_limit`` in seconds and ``memory_limit`` in MiB of
    peak resident memory (``None``: no limit); ``preferred`` lets greedy searches use the
    heuristic's preferred operators; ``progress`` is called every ``progress_every``
    expansions with ``(expanded, generated)``."""

    weight: float = 1.0
    time_limit: float | None = None
    preferred: bool = True
    memory_limit: float | None = None
    progress: Progress | None = None
    progress_every: int = 1000


@frozen
class SearchStats:
    """What a search did. ``initial_h`` is ``None`` for blind searches."""

    expanded: int = 0
    generated: int = 0
    evaluated: int = 0
    reopened: int = 0
    dead_ends: int = 0
    search_time_s: float = 0.0
    initial_h: float | None = None


@frozen
class SearchResult:
    """``path`` is the operator sequence, or ``None`` when the space was exhausted."""

    path: tuple[Any, ...] | None
    stats: SearchStats


class Counters:
    """Mutable counters plus the deadline; ``tick()`` raises :class:`LimitReached`."""

    __slots__ = ("expanded", "generated", "evaluated", "reopened", "dead_ends", "initial_h",
                 "_start", "_deadline", "_name", "_memory_kb", "_progress", "_every",
                 "_next_check")

    def __init__(self, name: str, options: SearchOptions) -> None:
        self.expanded = self.generated = self.evaluated = self.reopened = self.dead_ends = 0
        self.initial_h: float | None = None
        self._name = name
        self._start = time.perf_counter()
        limit = options.time_limit
        self._deadline = None if limit is None else self._start + limit
        self._memory_kb = None if options.memory_limit is None else options.memory_limit * 1024
        self._progress = options.progress
        self._every = max(1, int(options.progress_every))
        checks = [16] if (self._deadline is not None or self._memory_kb is not None) else []
        if self._progress is not None:
            checks.append(self._every)
        self._next_check = min(checks) if checks else sys.maxsize

    def tick(self) -> None:
        """Count one expansion; now and then check the limits and report progress."""
        self.expanded += 1
        if self.expanded >= self._next_check:
            self._check()

    def _check(self) -> None:
        n = self.expanded
        if self._progress is not None and n % self._every == 0:
            self._progress(n, self.generated)
        if self._deadline is not None and time.perf_counter() > self._deadline:
            raise LimitReached(
                f"{self._name}: time limit of {self._deadline - self._start:.3g} s reached "
                f"after {self.expanded} expansions and {self.generated} generated states")
        if self._memory_kb is not None:
            peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
            if peak > self._memory_kb:
                raise LimitReached(
                    f"{self._name}: memory limit of {self._memory_kb / 1024:.0f} MiB reached "
                    f"after {self.expanded} expansions (peak {peak / 1024:.0f} MiB)")
        nxt = []
        if self._deadline is not None or self._memory_kb is not None:
            nxt.append(n + 16)
        if self._progress is not None:
            nxt.append(n - n % self._every + self._every)
        self._next_check = min(nxt) if nxt else sys.maxsize

    def result(self, path: tuple[Any, ...] | None) -> SearchResult:
        stats = SearchStats(self.expanded, self.generated, self.evaluated, self.reopened,
                            self.dead_ends, time.perf_counter() - self._start, self.initial_h)
        return SearchResult(path, stats)


def extract_path(parents: dict[Any, tuple[Any, Any] | None], state: Any) -> tuple[Any, ...]:
    """Follow ``parents[state] = (parent, operator)`` back to the root (``None``)."""
    ops = []
    link = parents[state]
    while link is not None:
        parent, op = link
        ops.append(op)
        link = parents[parent]
    ops.reverse()
    return tuple(ops)


Search = Callable[[SearchProblem, Callable[[Any], float] | None, SearchOptions], SearchResult]
