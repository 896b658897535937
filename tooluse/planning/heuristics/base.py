"""What a heuristic is: a callable built from a task, mapping a state to a number.

``math.inf`` means the state is a proven dead end. A heuristic that can also
name preferred (helpful) operators offers ``evaluate(state) -> (h, preferred)``;
searches detect it with :func:`supports_preferred` and never import a heuristic.
"""

from __future__ import annotations

from collections.abc import Callable, Collection
from typing import Any, Protocol, runtime_checkable

__all__ = ["Heuristic", "PreferredHeuristic", "HeuristicFactory", "supports_preferred"]


@runtime_checkable
class Heuristic(Protocol):
    """``h(state) -> float`` (``math.inf`` for dead ends)."""

    def __call__(self, state: Any) -> float: ...


@runtime_checkable
class PreferredHeuristic(Heuristic, Protocol):
    """A heuristic that also returns preferred operators for the evaluated state."""

    def evaluate(self, state: Any) -> tuple[float, Collection[Any]]: ...


HeuristicFactory = Callable[[Any], Heuristic]


def supports_preferred(heuristic: object) -> bool:
    """Whether ``heuristic`` offers ``evaluate(state) -> (h, preferred operators)``."""
    return callable(getattr(heuristic, "evaluate", None))
