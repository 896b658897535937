"""h^FF (Hoffmann & Nebel): the cost of a relaxed plan, with helpful actions.

The relaxed plan is extracted from h^add best supporters (as in Fast Downward);
each operator counts once even when several of its (conditional) effect groups
are used. Preferred operators, by ``preferred``: ``"helpful"`` (the default) FF's
helpful actions, every applicable operator adding a *first subgoal* (a goal or
relaxed-plan precondition whose supporter is applicable in the state); ``"plan"``
Fast Downward's, the relaxed plan's operators applicable in the state (fewer:
on the tool-use domain FF's also put the held screw down on every clear spot);
``evaluate_both`` gives both sets (LAMA's two kinds of preferred queues).
"""

from __future__ import annotations

from tooluse.errors import UnknownName

from ..task import Operator, State, Task
from .ff_layers import LayeredFF
from .relaxed import INF, RelaxedTask

__all__ = ["HFFHeuristic"]


#: How preferred operators are chosen: ``"helpful"`` FF's helpful actions (the applicable
#: operators adding a subgoal the relaxed plan achieves at its first step), ``"plan"`` Fast
#: Downward's (the relaxed plan's operators applicable in the state).
PREFERRED_MODES = ("helpful", "plan")


class HFFHeuristic:
    """``h(state)`` is the relaxed plan cost; ``evaluate(state)`` also gives preferred
    operators (see :data:`PREFERRED_MODES`)."""

    def __init__(self, task: Task, layered: bool = False, preferred: str = "helpful") -> None:
        if preferred not in PREFERRED_MODES:
            raise UnknownName("preferred-operator mode", preferred, PREFERRED_MODES)
        self._mode = preferred
        self._relaxed = RelaxedTask.of(task)
        self._ops = task.operators
        costs = {c for c, o in zip(self._relaxed.op_cost, self._relaxed.owner) if o >= 0}
        self._layered = (LayeredFF(self._relaxed, task.operators, costs.pop() if costs else 1)
                         if layered and len(costs) <= 1 else None)

    def relaxed_plan(self, state: State) -> list[int] | None:
        """Relaxed group indices of a relaxed plan from ``state`` (``None``: dead end)."""
        found = self._relaxed.relaxed_plan(state)
        return None if found is None else found[0]

    def _value(self, plan: list[int]) -> float:
        owner, op_cost = self._relaxed.owner, self._relaxed.op_cost
        seen = set()
        total: float = 0
        for g in plan:
            o = owner[g]
            if o >= 0 and o not in seen:
                seen.add(o)
                total += op_cost[g]
        return total

    def __call__(self, state: State) -> float:
        if self._layered is not None:
            return self._layered.evaluate(state, False)[0]
        plan = self.relaxed_plan(state)
        return INF if plan is None else self._value(plan)

    def evaluate(self, state: State) -> tuple[float, frozenset[Operator]]:
        """``(h, preferred operators)``, all applicable in ``state``."""
        if self._layered is not None:
            return self._layered.evaluate(state)
        h, in_plan, helpful = self.evaluate_both(state)
        return h, in_plan if self._mode == "plan" else helpful

    def evaluate_both(self, state: State
                      ) -> tuple[float, frozenset[Operator], frozenset[Operator]]:
        """``(h, Fast Downward's preferred operators, FF's helpful actions)``."""
        found = self._relaxed.relaxed_plan_preferred(state)
        if found is None:
            return INF, frozenset(), frozenset()
        plan, _subgoals, in_plan, helpful = found
        ops = self._ops
        return (self._value(plan), frozenset([ops[o] for o in in_plan]),
                frozenset([ops[o] for o in helpful]))
