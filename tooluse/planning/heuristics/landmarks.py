"""Fact landmarks and the landmark-count heuristic (as in LAMA), plus LAMA's combination.

Landmarks are found by Zhu & Givan's label propagation over the relaxed task:
``label(f)`` is the set of facts true on every relaxed path to ``f`` (bit masks,
a fixpoint), and the landmarks are the labels of the goal facts; ``l`` in
``label(f)`` orders ``l`` before ``f``. The heuristic is path dependent, as in
LAMA: a landmark is *accepted* once it becomes true after all the landmarks
ordered before it; ``h`` counts the landmarks not yet accepted plus the accepted
goal facts that are false again. A search passes transitions with
``notify(parent, state)`` before evaluating ``state``. Preferred operators are
the applicable achievers of the not-yet-accepted landmarks whose predecessors
are all accepted.
"""

from __future__ import annotations

from collections.abc import Collection

from ..task import Operator, State, Task, bits
from .hff import HFFHeuristic
from .relaxed import INF, RelaxedTask

__all__ = ["LandmarkCountHeuristic", "LamaHeuristic", "zhu_givan_landmarks"]


def zhu_givan_landmarks(relaxed: RelaxedTask, init: int) -> tuple[int, dict[int, int]] | None:
    """``(landmark mask, parents)`` over the relaxed facts (``init`` extended with its
    complement facts): ``parents[l]`` is the mask of landmarks ordered before ``l``.
    ``None`` if a goal fact is relaxed-unreachable."""
    n = relaxed.n_facts
    label: list[int | None] = [(1 << f) if init >> f & 1 else None for f in range(n)]
    pre, add = relaxed.pre, relaxed.add
    changed = True
    while changed:
        changed = False
        for o in range(len(pre)):
            acc = 0
            for p in pre[o]:
                lp = label[p]
                if lp is None:
                    break
                acc |= lp
            else:
                for a in add[o]:
                    if init >> a & 1:
                        continue
                    new = acc | (1 << a)
                    old = label[a]
                    if old is None:
                        label[a] = new
                        changed = True
                    elif old & new != old:
                        label[a] = old & new
                        changed = True
    lms = 0
    for g in relaxed.goal:
        lg = label[g]
        if lg is None:
            return None
        lms |= lg
    parents = {l: (label[l] or 0) & lms & ~(1 << l) for l in bits(lms)}
    return lms, parents


class LandmarkCountHeuristic:
    """LAMA's landmark count (inadmissible), path dependent through :meth:`notify`."""

    def __init__(self, task: Task) -> None:
        relaxed = RelaxedTask(task)
        self._extend = relaxed.extend
        self._ops = task.operators
        found = zhu_givan_landmarks(relaxed, relaxed.extend(task.init))
        self._dead = found is None
        self._lms, self._parents = found if found is not None else (0, {})
        self._goal_mask = relaxed.goal_mask
        achievers: dict[int, list[int]] = {}
        for g, adds in enumerate(relaxed.add):
            o = relaxed.owner[g]
            if o < 0:
                continue
            for a in adds:
                if self._lms >> a & 1:
                    lst = achievers.setdefault(a, [])
                    if o not in lst:
                        lst.append(o)
        self._achievers = achievers
        self._accepted: dict[int, int] = {task.init: relaxed.extend(task.init) & self._lms}

    @property
    def landmarks(self) -> int:
        """The landmark facts as a mask over the task's facts."""
        return self._lms

    def notify(self, parent: State, state: State) -> None:
        """Record the transition ``parent -> state`` (only the first path to a state counts)."""
        if state in self._accepted:
            return
        acc = self._accepted.get(parent)
        if acc is None:
            acc = self._extend(parent) & self._lms
        parents = self._parents
        new = acc
        for l in bits(self._extend(state) & self._lms & ~acc):
            if not parents[l] & ~acc:
                new |= 1 << l
        self._accepted[state] = new

    def evaluate(self, state: State) -> tuple[float, Collection[Operator]]:
        if self._dead:
            return INF, ()
        acc = self._accepted.get(state)
        ext = self._extend(state)
        if acc is None:
            acc = ext & self._lms
            self._accepted[state] = acc
        state = ext
        missing = self._lms & ~acc
        h = missing.bit_count() + (acc & self._goal_mask & ~state).bit_count()
        preferred: list[Operator] = []
        parents, ops = self._parents, self._ops
        for l in bits(missing):
            if parents[l] & ~acc:
                continue
            for o in self._achievers.get(l, ()):
                op = ops[o]
                if state & op.pre_mask == op.pre_mask and not state & op.neg_mask:
                    preferred.append(op)
        return h, preferred

    def __call__(self, state: State) -> float:
        return self.evaluate(state)[0]


class LamaHeuristic:
    """h^FF and the landmark count side by side (``evaluate_all``), for LAMA-style searches
    that keep one queue (and one preferred queue) per heuristic. As a plain callable it
    is h^FF."""

    def __init__(self, task: Task) -> None:
        self._ff = HFFHeuristic(task)
        self._lm = LandmarkCountHeuristic(task)

    def notify(self, parent: State, state: State) -> None:
        self._lm.notify(parent, state)

    def evaluate_all(self, state: State) -> tuple[tuple[float, ...], frozenset[Operator]]:
        """``((h_FF, h_LM), preferred operators of both)``."""
        hff, pff = self._ff.evaluate(state)
        if hff == INF:
            return (INF, INF), frozenset()
        hlm, plm = self._lm.evaluate(state)
        return (hff, hlm), pff.union(plm)

    def evaluate(self, state: State) -> tuple[float, frozenset[Operator]]:
        return self._ff.evaluate(state)

    def __call__(self, state: State) -> float:
        return self._ff(state)
