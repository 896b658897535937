"""The delete relaxation of a task, compiled to integer lists for fast exploration.

:meth:`RelaxedTask.explore` runs a generalized Dijkstra over facts (as in Fast
Downward's additive/max heuristics): an operator fires when its last
precondition is popped, at the sum (``additive=True``) or the max of its
precondition costs plus its own cost. Negative preconditions are ignored.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Sequence

from ..task import State, Task, bits

__all__ = ["RelaxedTask", "Exploration", "reachable_facts"]

INF = math.inf


class Exploration:
    """Fact costs and best supporters of one exploration (``-1``: none or in the state)."""

    __slots__ = ("cost", "supporter")

    def __init__(self, cost: list[float], supporter: list[int]) -> None:
        self.cost, self.supporter = cost, supporter


class RelaxedTask:
    """Operators as index lists; ``pre_of[f]`` lists operators with precondition ``f``."""

    def __init__(self, task: Task) -> None:
        self.task = task
        self.n_facts = len(task.facts)
        ops = task.operators
        self.pre: list[tuple[int, ...]] = [tuple(bits(op.pre_mask)) for op in ops]
        self.add: list[tuple[int, ...]] = [tuple(bits(op.add_mask)) for op in ops]
        self.op_cost: list[int] = [op.cost for op in ops]
        self.n_pre: list[int] = [len(p) for p in self.pre]
        self.pre_of: list[list[int]] = [[] for _ in range(self.n_facts)]
        for o, pre in enumerate(self.pre):
            for f in pre:
                self.pre_of[f].append(o)
        self.no_pre: list[int] = [o for o, n in enumerate(self.n_pre) if n == 0]
        self.goal: tuple[int, ...] = tuple(bits(task.goal_mask))
        is_goal = bytearray(self.n_facts)
        for g in self.goal:
            is_goal[g] = 1
        self.is_goal = bytes(is_goal)

    def explore(self, state: State, additive: bool, goals: Sequence[int] | None = None
                ) -> Exploration:
        """Costs of reaching facts from ``state``; stops once every goal fact is settled
        (``goals=()`` explores everything)."""
        n = self.n_facts
        cost: list[float] = [INF] * n
        supporter = [-1] * n
        unsat = self.n_pre[:]
        acc = [0] * len(unsat)
        heap: list[tuple[float, int]] = []
        for f in bits(state):
            cost[f] = 0
            heap.append((0, f))
        add, op_cost, pre_of = self.add, self.op_cost, self.pre_of
        push, pop = heapq.heappush, heapq.heappop
        for o in self.no_pre:
            c = op_cost[o]
            for a in add[o]:
                if c < cost[a]:
                    cost[a] = c
                    supporter[a] = o
                    push(heap, (c, a))
        if goals is None:
            is_goal, remaining = self.is_goal, len(self.goal)
        else:
            marks = bytearray(n)
            for g in goals:
                marks[g] = 1
            is_goal, remaining = bytes(marks), len(set(goals))
        explore_all = remaining == 0 and goals is not None
        while heap and (remaining or explore_all):
            c, f = pop(heap)
            if c > cost[f]:
                continue
            if is_goal[f]:
                remaining -= 1
            for o in pre_of[f]:
                if additive:
                    acc[o] += c
                elif c > acc[o]:
                    acc[o] = c
                unsat[o] -= 1
                if unsat[o] == 0:
                    nc = acc[o] + op_cost[o]
                    for a in add[o]:
                        if nc < cost[a]:
                            cost[a] = nc
                            supporter[a] = o
                            push(heap, (nc, a))
        return Exploration(cost, supporter)


def reachable_facts(task: Task, state: State | None = None) -> frozenset[int]:
    """Indices of the facts reachable from ``state`` (default: init) ignoring deletes."""
    relaxed = RelaxedTask(task)
    result = relaxed.explore(task.init if state is None else state, additive=False, goals=())
    return frozenset(i for i, c in enumerate(result.cost) if c < INF)
