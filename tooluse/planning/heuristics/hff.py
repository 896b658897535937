"""h^FF (Hoffmann & Nebel): the cost of a relaxed plan, with helpful actions.

The relaxed plan is extracted from h^add best supporters (as in Fast Downward);
each operator counts once even when several of its (conditional) effect groups
are used. The helpful (preferred) operators are the relaxed plan's operators
whose relaxed group is applicable in the evaluated state.
"""

from __future__ import annotations

from ..task import Operator, State, Task
from .ff_layers import LayeredFF
from .relaxed import INF, RelaxedTask

__all__ = ["HFFHeuristic"]


class HFFHeuristic:
    """``h(state)`` is the relaxed plan cost; ``evaluate(state)`` also gives helpful operators."""

    def __init__(self, task: Task, layered: bool = False) -> None:
        self._relaxed = RelaxedTask(task)
        self._ops = task.operators
        adders: list[list[int]] = [[] for _ in range(self._relaxed.n_facts)]
        for g, adds in enumerate(self._relaxed.add):
            for a in adds:
                adders[a].append(g)
        self._adders = adders
        costs = {c for c, o in zip(self._relaxed.op_cost, self._relaxed.owner) if o >= 0}
        self._layered = (LayeredFF(self._relaxed, task.operators, costs.pop() if costs else 1)
                         if layered and len(costs) <= 1 else None)

    def relaxed_plan(self, state: State) -> list[int] | None:
        """Relaxed group indices of a relaxed plan from ``state`` (``None``: dead end)."""
        relaxed = self._relaxed
        result = relaxed.explore(state, additive=True)
        cost, supporter, pre = result.cost, result.supporter, relaxed.pre
        stack = []
        for g in relaxed.goal:
            c = cost[g]
            if c == INF:
                return None
            if c > 0 or supporter[g] >= 0:
                stack.append(g)
        marked = bytearray(relaxed.n_facts)
        chosen: list[int] = []
        used = set()
        while stack:
            f = stack.pop()
            if marked[f]:
                continue
            marked[f] = 1
            o = supporter[f]
            if o < 0 or o in used:
                continue
            used.add(o)
            chosen.append(o)
            for p in pre[o]:
                if not marked[p] and (cost[p] > 0 or supporter[p] >= 0):
                    stack.append(p)
        return chosen

    def _value(self, plan: list[int]) -> float:
        owner, op_cost = self._relaxed.owner, self._relaxed.op_cost
        seen = set()
        total = 0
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
        """``(h, helpful operators)``; helpful ones are relaxed-plan operators applicable
        in ``state`` as far as positive preconditions go."""
        if self._layered is not None:
            return self._layered.evaluate(state)
        plan = self.relaxed_plan(state)
        if plan is None:
            return INF, frozenset()
        ops, relaxed = self._ops, self._relaxed
        owner, pre_mask, add = relaxed.owner, relaxed.pre_mask, relaxed.add
        state = relaxed.extend(state)
        # FF's helpful actions: every applicable operator adding a fact that the relaxed
        # plan achieves at its first layer (by an operator applicable in the state)
        first_layer = set()
        for g in plan:
            if state & pre_mask[g] == pre_mask[g]:
                first_layer.update(add[g])
        helpful = set()
        adders = self._adders
        for f in sorted(first_layer):
            if state >> f & 1:
                continue
            for g in adders[f]:
                o = owner[g]
                if o >= 0 and state & pre_mask[g] == pre_mask[g]:
                    op = ops[o]
                    if not state & op.neg_mask:
                        helpful.add(op)
        return self._value(plan), frozenset(helpful)
