"""LAMA's heuristics for its first (greedy) iteration: h^FF and the landmark count together.

A lazy search keeps one queue per value and boosted preferred queues (see
``search/lazy.py``). Preferred operators come from h^FF only. By default there are two
kinds of them, each with its own preferred queues: the relaxed plan's operators
applicable in the state (Fast Downward's, kind 0) and FF's helpful actions (every
applicable operator adding a first-step subgoal of the relaxed plan, kind 1; a
superset). The first alone is greedy where the relaxed plan is right and stalls where
it is too narrow; the second alone prefers too much (e.g. putting a held object down
on every clear spot, since each such step adds a first-step subgoal). With both,
states reached by a relaxed-plan operator are in two boosted preferred queues, so
they come first, and the helpful actions still get boosted turns.
"""

from __future__ import annotations

from typing import Any

from tooluse.errors import UnknownName

from ..task import Operator, State, Task
from .hff import HFFHeuristic
from .landmarks import LandmarkCountHeuristic
from .relaxed import INF

__all__ = ["LAMA_PREFERRED_MODES", "LamaHeuristic", "LamaPlanPreferredHeuristic"]


#: LAMA's preferred-operator modes: ``"both"`` (the default) gives two kinds, Fast Downward's
#: relaxed-plan operators and FF's helpful actions (a superset); ``"helpful"``, ``"plan"`` one.
LAMA_PREFERRED_MODES = ("both", "helpful", "plan")


class LamaHeuristic:
    """h^FF and the landmark count side by side (``evaluate_all``), for LAMA-style searches
    that keep one queue (and preferred queues) per heuristic. As a plain callable it is
    h^FF. ``preferred`` (see :data:`LAMA_PREFERRED_MODES`): with ``"both"``,
    ``preferred_kinds`` is 2 and ``evaluate_all`` gives the relaxed plan's applicable
    operators and FF's helpful actions, so a search keeps boosted preferred queues for
    each: the first are greedy where the relaxed plan is right, the second recover where
    it is too narrow."""

    def __init__(self, task: Task, preferred: str = "both") -> None:
        if preferred not in LAMA_PREFERRED_MODES:
            raise UnknownName("preferred-operator mode", preferred, LAMA_PREFERRED_MODES)
        self._both = preferred == "both"
        self.preferred_kinds = 2 if self._both else 1
        self._ff = HFFHeuristic(task, preferred="helpful" if self._both else preferred)
        self._lm = LandmarkCountHeuristic(task)

    def notify(self, parent: State, state: State) -> None:
        self._lm.notify(parent, state)

    def evaluate_all(self, state: State) -> tuple[tuple[float, ...], Any]:
        """``((h_FF, h_LM), preferred)``: h^FF's preferred operators only, as in LAMA and
        Fast Downward's lama-first (the landmark count's would prefer every achiever of
        every open landmark, e.g. picking up any screw); with ``"both"`` a pair
        ``(relaxed-plan operators, helpful actions)``."""
        if self._both:
            hff, plan_ops, helpful = self._ff.evaluate_both(state)
            if hff == INF:
                return (INF, INF), (frozenset(), frozenset())
            return (hff, self._lm(state)), (plan_ops, helpful)
        hff, pff = self._ff.evaluate(state)
        if hff == INF:
            return (INF, INF), frozenset()
        return (hff, self._lm(state)), pff

    def evaluate(self, state: State) -> tuple[float, frozenset[Operator]]:
        return self._ff.evaluate(state)

    def __call__(self, state: State) -> float:
        return self._ff(state)


class LamaPlanPreferredHeuristic(LamaHeuristic):
    """:class:`LamaHeuristic` with Fast Downward's preferred operators (the relaxed plan's
    applicable operators): fewer, so greedier."""

    def __init__(self, task: Task) -> None:
        super().__init__(task, preferred="plan")

