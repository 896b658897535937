"""The complement of derived facts in the delete relaxation: negated rules.

A condition ``(not D)`` on a derived fact (a compiled ``forall``, or a domain's own
negated derived predicate) is a fact of the relaxed task, made true by zero-cost
rules computed here from D's ground rules.
"""

from __future__ import annotations

from ..task import Task, bits

__all__ = ["negated_axioms"]


def negated_axioms(task: Task, negmask: int) -> tuple[list[tuple[int, int]], int, int]:
    """Relaxed rules for the complement of every derived fact tested false (in ``negmask``):
    ``(precondition mask, added fact)`` over base facts, complements (``n + f``) and
    auxiliary facts (from ``2n``); ``negmask`` grown by every fact whose complement they
    use; the number of auxiliary facts.

    ``not D`` holds when every rule of ``D`` has a false body literal. A rule with one
    body literal contributes that literal's complement (a positive atom's complement
    fact, or a negated atom itself); a rule with several gets an auxiliary fact "this
    body is false", added by the complement of any one of them. Linear in the rules'
    size (Fast Downward multiplies the choices out into DNF). Where ``D`` may depend on
    itself (a positive derived literal of its own stratum), its complement is free (a
    rule without preconditions: optimistic, so every relaxed heuristic stays
    admissible)."""
    derived = task.derived_mask
    if not derived or not negmask & derived:
        return [], negmask & ~derived, 0
    base = len(task.facts)
    rules: dict[int, list[tuple[int, int]]] = {}
    layer_of: dict[int, int] = {}
    for k, layer in enumerate(task.axiom_layers):
        for head, body, neg in layer:
            h = head.bit_length() - 1
            rules.setdefault(h, []).append((body, neg))
            layer_of[h] = k
    out: list[tuple[int, int]] = []
    aux = 2 * base
    todo = bits(negmask & derived)
    done: set[int] = set()
    grown = negmask & ~derived
    while todo:
        d = todo.pop()
        if d in done:
            continue
        done.add(d)
        grown |= 1 << d
        own = rules.get(d, [])
        if any(layer_of.get(f) == layer_of[d] for body, _n in own for f in bits(body)
               if derived >> f & 1):
            out.append((0, base + d))
            continue
        # each rule's complement literals
        choices = [[base + f for f in bits(body)] + bits(neg) for body, neg in own]
        if any(not c for c in choices):
            continue  # a rule with an empty body: D always holds, not D never
        pre = 0
        for c in choices:
            if len(c) == 1:
                pre |= 1 << c[0]
            else:
                for f in c:
                    out.append((1 << f, aux))
                pre |= 1 << aux
                aux += 1
            for f in c:
                if f >= base:
                    grown |= 1 << (f - base)
                    if derived >> (f - base) & 1 and f - base not in done:
                        todo.append(f - base)
        out.append((pre, base + d))
    return out, grown, aux - 2 * base
