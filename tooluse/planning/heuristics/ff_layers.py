"""A bit-parallel relaxed planning graph for uniform-cost tasks (FF's own h^FF).

Facts and relaxed groups are bits of Python integers. Each layer is computed by
one pass over the facts not reached yet: the groups blocked by an unreached
precondition are OR-ed together, so the groups that fire are one mask
operation, and a fact is reached when one of its achievers fires. The relaxed
plan is extracted backwards, layer by layer, choosing for each subgoal an
achiever of the previous layer (the one whose preconditions appear earliest, as
FF does, ties by index). Helpful actions are FF's: the applicable operators
adding a subgoal of the first layer.
"""

from __future__ import annotations

from ..task import Operator, State, bits
from .relaxed import INF, RelaxedTask

__all__ = ["LayeredFF"]


class LayeredFF:
    """``evaluate(state) -> (h, helpful operators)``; ``h`` counts relaxed-plan operators
    (times the common operator cost)."""

    def __init__(self, relaxed: RelaxedTask, ops: tuple[Operator, ...], unit: float) -> None:
        n = relaxed.n_facts
        self._n = n
        self._unit = unit
        self._pre = relaxed.pre
        self._add = relaxed.add
        self._owner = relaxed.owner
        self._ops = ops
        blocks = [0] * n
        achievers = [0] * n
        for g, pre in enumerate(relaxed.pre):
            for f in pre:
                blocks[f] |= 1 << g
            for a in relaxed.add[g]:
                achievers[a] |= 1 << g
        self._blocks, self._achievers = blocks, achievers
        self._all_groups = (1 << len(relaxed.pre)) - 1
        self._goal = 0
        for g in relaxed.goal:
            self._goal |= 1 << g
        self._goal_list = relaxed.goal
        self._extend = relaxed.extend

    def evaluate(self, state: State, want_helpful: bool = True
                 ) -> tuple[float, frozenset[Operator]]:
        """``(h, helpful operators)`` of ``state``: the layered graph forward, the relaxed plan
        backwards, then FF's helpful actions (skipped unless ``want_helpful``).

        A documented hot loop: search calls it once per evaluated state, so the three phases
        stay in one body with the masks and tables in locals (no per-phase calls or tuples).
        """
        goal = self._goal
        state = State(self._extend(state))  # with the complement facts
        reached: int = state
        blocks, achievers = self._blocks, self._achievers
        unreached = []
        blocked = 0
        for f in range(self._n):
            if not state >> f & 1:
                unreached.append(f)
                blocked |= blocks[f]
        fired = 0
        fired_at: list[int] = []
        layer_of: dict[int, int] = {}
        all_groups = self._all_groups
        layer = 0
        while reached & goal != goal:
            newly = all_groups & ~blocked & ~fired
            if not newly:
                return INF, frozenset()
            fired |= newly
            fired_at.append(newly)
            layer += 1
            still = []
            blocked = 0
            for f in unreached:
                if achievers[f] & newly:
                    reached |= 1 << f
                    layer_of[f] = layer
                else:
                    still.append(f)
                    blocked |= blocks[f]
            unreached = still
        if layer == 0:
            return 0, frozenset()
        # backward extraction, highest layer first
        pending: list[list[int]] = [[] for _ in range(layer + 1)]
        for g in self._goal_list:
            k = layer_of.get(g, 0)
            if k:
                pending[k].append(g)
        pre, owner = self._pre, self._owner
        achieved = 0  # facts added by chosen groups
        marked = 0
        chosen_owners: set[int] = set()
        first_layer = 0
        for k in range(layer, 0, -1):
            for f in pending[k]:
                bit = 1 << f
                if achieved & bit:
                    continue
                cand = achievers[f] & fired_at[k - 1]
                best, best_d = -1, -1
                while cand:
                    low = cand & -cand
                    g = low.bit_length() - 1
                    cand ^= low
                    d = 0
                    for p in pre[g]:
                        d += layer_of.get(p, 0)
                    if best < 0 or d < best_d:
                        best, best_d = g, d
                        if d == 0:
                            break
                g = best
                if k == 1:
                    first_layer |= bit
                o = owner[g]
                if o >= 0:
                    chosen_owners.add(o)
                for a in self._added(g):
                    achieved |= 1 << a
                for p in pre[g]:
                    kp = layer_of.get(p, 0)
                    if kp and not marked >> p & 1:
                        marked |= 1 << p
                        pending[kp].append(p)
        h = len(chosen_owners) * self._unit
        if not want_helpful:
            return h, frozenset()
        applicable = fired_at[0]
        mask = 0
        for f in bits(first_layer):
            mask |= achievers[f]
        helpful = set()
        ops = self._ops
        for g in bits(mask & applicable):
            o = owner[g]
            if o >= 0:
                op = ops[o]
                if not state & op.neg_mask:
                    helpful.add(op)
        return h, frozenset(helpful)

    def _added(self, g: int) -> tuple[int, ...]:
        return self._add[g]
