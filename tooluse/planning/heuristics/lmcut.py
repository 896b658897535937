"""LM-cut (Helmert & Domshlak 2009): an admissible landmark heuristic.

Each round has h^max under the current (reduced) costs and, for every relaxed
operator, its precondition choice (``pcf``: a precondition of largest h^max).
The *goal zone* is the set of facts that reach the goal through zero-cost
operators of the justification graph (edges ``pcf(o) -> add(o)``); the *cut* is
the set of operators with an add in the zone whose ``pcf`` is reachable from the
state without entering the zone. The cut's cheapest cost is added to h and
subtracted from the cut's operators; stop when the goal's h^max is 0.

Implementation (on the flat lists of :class:`~.lmcut_task.LMCutTask`):

- h^max is explored once per state (:mod:`.lmcut_explore`); after each cut only
  the facts the cut's operators add get cheaper, and the change is propagated
  incrementally, as in Fast Downward: an operator keeps its precondition choice
  unless another precondition is now strictly more expensive.
- The cut is found from the zone side: the facts *beyond* the zone (reached only
  through it) are collected by counting, per fact, the justification edges from
  facts not yet known to be beyond; the cut is then the operators adding a zone
  fact whose ``pcf`` is not beyond. This touches the zone and what lies behind
  it, not every reached fact. On a cycle of facts behind the zone the count never
  reaches zero, so such facts count as reachable: the cut can only grow, any
  superset of a landmark is a landmark, and the heuristic stays admissible.
  ``exact=True`` finds the cut by a forward search from the state instead (Fast
  Downward's cut; slower, sometimes a little more informed).
- Marks are round stamps in lists kept between calls, so nothing is cleared.

Ties between preconditions of equal h^max go to the one of highest rank
(:meth:`~.lmcut_task.LMCutTask.rank_ties`); ``ties="auto"`` (the default) evaluates
the initial state under each rule of :data:`~.lmcut_task.TIE_BREAKING` and keeps
the one giving the larger value (the first on equality): no single rule is the
more informed on every task, and a larger initial value is the cheap sign of the
better one.

Derived-predicate rules are zero-cost relaxed operators. Conditional effects
would make the per-effect split inadmissible, so tasks with them are refused.
"""

from __future__ import annotations

from tooluse.errors import InputError

from ..lazy_logger import get_logger
from ..task import State, Task, bits
from .lmcut_explore import explore_heap, explore_integer, explore_unit
from .lmcut_task import TIE_BREAKING, LMCutTask
from .relaxed import INF

__all__ = ["LMCutHeuristic"]

_log = get_logger(__name__)


