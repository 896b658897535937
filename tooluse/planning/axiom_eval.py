"""Derived facts of a state: the stratified fixpoint of the ground rules, from scratch or
updated from the parent state (Fast Downward's ``AxiomEvaluator``, made incremental).

Rules are ``(head, pre, neg)`` bit masks over the task's facts, grouped by stratum: a
rule's negated body facts are basic or of lower strata (negation by failure), its
positive ones may be of its own stratum (recursion). Per stratum the fixpoint is
semi-naive: each rule is tested when one of its trigger facts is true (its first
positive body fact that is not derived in the stratum), or, when all its positive body
facts are derived in the stratum, each time one of them becomes true (a queue of newly
derived facts). Rules without positive body facts are tested once.

*Update* (:meth:`AxiomEvaluator.update`): a successor's derived facts differ from its
parent's only in the *cone* of the basic facts the operator changed, the derived facts
whose rules depend on them, directly or through other derived facts. The rest keep the
parent's values (their rules see the same facts); the cone is recomputed by the same
fixpoint over the cone's rules only, with the rest fixed. The program for a cone is
compiled once per set of changed facts and cached (within a bound on its total size).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from .task_index import bits

__all__ = ["AxiomEvaluator", "MAX_CACHED_RULES"]

#: ``(head mask, positive body mask, negated body mask, head fact)``.
Rule = tuple[int, int, int, int]
#: One stratum of a program: rules without positive body facts; rules keyed by a
#: trigger fact; the mask of those facts; rules keyed by each of their positive body facts
#: that the stratum derives.
Layer = tuple[tuple[Rule, ...], Mapping[int, tuple[Rule, ...]], int,
              Mapping[int, tuple[Rule, ...]]]
#: The facts a program recomputes (mask) and its strata.
Program = tuple[int, tuple[Layer, ...]]

#: Most rules the cached update programs may hold together before the cache is cleared.
MAX_CACHED_RULES = 2_000_000


class AxiomEvaluator:
    """The derived facts of states of one task (see the module docstring)."""

    def __init__(self, layers: Iterable[Iterable[tuple[int, int, int]]]) -> None:
        self._rules: list[list[Rule]] = []  # per stratum
        self._stratum: dict[int, int] = {}  # head fact -> its stratum
        self._rules_of: dict[int, list[Rule]] = {}
        users: dict[int, set[int]] = {}  # fact -> heads of the rules using it
        derived = 0
        for k, layer in enumerate(layers):
            rules = []
            for head, pre, neg in layer:
                h = head.bit_length() - 1
                rule = (head, pre, neg, h)
                rules.append(rule)
                self._stratum[h] = k
                self._rules_of.setdefault(h, []).append(rule)
                derived |= head
                for f in bits(pre | neg):
                    users.setdefault(f, set()).add(h)
            self._rules.append(rules)
        self.derived_mask = derived
        self._users = {f: tuple(sorted(hs)) for f, hs in users.items()}
        self._full = self._program(derived)
        self._programs: dict[int, Program] = {}
        self._cached = 0

    @property
    def cache_size(self) -> tuple[int, int]:
        """(rules, programs) in the update cache (bounded by ``MAX_CACHED_RULES`` rules)."""
        return self._cached, len(self._programs)

    def evaluate(self, state: int) -> int:
        """``state`` with every derived fact recomputed from its basic facts."""
        return self._run(self._full, state & ~self.derived_mask)

    def update(self, parent: int, succ: int) -> int:
        """``succ``'s derived facts, given that ``succ`` carries the derived facts of
        ``parent`` (a state whose derived facts are right) and differs from it in basic
        facts only: just the cone of the changed basic facts is recomputed."""
        changed = (parent ^ succ) & ~self.derived_mask
        if not changed:
            return succ
        program = self._programs.get(changed)
        if program is None:
            program = self._program(self._cone(changed))
            size = sum(len(r) for layer in program[1] for r in (layer[0], *layer[1].values(),
                                                                *layer[3].values()))
            if self._cached + size > MAX_CACHED_RULES:
                self._programs.clear()
                self._cached = 0
            self._programs[changed] = program
            self._cached += size
        return self._run(program, succ & ~program[0])

    def cone(self, changed: int) -> int:
        """The derived facts whose value may depend on the facts of ``changed``."""
        return self._cone(changed)

    # -- programs ------------------------------------------------------------------------
    def _cone(self, changed: int) -> int:
        users = self._users
        seen: set[int] = set()
        stack = [h for f in bits(changed) for h in users.get(f, ())]
        while stack:
            h = stack.pop()
            if h not in seen:
                seen.add(h)
                stack.extend(g for g in users.get(h, ()) if g not in seen)
        mask = 0
        for h in seen:
            mask |= 1 << h
        return mask

    def _program(self, cone: int) -> Program:
        """The fixpoint over the rules of the heads in ``cone``, stratum by stratum."""
        heads = bits(cone)
        by_stratum: dict[int, list[Rule]] = {}
        for h in heads:
            by_stratum.setdefault(self._stratum[h], []).extend(self._rules_of[h])
        layers = []
        for k in sorted(by_stratum):
            own = 0  # the facts this stratum derives (here)
            for rule in by_stratum[k]:
                own |= rule[0]
            free: list[Rule] = []
            trig: dict[int, list[Rule]] = {}
            keyed: dict[int, list[Rule]] = {}
            trigmask = 0
            for rule in sorted(by_stratum[k], key=lambda r: (r[3], r[1], r[2])):
                pre = rule[1]
                outer = pre & ~own
                if outer:
                    f = (outer & -outer).bit_length() - 1
                    trig.setdefault(f, []).append(rule)
                    trigmask |= 1 << f
                elif not pre:
                    free.append(rule)
                for f in bits(pre & own):
                    keyed.setdefault(f, []).append(rule)
            layers.append((tuple(free), {f: tuple(r) for f, r in trig.items()}, trigmask,
                           {f: tuple(r) for f, r in keyed.items()}))
        return cone, tuple(layers)

    @staticmethod
    def _run(program: Program, s: int) -> int:
        """The fixpoint of ``program`` from ``s`` (its facts false in ``s``). A hot loop:
        once per generated state."""
        for free, trig, trigmask, keyed in program[1]:
            queue = []
            for head, pre, neg, h in free:
                if not s & head and not s & neg:
                    s |= head
                    if h in keyed:
                        queue.append(h)
            if s & trigmask:
                for f in bits(s & trigmask):
                    for head, pre, neg, h in trig[f]:
                        if not s & head and s & pre == pre and not s & neg:
                            s |= head
                            if h in keyed:
                                queue.append(h)
            for f in queue:  # grows while it is read
                for head, pre, neg, h in keyed[f]:
                    if not s & head and s & pre == pre and not s & neg:
                        s |= head
                        if h in keyed:
                            queue.append(h)
        return s
