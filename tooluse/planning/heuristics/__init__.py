"""Heuristics: callables built from a :class:`~tooluse.planning.task.Task`."""

from __future__ import annotations

from .base import Heuristic, HeuristicFactory, PreferredHeuristic, supports_preferred
from .blind import BlindHeuristic
from .hadd import HAddHeuristic
from .hff import HFFHeuristic
from .hmax import HMaxHeuristic
from .lama import LamaHeuristic, LamaPlanPreferredHeuristic
from .landmarks import LandmarkCountHeuristic
from .lmcut import LMCutHeuristic
from .relaxed import RelaxedTask, reachable_facts

__all__ = [
    "HEURISTICS", "ADMISSIBLE", "Heuristic", "HeuristicFactory", "PreferredHeuristic", "supports_preferred",
    "BlindHeuristic", "HMaxHeuristic", "LMCutHeuristic", "LandmarkCountHeuristic", "LamaHeuristic", "HAddHeuristic", "HFFHeuristic", "RelaxedTask",
    "reachable_facts",
]

#: name -> factory(task) -> heuristic. The CLI's ``--heuristic`` choices.
HEURISTICS: dict[str, HeuristicFactory] = {
    "blind": BlindHeuristic,
    "hmax": HMaxHeuristic,
    "hadd": HAddHeuristic,
    "hff": HFFHeuristic,
    "lmcut": LMCutHeuristic,
    "lmcount": LandmarkCountHeuristic,
    "lama": LamaHeuristic,
    "lama-plan": LamaPlanPreferredHeuristic,
}

#: Heuristics that never overestimate: with ``astar`` they give cost-optimal plans.
ADMISSIBLE: frozenset[str] = frozenset({"blind", "hmax", "lmcut"})