class LMCutHeuristic:
    """``h(state)``: the LM-cut value (``inf`` on relaxed dead ends). Admissible.

    ``exact`` finds cuts by a forward search; ``ties`` is ``"auto"`` or one of
    :data:`~.lmcut_task.TIE_BREAKING`."""

    @property
    def exploration(self) -> str:
        """The name of the h^max exploration this task uses (``explore_unit``, ``explore_integer``
        or ``explore_heap``, by its operator costs)."""
        return self._explore.__name__

    def __init__(self, task: Task, exact: bool = False, ties: str = "auto") -> None:
        if task.has_conditional_effects:
            raise InputError("heuristic 'lmcut' does not support conditional effects; valid "
                             "choices for this task: blind, hmax (admissible), hadd, hff")
        if ties != "auto" and ties not in TIE_BREAKING:
            raise InputError(f"unknown LM-cut tie-breaking {ties!r}; valid choices: auto, "
                             f"{', '.join(TIE_BREAKING)}")
        self.graph = g = LMCutTask(task)
        self._extend = g.relaxed.extend
        self._explore = (explore_unit if g.unit else explore_integer if g.integer
                         else explore_heap)
        self._exact = exact
        self._stamp = 0
        self._zone = [0] * g.n_facts
        self._beyond = [0] * g.n_facts
        self._dead = [0] * g.n_ops
        #: Statistics: evaluations and cut rounds (landmarks found) so far.
        self.evaluations = self.rounds = 0
        if ties == "auto":
            values = []
            for rule in TIE_BREAKING:
                g.rank_ties(rule)
                values.append(self(task.init))
            ties = TIE_BREAKING[values.index(max(values))]
            _log.debug("lmcut: tie-breaking %s (initial h %s)", ties, values)
            self.evaluations = self.rounds = 0
        g.rank_ties(ties)
        #: The tie-breaking rule in use (one of :data:`~.lmcut_task.TIE_BREAKING`).
        self.ties = ties

    def __call__(self, state: State) -> float:
        g = self.graph
        init = [*bits(self._extend(state)), g.true]
        hmax, pcf, indeg = self._explore(g, init)
        self.evaluations += 1
        goal = g.goal
        if hmax[goal] == INF:
            return INF
        cost = g.cost[:]
        add, adders, pre_of = g.add, g.adders, g.pre_of
        zone, beyond, dead = self._zone, self._beyond, self._dead
        stamp = self._stamp
        total: float = 0
        exact = self._exact
        while hmax[goal]:
            stamp += 1
            # The goal zone, and the operators adding a zone fact ("entering" it).
            zone[goal] = beyond[goal] = stamp
            region = [goal]  # the zone, then (without exact) what lies beyond it
            entering = []
            count = indeg[:]
            for z in region:
                for o in adders[z]:
                    p = pcf[o]
                    if hmax[p] == INF:
                        continue  # not fired
                    if dead[o] != stamp:
                        dead[o] = stamp
                        entering.append(o)
                        for a in add[o]:
                            count[a] -= 1
                    if not cost[o] and zone[p] != stamp:
                        zone[p] = beyond[p] = stamp
                        region.append(p)
            if exact:
                cut = _forward_cut(g, init, pcf, dead, zone, stamp)
            else:
                # Beyond the zone: every justification edge into it comes from beyond.
                for b in region:
                    for o in pre_of[b]:
                        if pcf[o] == b and dead[o] != stamp:
                            for a in add[o]:
                                if beyond[a] != stamp:
                                    k = count[a] - 1
                                    count[a] = k
                                    if not k and hmax[a]:
                                        beyond[a] = stamp
                                        region.append(a)
                cut = [o for o in entering if beyond[pcf[o]] != stamp]
            if not cut:  # cannot happen with exact h^max; stopping early stays admissible
                break
            m = min([cost[o] for o in cut])
            total += m
            for o in cut:
                cost[o] -= m
            _update(g, hmax, pcf, cost, cut)
            self.rounds += 1
        self._stamp = stamp
        return total


def _update(g: LMCutTask, hmax: list[float], pcf: list[int], cost: list[float],
            cut: list[int]) -> None:
    """Propagate the cheaper costs of the ``cut`` operators through h^max (costs only
    decrease): facts are settled cheapest first from a dict of buckets keyed by cost."""
    add, pre, single, multi, rank = g.add, g.pre, g.single_all, g.multi_all, g.rank
    changed: dict[float, list[int]] = {}
    for o in cut:
        t = hmax[pcf[o]] + cost[o]
        for a in add[o]:
            if t < hmax[a]:
                hmax[a] = t
                changed.setdefault(t, []).append(a)
    while changed:
        c = min(changed)
        for f in changed.pop(c):
            if hmax[f] != c:
                continue
            for o in single[f]:
                t = c + cost[o]
                for a in add[o]:
                    if t < hmax[a]:
                        hmax[a] = t
                        changed.setdefault(t, []).append(a)
            for o in multi[f]:
                if pcf[o] != f:
                    continue
                best, choice, top = c, f, rank[f]
                for p in pre[o]:
                    hp = hmax[p]
                    if hp > best:
                        best, choice, top = hp, p, rank[p]
                    elif hp == best and rank[p] > top:
                        choice, top = p, rank[p]
                pcf[o] = choice
                t = best + cost[o]
                for a in add[o]:
                    if t < hmax[a]:
                        hmax[a] = t
                        changed.setdefault(t, []).append(a)


def _forward_cut(g: LMCutTask, init: list[int], pcf: list[int], dead: list[int],
                 zone: list[int], stamp: int) -> list[int]:
    """Fast Downward's cut: the entering operators whose ``pcf`` a forward search from
    the state reaches through the justification graph without entering the zone."""
    add, pre_of = g.add, g.pre_of
    reached = bytearray(g.n_facts)
    for f in init:
        reached[f] = 1
    stack = list(init)
    cut = []
    in_cut = set()
    while stack:
        f = stack.pop()
        for o in pre_of[f]:
            if pcf[o] != f:
                continue
            if dead[o] == stamp:
                if o not in in_cut:
                    in_cut.add(o)
                    cut.append(o)
                continue
            for a in add[o]:
                if not reached[a] and zone[a] != stamp:
                    reached[a] = 1
                    stack.append(a)
    return cut
