"""A time and memory budget shared by every planner phase (parse, normalize, ground,
build the task, build the heuristic, search).

``check()`` raises :class:`~tooluse.errors.LimitReached` naming the phase and the limit;
phases call :meth:`Budget.ticker`'s cheap counter in their inner loops, so a blow-up in
any phase stops within milliseconds of the limit. Memory is the process's peak resident
size (``ru_maxrss``), as the searches measure it.
"""

from __future__ import annotations

import resource
import sys
import time
from collections.abc import Callable

from tooluse.errors import InputError, LimitReached

__all__ = ["Budget", "peak_mib"]


def peak_mib() -> float:
    """The peak resident memory of this process in MiB."""
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return peak / (1024 * 1024) if sys.platform == "darwin" else peak / 1024


class Budget:
    """``time_limit`` seconds from construction and ``memory_limit`` MiB of peak memory
    (``None``: unlimited)."""

    def __init__(self, time_limit: float | None = None, memory_limit: float | None = None
                 ) -> None:
        if time_limit is not None and not time_limit > 0:
            raise InputError(f"time limit must be a positive number of seconds, got "
                             f"{time_limit!r}")
        if memory_limit is not None and not memory_limit > 0:
            raise InputError(f"memory limit must be a positive number of MiB, got "
                             f"{memory_limit!r}")
        self.time_limit, self.memory_limit = time_limit, memory_limit
        self.start = time.perf_counter()
        self.deadline = None if time_limit is None else self.start + time_limit

    @property
    def limited(self) -> bool:
        return self.deadline is not None or self.memory_limit is not None

    def remaining(self) -> float | None:
        """Seconds left (at least a millisecond), ``None`` without a time limit."""
        if self.deadline is None:
            return None
        return max(self.deadline - time.perf_counter(), 1e-3)

    def check(self, phase: str) -> None:
        """Raise :class:`LimitReached` if a limit is reached, naming ``phase``."""
        if self.deadline is not None and time.perf_counter() > self.deadline:
            raise LimitReached(f"time limit of {self.time_limit:g} s reached while {phase}")
        if self.memory_limit is not None:
            peak = peak_mib()
            if peak > self.memory_limit:
                raise LimitReached(f"memory limit of {self.memory_limit:g} MiB reached while "
                                   f"{phase} (peak {peak:.0f} MiB)")

    def ticker(self, phase: str, every: int = 512) -> Callable[[], None]:
        """A callable for inner loops: checks the limits once every ``every`` calls (a
        no-op without limits)."""
        if not self.limited:
            return _nothing
        count = 0

        def tick() -> None:
            nonlocal count
            count += 1
            if count >= every:
                count = 0
                self.check(phase)

        return tick


def _nothing() -> None:
    return None
