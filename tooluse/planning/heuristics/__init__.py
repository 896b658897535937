"""Heuristics: callables built from a :class:`~tooluse.planning.task.Task`."""

from __future__ import annotations

from .base import Heuristic, HeuristicFactory, PreferredHeuristic, supports_preferred
from .blind import BlindHeuristic
from .hadd import HAddHeuristic
from .hff import HFFHeuristic
from .hmax import HMaxHeuristic
from .relaxed import RelaxedTask, reachable_facts

__all__ = [
    "HEURISTICS", "Heuristic", "HeuristicFactory", "PreferredHeuristic", "supports_preferred",
    "BlindHeuristic", "HMaxHeuristic", "HAddHeuristic", "HFFHeuristic", "RelaxedTask",
    "reachable_facts",
]

#: name -> factory(task) -> heuristic. The CLI's ``--heuristic`` choices.
HEURISTICS: dict[str, HeuristicFactory] = {
    "blind": BlindHeuristic,
    "hmax": HMaxHeuristic,
    "hadd": HAddHeuristic,
    "hff": HFFHeuristic,
}
