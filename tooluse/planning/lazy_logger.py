"""Loggers that import :mod:`logging` only when a record can be emitted.

``python -m tooluse.planning`` should start fast, and importing :mod:`logging`
costs about as much as parsing a small task. While nothing has imported
:mod:`logging`, nothing can have configured a handler or a level, so debug and
info records would be dropped by the default root level (WARNING): they are
dropped here without importing it. Warnings and errors always go through
:mod:`logging`. Once some code has imported it, every call is passed on.
"""

from __future__ import annotations

import sys
from typing import Any

__all__ = ["LazyLogger", "get_logger"]


class LazyLogger:
    """The subset of :class:`logging.Logger` the planner uses."""

    __slots__ = ("name", "_logger")

    def __init__(self, name: str) -> None:
        self.name = name
        self._logger: Any = None

    def _real(self) -> Any:
        if self._logger is None:
            import logging
            self._logger = logging.getLogger(self.name)
        return self._logger

    def debug(self, msg: str, *args: object) -> None:
        if self._logger is not None or "logging" in sys.modules:
            self._real().debug(msg, *args)

    def info(self, msg: str, *args: object) -> None:
        if self._logger is not None or "logging" in sys.modules:
            self._real().info(msg, *args)

    def warning(self, msg: str, *args: object) -> None:
        self._real().warning(msg, *args)

    def error(self, msg: str, *args: object) -> None:
        self._real().error(msg, *args)


def get_logger(name: str) -> LazyLogger:
    """A :class:`LazyLogger` for ``name`` (a module's ``__name__``)."""
    return LazyLogger(name)
