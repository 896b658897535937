"""Ground derived-predicate rules made small before the task is built (as Fast Downward's
translator does in ``axiom_rules.py``): only the rules that can matter, none dominated.

*Relevance*: a derived fact matters when an operator's precondition or effect condition,
or the goal, mentions it (either way), or when the body of a rule of a fact that matters
does. Rules of the other derived facts are dropped, and so are those facts: they could
never change which operators apply, what they do, or whether the goal holds.

*Dominance*: of two rules of one head, one whose body contains the other's is never
needed (the smaller body makes the head true whenever the larger does).
"""

from __future__ import annotations

from collections.abc import Iterable

from .pddl.ast import Atom

__all__ = ["GroundAxiom", "relevant_axioms", "undominated"]

#: Heads with more rules than this are not checked for dominance (quadratic in them).
MAX_DOMINANCE_RULES = 256

#: ``(head, positive body, negated body)``.
GroundAxiom = tuple[Atom, frozenset[Atom], frozenset[Atom]]


def relevant_axioms(axioms: list[GroundAxiom], used: Iterable[Atom]) -> list[GroundAxiom]:
    """The rules of the derived facts that ``used`` (the atoms of every precondition,
    effect condition and goal) depends on, directly or through other rules."""
    by_head: dict[Atom, list[GroundAxiom]] = {}
    for rule in axioms:
        by_head.setdefault(rule[0], []).append(rule)
    needed: set[Atom] = set()
    stack = [a for a in used if a in by_head]
    while stack:
        head = stack.pop()
        if head in needed:
            continue
        needed.add(head)
        for _h, pre, neg in by_head[head]:
            stack.extend(a for a in pre if a in by_head and a not in needed)
            stack.extend(a for a in neg if a in by_head and a not in needed)
    return [rule for rule in axioms if rule[0] in needed]


def undominated(axioms: list[GroundAxiom]) -> list[GroundAxiom]:
    """``axioms`` without the rules another rule of the same head dominates (its body
    is a subset of theirs) and without rules that use their own head; order kept."""
    by_head: dict[Atom, list[GroundAxiom]] = {}
    for rule in axioms:
        by_head.setdefault(rule[0], []).append(rule)
    dropped: set[int] = set()
    for rules in by_head.values():
        if not 2 <= len(rules) <= MAX_DOMINANCE_RULES:
            continue
        ordered = sorted(rules, key=lambda r: len(r[1]) + len(r[2]))
        kept: list[GroundAxiom] = []
        for rule in ordered:
            if any(pre <= rule[1] and neg <= rule[2] for _h, pre, neg in kept):
                dropped.add(id(rule))
            else:
                kept.append(rule)
    return [rule for rule in axioms if id(rule) not in dropped and rule[0] not in rule[1]]
