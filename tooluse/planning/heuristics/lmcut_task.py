"""The relaxed task LM-cut works on: integer-indexed operators, pruned to what reaches the goal.

Built once per task from :class:`~.relaxed.RelaxedTask`. Facts keep their
relaxed indices; three artificial facts follow them: ``true`` (the precondition
of operators without one, always in the state), ``goal`` (added by the
zero-cost *goal operator* whose preconditions are the goal facts) and
``never`` (never reached: the precondition-choice slot of an operator that has
not fired points to it, so ``hmax[pcf[o]] == inf`` tests "not fired").

Backward relevance: a fact is relevant if it is ``goal`` or a precondition of
an operator adding a relevant fact; only operators adding a relevant fact are
kept, with their adds cut to relevant facts that are not also preconditions.
Every relaxed plan stays a relaxed plan without the dropped operators and
effects, so h^+ (and the admissibility of LM-cut) is unchanged, while every
exploration touches fewer operators.

Precondition choices break ties by a static ``rank`` of the facts. Any choice
keeps LM-cut admissible, but the values can differ a lot between tie-breakings, so
the rule is a parameter (:data:`TIE_BREAKING`).
"""

from __future__ import annotations

from tooluse.errors import InputError

from ..task import Task
from .relaxed import RelaxedTask

__all__ = ["LMCutTask", "TIE_BREAKING"]

#: The precondition-choice tie-breaking rules of :meth:`LMCutTask.rank_ties`.
TIE_BREAKING = ("fewest-achievers", "most-achievers")


class LMCutTask:
    """Flat lists over facts ``0 .. n_facts-1`` and operators ``0 .. n_ops-1``.

    ``pre[o]``/``add[o]``/``cost[o]``: an operator; ``single[f]``: operators whose only
    precondition is ``f``; ``multi[f]``: operators with ``f`` among two or more
    preconditions; ``pre_of[f]``: both; ``adders[f]``: operators adding ``f``;
    ``n_pre[o]``: the number of preconditions of a multi-precondition operator (0 for
    the others); ``unit``: every cost is 1 (the goal operator aside). The goal operator
    ``goal_op`` is in ``pre_of`` and ``adders`` but not in ``single``/``multi``: the
    explorations settle the goal fact last.
    """

    __slots__ = ("relaxed", "n_facts", "true", "goal", "never", "pre", "add", "cost",
                 "single", "multi", "pre_of", "adders", "n_pre", "integer", "unit",
                 "goal_op", "single_adds", "pcf0", "single_all", "multi_all", "owner", "rank")

    def __init__(self, task: Task) -> None:
        relaxed = RelaxedTask(task)
        self.relaxed = relaxed
        n = relaxed.n_facts
        self.true, self.goal, self.never = n, n + 1, n + 2
        self.n_facts = n_facts = n + 3
        pres = [tuple(p) if p else (n,) for p in relaxed.pre] + [relaxed.goal or (n,)]
        adds = [tuple(a) for a in relaxed.add] + [(n + 1,)]
        costs = list(relaxed.op_cost) + [0]
        keep, relevant = _relevant(n_facts, n + 1, pres, adds)
        self.pre: list[tuple[int, ...]] = []
        self.add: list[tuple[int, ...]] = []
        self.cost: list[float] = []
        #: The task operator of each operator (``-1``: an axiom or the goal operator).
        self.owner: list[int] = []
        owners = list(relaxed.owner) + [-1]
        for o in range(len(pres)):
            if not keep[o]:
                continue
            pre = pres[o]
            add = tuple(a for a in adds[o] if relevant[a] and a not in pre)
            if add:
                self.pre.append(pre)
                self.add.append(add)
                self.cost.append(costs[o])
                self.owner.append(owners[o])
        self.goal_op = len(self.pre) - 1  # the goal operator is relevant and last
        self.integer = all(float(c).is_integer() for c in self.cost)
        if self.integer:
            self.cost = [int(c) for c in self.cost]
        self.unit = all(c == 1 for c in self.cost[:-1])
        self.single: list[list[int]] = [[] for _ in range(n_facts)]
        self.multi: list[list[int]] = [[] for _ in range(n_facts)]
        self.pre_of: list[list[int]] = [[] for _ in range(n_facts)]
        self.adders: list[list[int]] = [[] for _ in range(n_facts)]
        self.n_pre: list[int] = []
        for o, (pre, add) in enumerate(zip(self.pre, self.add)):
            for f in pre:
                self.pre_of[f].append(o)
            for f in add:
                self.adders[f].append(o)
            if o == self.goal_op:
                self.n_pre.append(0)  # explorations settle the goal themselves
            elif len(pre) == 1:
                self.single[pre[0]].append(o)
                self.n_pre.append(0)
            else:
                for f in pre:
                    self.multi[f].append(o)
                self.n_pre.append(len(pre))
        #: ``single``/``multi`` with the goal operator (for the incremental updates).
        self.single_all = [ops[:] for ops in self.single]
        self.multi_all = [ops[:] for ops in self.multi]
        goal_pre = self.pre[self.goal_op]
        for f in goal_pre:
            (self.single_all if len(goal_pre) == 1 else self.multi_all)[f].append(self.goal_op)
        #: The adds of ``single[f]`` in one tuple (used when every cost is 1).
        self.single_adds: list[tuple[int, ...]] = [
            tuple(a for o in ops for a in self.add[o]) for ops in self.single]
        #: Precondition choices before an exploration: the one precondition of a
        #: single-precondition operator (fixed), ``never`` for the others (not fired).
        self.pcf0: list[int] = [pre[0] if len(pre) == 1 else self.never for pre in self.pre]
        #: Tie-breaking of precondition choices: among the preconditions of largest
        #: h^max, the one of highest ``rank`` (see :meth:`rank_ties`).
        self.rank: list[int] = []
        self.rank_ties("fewest-achievers")

    def rank_ties(self, rule: str) -> None:
        """Set ``rank`` by one of :data:`TIE_BREAKING`: ``fewest-achievers`` prefers the
        tied precondition added by the fewest operators, ``most-achievers`` the one added
        by the most; then the lower fact index."""
        if rule not in TIE_BREAKING:
            raise InputError(f"unknown LM-cut tie-breaking {rule!r}; valid choices: "
                             f"{', '.join(TIE_BREAKING)}")
        sign = -1 if rule == "fewest-achievers" else 1
        adders = self.adders
        order = sorted(range(self.n_facts), key=lambda f: (sign * len(adders[f]), -f))
        rank = [0] * self.n_facts
        for r, f in enumerate(order):
            rank[f] = r
        self.rank = rank

    @property
    def n_ops(self) -> int:
        return len(self.pre)


def _relevant(n_facts: int, goal: int, pres: list[tuple[int, ...]],
              adds: list[tuple[int, ...]]) -> tuple[bytearray, bytearray]:
    """``(keep, relevant)``: ``keep[o]`` for the operators adding a relevant fact,
    ``relevant[f]`` for the relevant facts."""
    adders: list[list[int]] = [[] for _ in range(n_facts)]
    for o, add in enumerate(adds):
        for f in add:
            adders[f].append(o)
    keep, relevant = bytearray(len(pres)), bytearray(n_facts)
    relevant[goal] = 1
    stack = [goal]
    while stack:
        f = stack.pop()
        for o in adders[f]:
            if not keep[o]:
                keep[o] = 1
                for p in pres[o]:
                    if not relevant[p]:
                        relevant[p] = 1
                        stack.append(p)
    return keep, relevant
