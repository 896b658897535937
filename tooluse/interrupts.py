"""Interrupts (SIGINT, SIGTERM, SIGHUP): how the CLI stops, and how writes are kept whole.

Two pieces, standard library only, so every layer may use them:

- :func:`install` (the CLI, once, first thing in ``main``): each of the three signals raises
  :class:`tooluse.errors.Interrupted` (a ``KeyboardInterrupt`` carrying the signal, exit code
  128 + its number: 130 for Ctrl-C, 143 for SIGTERM, 129 for SIGHUP). Only the first signal
  raises; the process is then on its way out (saving what it has), and a second Ctrl-C must
  not cut that short, so later signals are only counted.
- :class:`Deferred` (library code around writes that must not be cut in half): while it is
  active the three signals are recorded instead of handled; when it ends, the first recorded
  one is sent again, so whatever handler was in place before (the CLI's, Python's default
  ``KeyboardInterrupt``, or the default action of SIGTERM) acts on it only after the writes.

Python runs signal handlers in the main thread only; in any other thread no handler can
interrupt the code, and :class:`Deferred` does nothing.
"""

from __future__ import annotations

import atexit
import signal
import threading
from collections.abc import Callable
from types import FrameType
from typing import Any

from tooluse.errors import Interrupted

__all__ = ["SIGNALS", "install", "Deferred", "exit_code"]

SIGNALS: tuple[int, ...] = tuple(
    s for s in (getattr(signal, n, None) for n in ("SIGINT", "SIGTERM", "SIGHUP")) if s is not None
)


def _main_thread() -> bool:
    return threading.current_thread() is threading.main_thread()


def install() -> Callable[[], None]:
    """The CLI's handlers: the first of SIGINT/SIGTERM/SIGHUP raises Interrupted, later ones are
    ignored. Returns ``disarm()``: from then on every signal is ignored (the process is ending
    with an exit code already decided). The handlers stay for the life of the process, and
    when it exits (``atexit``) the signals are set to SIG_IGN: Python would otherwise restore
    their default action while it shuts down, and a late signal would kill the process with
    an exit status that disagrees with the report."""
    raised: list[int] = []

    def disarm() -> None:
        raised.append(0)

    if not _main_thread():
        return disarm
    atexit.register(_ignore_signals)

    def handler(signum: int, frame: FrameType | None) -> None:
        if raised:  # already stopping: let the save finish
            return
        raised.append(signum)
        raise Interrupted(signum)

    for s in SIGNALS:
        signal.signal(s, handler)
    return disarm


def _ignore_signals() -> None:
    for s in SIGNALS:
        signal.signal(s, signal.SIG_IGN)


def exit_code(exc: BaseException) -> int:
    """The exit code of an interrupt: 128 + the signal (130 for a plain KeyboardInterrupt)."""
    return int(getattr(exc, "exit_code", 128 + int(signal.SIGINT)))


class Deferred:
    """``with Deferred() as d:`` records SIGINT/SIGTERM/SIGHUP instead of handling them.

    On exit the previous handlers come back and the first recorded signal is sent again
    (unless an interrupt is already propagating). :meth:`run_interruptible` runs a part of
    the block with the previous handlers (a long optional step, e.g. a video): an interrupt
    there ends only that part and is recorded like one that came during the block.
    """

    def __init__(self) -> None:
        self.pending: list[int] = []
        self._saved: dict[int, Any] | None = None

    def _record(self, signum: int, frame: FrameType | None) -> None:
        self.pending.append(signum)

    def _hold(self) -> None:
        if _main_thread() and self._saved is None:
            self._saved = {s: signal.signal(s, self._record) for s in SIGNALS}

    def _release(self) -> None:
        if self._saved is not None:
            for s, h in self._saved.items():
                signal.signal(s, h)
            self._saved = None

    def __enter__(self) -> Deferred:
        self._hold()
        return self

    def __exit__(self, exc_type: type[BaseException] | None, *rest: object) -> None:
        self._release()
        if self.pending and not (exc_type is not None and issubclass(exc_type, KeyboardInterrupt)):
            signal.raise_signal(self.pending[0])

    def run_interruptible(self, fn: Callable[[], object]) -> bool:
        """Run ``fn`` with the previous handlers; True if it ran to its end.

        An interrupt during ``fn`` ends it and is recorded like one during the block (False);
        with a signal already pending, ``fn`` is not started (False)."""
        if self.pending:
            return False
        try:
            self._release()
            fn()
            return True
        except KeyboardInterrupt as exc:
            self.pending.append(exit_code(exc) - 128)
            return False
        finally:
            self._hold()
