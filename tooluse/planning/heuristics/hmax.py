"""h^max (Bonet & Geffner): the costliest goal fact under the max-relaxation. Admissible."""

from __future__ import annotations

from ..task import State, Task
from .relaxed import RelaxedTask

__all__ = ["HMaxHeuristic"]

class HMaxHeuristic:
    """``max`` over goal facts of their h^max cost; ``inf`` if one is unreachable."""

    def __init__(self, task: Task) -> None:
        self._relaxed = RelaxedTask.of(task)

    def __call__(self, state: State) -> float:
        relaxed = self._relaxed
        cost = relaxed.explore(state, additive=False).cost
        return max((cost[g] for g in relaxed.goal), default=0)
