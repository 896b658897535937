"""The blind heuristic: 0 on goal states, the cheapest operator cost elsewhere."""

from __future__ import annotations

from ..task import State, Task

__all__ = ["BlindHeuristic"]


class BlindHeuristic:
    """Admissible and uninformed; turns A* into uniform-cost search."""

    def __init__(self, task: Task) -> None:
        self._task = task
        self._min_cost = min((op.cost for op in task.operators), default=0)

    def __call__(self, state: State) -> float:
        return 0 if self._task.is_goal(state) else self._min_cost
