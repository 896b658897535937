"""h^FF (Hoffmann & Nebel): the cost of a relaxed plan, with helpful actions.

The relaxed plan is extracted from h^add best supporters (as in Fast Downward);
the helpful (preferred) operators are the relaxed plan's operators whose
preconditions hold in the evaluated state.
"""

from __future__ import annotations

from ..task import Operator, State, Task
from .relaxed import INF, RelaxedTask

__all__ = ["HFFHeuristic"]


class HFFHeuristic:
    """``h(state)`` is the relaxed plan cost; ``evaluate(state)`` also gives helpful operators."""

    def __init__(self, task: Task) -> None:
        self._relaxed = RelaxedTask(task)
        self._ops = task.operators

    def relaxed_plan(self, state: State) -> list[int] | None:
        """Indices of the operators of a relaxed plan from ``state`` (``None``: dead end)."""
        relaxed = self._relaxed
        result = relaxed.explore(state, additive=True)
        cost, supporter, pre = result.cost, result.supporter, relaxed.pre
        stack = []
        for g in relaxed.goal:
            if cost[g] == INF:
                return None
            if cost[g] > 0:
                stack.append(g)
        marked = bytearray(relaxed.n_facts)
        chosen: set[int] = set()
        while stack:
            f = stack.pop()
            if marked[f]:
                continue
            marked[f] = 1
            o = supporter[f]
            if o < 0 or o in chosen:
                continue
            chosen.add(o)
            for p in pre[o]:
                if not marked[p] and cost[p] > 0:
                    stack.append(p)
        return sorted(chosen)

    def __call__(self, state: State) -> float:
        plan = self.relaxed_plan(state)
        if plan is None:
            return INF
        op_cost = self._relaxed.op_cost
        return sum(op_cost[o] for o in plan)

    def evaluate(self, state: State) -> tuple[float, frozenset[Operator]]:
        """``(h, helpful operators)``; helpful ones are relaxed-plan operators applicable
        in ``state`` as far as positive preconditions go."""
        plan = self.relaxed_plan(state)
        if plan is None:
            return INF, frozenset()
        ops, op_cost = self._ops, self._relaxed.op_cost
        helpful = frozenset(ops[o] for o in plan if state & ops[o].pre_mask == ops[o].pre_mask)
        return sum(op_cost[o] for o in plan), helpful
