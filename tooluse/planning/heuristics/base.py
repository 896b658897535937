"""What a heuristic is, and everything a search may ask of one.

A heuristic is a callable built from a task, ``h(state) -> float`` (``math.inf``: the
state is a proven dead end). It may offer more, each capability a protocol here:

- :class:`PreferredHeuristic`: ``evaluate(state) -> (h, preferred operators)``;
- :class:`MultiHeuristic` (LAMA): ``evaluate_all(state) -> (values, preferred)``, one
  value per queue; ``preferred_kinds`` is 1 (``preferred`` is one collection) or
  ``k > 1`` (a tuple of ``k`` collections, each with its own boosted queues);
- :class:`PathDependentHeuristic`: ``notify(parent, state)``, told each new transition
  before ``state`` is evaluated (e.g. the landmark count).

Searches ask through :func:`preferred_evaluator`, :func:`multi_valued` and
:func:`notifier` (never by probing attributes) and never import a heuristic.
"""

from __future__ import annotations

from collections.abc import Callable, Collection
from typing import Any, Protocol, runtime_checkable

__all__ = ["Heuristic", "PreferredHeuristic", "MultiHeuristic", "PathDependentHeuristic",
           "HeuristicFactory", "Evaluate", "supports_preferred", "preferred_evaluator",
           "multi_valued", "notifier"]


@runtime_checkable
class Heuristic(Protocol):
    """``h(state) -> float`` (``math.inf`` for dead ends)."""

    def __call__(self, state: Any) -> float: ...


@runtime_checkable
class PreferredHeuristic(Heuristic, Protocol):
    """A heuristic that also returns preferred operators for the evaluated state."""

    def evaluate(self, state: Any) -> tuple[float, Collection[Any]]: ...


@runtime_checkable
class MultiHeuristic(Heuristic, Protocol):
    """Several heuristic values per evaluation, for searches with one queue per value."""

    #: 1: ``evaluate_all``'s preferred operators are one collection; k > 1: a tuple of k.
    preferred_kinds: int

    def evaluate_all(self, state: Any) -> tuple[tuple[float, ...], Any]: ...


@runtime_checkable
class PathDependentHeuristic(Heuristic, Protocol):
    """A heuristic whose value depends on the path: told every transition first."""

    def notify(self, parent: Any, state: Any) -> None: ...


HeuristicFactory = Callable[[Any], Heuristic]
#: ``state -> (h, preferred operators)``
Evaluate = Callable[[Any], tuple[float, Collection[Any]]]

_NONE: frozenset[Any] = frozenset()


def supports_preferred(heuristic: object) -> bool:
    """Whether ``heuristic`` offers ``evaluate(state) -> (h, preferred operators)``."""
    return isinstance(heuristic, PreferredHeuristic)


def preferred_evaluator(heuristic: Callable[[Any], float] | None, use_preferred: bool
                        ) -> tuple[Evaluate, bool]:
    """``(evaluate, uses_preferred)``: ``evaluate(state) -> (h, preferred operators)``,
    with no preferred operators when the heuristic has none or they are not wanted;
    ``h = 0`` everywhere for ``heuristic=None``."""
    if heuristic is None:
        return (lambda _s: (0, _NONE)), False
    if use_preferred and isinstance(heuristic, PreferredHeuristic):
        return heuristic.evaluate, True
    return (lambda s: (heuristic(s), _NONE)), False


def multi_valued(heuristic: object) -> MultiHeuristic | None:
    """``heuristic`` as a :class:`MultiHeuristic`, or ``None`` if it gives one value."""
    return heuristic if isinstance(heuristic, MultiHeuristic) else None


def notifier(heuristic: object) -> Callable[[Any, Any], None] | None:
    """``heuristic.notify`` if it is path dependent, else ``None``."""
    return heuristic.notify if isinstance(heuristic, PathDependentHeuristic) else None
