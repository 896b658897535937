"""Strong stubborn sets: partial-order reduction that keeps plans optimal.

Wehrle & Helmert 2014, "Efficient stubborn sets: generalized algorithms and
selection strategies" (ICAPS), after Alkhazraji et al. 2012; Fast Downward's
``stubborn_sets_simple``. In a non-goal state ``s`` a strong stubborn set ``T`` is
built from one unsatisfied goal fact's achievers and closed under two rules:

- an operator of ``T`` applicable in ``s`` brings in every operator it
  *interferes* with (one deletes a precondition of the other, or adds a fact the
  other needs false, or they have conflicting effects: one adds what the other
  deletes);
- an operator of ``T`` not applicable in ``s`` brings in a *necessary enabling
  set*: the achievers of one of its unsatisfied preconditions (the deleters of a
  negative precondition that holds).

Expanding only the applicable operators of ``T`` keeps, for every plan from ``s``,
a plan of the same cost and length through one of them, so A* stays optimal. The
fact whose achievers are taken is the one with the fewest achievers (then the
lowest index), so the result is deterministic.

Operator sets are Python integers used as bit sets over operator indices.
Interference sets and each operator's preconditions in choice order are built on
first use. If, after ``check_after`` calls, fewer
than ``min_ratio`` of the applicable operators were pruned, pruning is switched
off (as Fast Downward does): it would cost more than it saves. Tasks with
conditional effects or derived predicates get no pruning (:func:`stubborn_sets`
returns ``None``).
"""

from __future__ import annotations

from collections.abc import Sequence

from .lazy_logger import get_logger
from .task import Operator, State, Task, bits

__all__ = ["StubbornSets", "stubborn_sets"]

_log = get_logger(__name__)


def _index(n_facts: int, masks: Sequence[int]) -> list[int]:
    """Per fact, the bit set of operators whose mask contains it."""
    out = [0] * n_facts
    for o, m in enumerate(masks):
        for f in bits(m):
            out[f] |= 1 << o
    return out


class StubbornSets:
    """``prune(state, applicable)``: the applicable operators in a strong stubborn set."""

    def __init__(self, task: Task, check_after: int = 1000, min_ratio: float = 0.2) -> None:
        self.task = task
        ops = task.operators
        n = len(task.facts)
        self._pre = [op.pre_mask for op in ops]
        self._neg = [op.neg_mask for op in ops]
        self._add = [op.add_mask for op in ops]
        full = (1 << n) - 1
        # what an operator really deletes (deletes come first, so an add wins)
        self._del = [~op.keep_mask & full & ~op.add_mask for op in ops]
        self.adders = _index(n, self._add)
        self.deleters = _index(n, self._del)
        self._needs = _index(n, self._pre)   # operators with f as a precondition
        self._forbids = _index(n, self._neg)  # operators with f as a negative precondition
        self._interference: dict[int, int] = {}
        self._choices: dict[int, tuple[tuple[int, bool, int], ...]] = {}
        self._goal, self._neg_goal = task.goal_mask, task._neg_goal_mask
        self._check_after, self._min_ratio = check_after, min_ratio
        self.enabled = True
        #: Statistics: calls, applicable operators seen, operators pruned.
        self.calls = self.seen = self.pruned = 0

    def interference(self, o: int) -> int:
        """The operators that interfere with operator ``o`` (``o`` itself included)."""
        got = self._interference.get(o)
        if got is not None:
            return got
        adders, deleters, needs, forbids = self.adders, self.deleters, self._needs, self._forbids
        m = 0
        for f in bits(self._pre[o]):
            m |= deleters[f]          # disables o
        for f in bits(self._neg[o]):
            m |= adders[f]            # disables o
        for f in bits(self._del[o]):
            m |= needs[f] | adders[f]     # o disables them, or conflicts with them
        for f in bits(self._add[o]):
            m |= forbids[f] | deleters[f]  # o disables them, or conflicts with them
        self._interference[o] = m
        return m

    def _enabling(self, state: int, o: int) -> int:
        """The achievers of the unsatisfied precondition of ``o`` with the fewest."""
        choices = self._choices.get(o)
        if choices is None:
            choices = self._choices[o] = self._order(o)
        for bit, positive, achievers in choices:
            if (not state & bit) if positive else state & bit:
                return achievers
        return 0

    def _order(self, o: int) -> tuple[tuple[int, bool, int], ...]:
        """``(bit, positive, achievers)`` of the preconditions of ``o``, fewest achievers
        first (then the lowest fact index): the first unsatisfied one is chosen."""
        rows = [(self.adders[f].bit_count(), f, 0, True, self.adders[f])
                for f in bits(self._pre[o])]
        rows += [(self.deleters[f].bit_count(), f, 1, False, self.deleters[f])
                 for f in bits(self._neg[o])]
        rows.sort(key=lambda r: r[:3])
        return tuple((1 << f, positive, m) for _, f, _, positive, m in rows)

    def prune(self, state: State, applicable: list[Operator]) -> list[Operator]:
        """The operators of ``applicable`` (those applicable in ``state``) in a strong
        stubborn set of ``state``; all of them in a goal state or when disabled."""
        if not self.enabled or len(applicable) <= 1:
            return applicable
        unmet_goal = [(self.adders[f], f) for f in bits(self._goal & ~state)]
        unmet_goal += [(self.deleters[f], f) for f in bits(self._neg_goal & state)]
        if not unmet_goal:
            return applicable
        seed = min(unmet_goal, key=lambda mf: (mf[0].bit_count(), mf[1]))[0]
        app = 0
        for op in applicable:
            app |= 1 << op.index
        stubborn = seed
        todo = seed
        while todo:
            new = 0
            for o in bits(todo):
                if app >> o & 1:
                    new |= self.interference(o)
                else:
                    new |= self._enabling(state, o)
            todo = new & ~stubborn
            stubborn |= todo
        kept = [op for op in applicable if stubborn >> op.index & 1]
        self.calls += 1
        self.seen += len(applicable)
        self.pruned += len(applicable) - len(kept)
        if self.calls == self._check_after:
            ratio = self.pruned / self.seen if self.seen else 0.0
            if ratio < self._min_ratio:
                self.enabled = False
                _log.info("stubborn sets: pruned %.1f%% of %d operators in %d states; "
                          "switched off", 100 * ratio, self.seen, self.calls)
        return kept


def stubborn_sets(task: Task) -> StubbornSets | None:
    """Strong stubborn sets for ``task``, or ``None`` if it has conditional effects or
    derived predicates."""
    if task.has_conditional_effects or task.axiom_layers:
        return None
    return StubbornSets(task)
