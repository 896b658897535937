"""The state space an optimal search explores after pruning: stubborn sets and symmetries.

:class:`ReducedProblem` is a :class:`~.search.space.SearchProblem` over a task: its
successors are those of the operators kept by strong stubborn sets
(:mod:`.stubborn`), each mapped to its canonical state under the task's object
symmetries (:mod:`.symmetry`). Together they keep an optimal plan: from a kept
state, strong stubborn sets keep a plan of the same cost and length that starts
with a kept operator, and the canonical form of its successor, being symmetric to
it, has plans of the same costs and lengths; by induction on the plan length the
search reaches the goal at optimal cost. (Wehrle, Helmert, Shleyfman & Katz 2015,
"Integrating partial order reduction and symmetry elimination for cost-optimal
classical planning", IJCAI, study this combination.)
A path found over canonical states is turned into a plan of the task by
:meth:`lift`.
"""

from __future__ import annotations

from collections.abc import Iterable

from .stubborn import StubbornSets
from .symmetry import ObjectSymmetries
from .task import Operator, State, Task

__all__ = ["ReducedProblem"]


class ReducedProblem:
    """``task``'s state space with ``pruning`` (or none) and ``symmetries`` (or none)."""

    def __init__(self, task: Task, pruning: StubbornSets | None = None,
                 symmetries: ObjectSymmetries | None = None) -> None:
        self.task = task
        self.pruning = pruning
        self.symmetries = symmetries if symmetries else None
        self.initial_state = (self.symmetries.canonical(task.init) if self.symmetries
                              else task.init)
        self._plain = not (task.has_conditional_effects or task.axiom_layers)

    def is_goal(self, state: State) -> bool:
        return self.task.is_goal(state)

    def successors(self, state: State) -> list[tuple[Operator, State]]:
        task = self.task
        ops = task.applicable(state)
        if self.pruning is not None:
            ops = self.pruning.prune(state, ops)
        if self._plain:
            succ = [(op, State((state & op.keep_mask) | op.add_mask)) for op in ops]
        else:
            succ = [(op, task.apply(op, state)) for op in ops]
        if self.symmetries is not None:
            canonical = self.symmetries.canonical
            return [(op, canonical(s)) for op, s in succ]
        return succ

    def lift(self, path: Iterable[Operator]) -> tuple[Operator, ...]:
        """The plan of the task for a ``path`` found in this space."""
        if self.symmetries is None:
            return tuple(path)
        return self.symmetries.lift(path)
