"""h^add (Bonet & Geffner): the sum of goal-fact costs under the additive relaxation."""

from __future__ import annotations

from ..task import State, Task
from .relaxed import RelaxedTask

__all__ = ["HAddHeuristic"]


class HAddHeuristic:
    """``sum`` over goal facts of their h^add cost; ``inf`` if one is unreachable.
    Informative but not admissible."""

    def __init__(self, task: Task) -> None:
        self._relaxed = RelaxedTask.of(task)

    def __call__(self, state: State) -> float:
        relaxed = self._relaxed
        cost = relaxed.explore(state, additive=True).cost
        return sum(cost[g] for g in relaxed.goal)
