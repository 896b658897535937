"""Fact landmarks and the landmark-count heuristic (as in LAMA).

Landmarks are found by Zhu & Givan's label propagation over the relaxed task:
``label(f)`` is the set of facts true on every relaxed path to ``f`` (bit masks,
a fixpoint), and the landmarks are the labels of the goal facts; ``l`` in
``label(f)`` orders ``l`` before ``f``. The heuristic is path dependent, as in
LAMA: a landmark is *accepted* once it becomes true after all the landmarks
ordered before it; ``h`` counts the landmarks not yet accepted plus the accepted
ones *needed again*: false again and a goal fact, or a precondition of every achiever
of a landmark not accepted yet (a necessary ordering, as Fast Downward's lmcount
counts greedy-necessary ones). A search passes transitions with
``notify(parent, state)`` before evaluating ``state``. Preferred operators are
the applicable achievers of the not-yet-accepted landmarks whose predecessors
are all accepted.
"""

from __future__ import annotations

from collections.abc import Collection

from ..task import Operator, State, Task, bits
from .relaxed import INF, RelaxedTask

__all__ = ["LandmarkCountHeuristic", "zhu_givan_landmarks"]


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


def _with_reasonable_goal_orders(task: Task, relaxed: RelaxedTask, lms: int,
                                 parents: dict[int, int], init: int) -> dict[int, int]:
    """The orderings for the acceptance rule: the natural ones among landmarks not true
    initially, plus reasonable orders ``l -> g`` for goal landmarks ``g`` that every
    achiever of ``l`` deletes (``g`` must hold at the end, so it is reached for good only
    after ``l``; e.g. every ``holding`` before the goal ``handempty``). A goal true
    initially with such predecessors is not accepted yet."""
    out = {l: p & ~init for l, p in parents.items()}
    full = (1 << relaxed.n_base) - 1
    deleted: dict[int, int] = {}
    ops = task.operators
    for g, adds in enumerate(relaxed.add):
        o = relaxed.owner[g]
        dels = ~ops[o].keep_mask & full if o >= 0 else 0
        for a in adds:
            if lms >> a & 1 and not init >> a & 1:
                deleted[a] = deleted.get(a, -1) & dels
    for g in bits(relaxed.goal_mask & lms & full):
        for l, dels in deleted.items():
            if l != g and dels >> g & 1 and not out[l] >> g & 1:
                out[g] |= 1 << l
    return out


class LandmarkCountHeuristic:
    """LAMA's landmark count (inadmissible), path dependent through :meth:`notify`."""

    def __init__(self, task: Task) -> None:
        relaxed = RelaxedTask.of(task)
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
        # necessary orderings l -> f: l is a precondition of every achiever of f; an accepted
        # l that is false again while such an f is not accepted yet is needed again
        pre_all: dict[int, int] = {}
        for g, adds in enumerate(relaxed.add):
            for a in adds:
                if self._lms >> a & 1:
                    pre_all[a] = pre_all.get(a, -1) & relaxed.pre_mask[g]
        children: dict[int, int] = {}
        for f, pm in pre_all.items():
            for l in bits(pm & self._lms & ~(1 << f)):
                children[l] = children.get(l, 0) | (1 << f)
        self._gn_children = children
        self._gn_parents = 0
        for l in children:
            self._gn_parents |= 1 << l
        init = relaxed.extend(task.init)
        self._parents = _with_reasonable_goal_orders(task, relaxed, self._lms, self._parents,
                                                     init)
        self._accepted: dict[int, int] = {task.init: self._first_accepted(init)}

    def _first_accepted(self, extended: int) -> int:
        """The landmarks accepted in a state reached by no known transition (the initial
        state, also when a search leaves out irrelevant facts): the true ones that have no
        predecessor."""
        parents = self._parents
        return sum(1 << l for l in bits(extended & self._lms) if not parents[l])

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
            acc = self._first_accepted(self._extend(parent))
        parents = self._parents
        new = acc
        for l in bits(self._extend(state) & self._lms & ~acc):
            if not parents[l] & ~acc:
                new |= 1 << l
        self._accepted[state] = new

    def _value(self, state: State) -> tuple[float, int, int]:
        """``(h, accepted landmarks, state with complement facts)``."""
        acc = self._accepted.get(state)
        ext = self._extend(state)
        if acc is None:
            acc = self._accepted[state] = self._first_accepted(ext)
        missing = self._lms & ~acc
        again = acc & self._goal_mask & ~ext
        children = self._gn_children
        for l in bits(acc & ~ext & self._gn_parents & ~again):
            if children[l] & missing:
                again |= 1 << l
        return missing.bit_count() + again.bit_count(), acc, ext

    def evaluate(self, state: State) -> tuple[float, Collection[Operator]]:
        """``(h, preferred operators)``: the applicable achievers of the landmarks not
        accepted yet whose predecessors all are."""
        if self._dead:
            return INF, ()
        h, acc, extended = self._value(state)
        state = State(extended)  # with the complement facts
        preferred: list[Operator] = []
        parents, ops = self._parents, self._ops
        for l in bits(self._lms & ~acc):
            if parents[l] & ~acc:
                continue
            for o in self._achievers.get(l, ()):
                op = ops[o]
                if state & op.pre_mask == op.pre_mask and not state & op.neg_mask:
                    preferred.append(op)
        return h, preferred

    def __call__(self, state: State) -> float:
        return INF if self._dead else self._value(state)[0]
