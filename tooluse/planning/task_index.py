"""Indexes the grounded task is built with: set bits of a mask, the successor index
(operators keyed by one precondition fact) and the stratified axioms' index for deriving."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

from .pddl.ast import Atom

if TYPE_CHECKING:
    from .task import Operator

__all__ = ["DeriveLayer", "bits", "derive_index", "successor_index"]


def bits(mask: int) -> list[int]:
    """Indices of the set bits of ``mask`` (``>= 0``), ascending.

    A few set bits are peeled off one by one (lowest first); more are found with
    ``str.find`` on the reversed binary text: linear in the mask's length, where
    peeling every bit off a big integer is quadratic."""
    if not mask:
        return []
    if mask.bit_count() <= 16:
        out = []
        while mask:
            low = mask & -mask
            out.append(low.bit_length() - 1)
            mask ^= low
        return out
    text = bin(mask)[:1:-1]
    out = []
    append, find = out.append, text.find
    i = find("1")
    while i >= 0:
        append(i)
        i = find("1", i + 1)
    return out


DeriveLayer = tuple[tuple[tuple[int, int], ...], Mapping[int, int],
                    Mapping[int, tuple[tuple[int, int, int], ...]], int]


def derive_index(layers: tuple[tuple[tuple[int, int, int], ...], ...]
                  ) -> tuple[DeriveLayer, ...]:
    """For :meth:`~.task.Task.derive`, per stratum: the rules without positive body facts
    ``(head, neg)``; per fact, the heads of the rules whose whole body it is; the other
    rules keyed by every one of their positive body facts; the mask of all key facts."""
    out = []
    for layer in layers:
        free = []
        implied: dict[int, int] = {}
        keyed: dict[int, list[tuple[int, int, int]]] = {}
        keymask = 0
        for head, pre, neg in layer:
            if not pre:
                free.append((head, neg))
                continue
            keymask |= pre
            if not neg and pre & (pre - 1) == 0:  # a single body fact
                f = pre.bit_length() - 1
                implied[f] = implied.get(f, 0) | head
                continue
            for f in bits(pre):
                keyed.setdefault(f, []).append((head, pre, neg))
        out.append((tuple(free), implied, {f: tuple(r) for f, r in keyed.items()}, keymask))
    return tuple(out)


def successor_index(facts: tuple[Atom, ...], ops: list["Operator"]
                     ) -> tuple[tuple[tuple[int, tuple["Operator", ...]], ...], tuple["Operator", ...]]:
    """Key each operator by one precondition fact, preferring facts of large predicates
    (each of their facts is less likely to be true), so only operators whose key fact
    holds are tested."""
    per_predicate: dict[str, int] = {}
    for f in facts:
        per_predicate[f[0]] = per_predicate.get(f[0], 0) + 1
    groups: dict[int, list["Operator"]] = {}
    unkeyed: list["Operator"] = []
    for op in ops:
        pre = list(bits(op.pre_mask))
        if not pre:
            unkeyed.append(op)
            continue
        key = max(pre, key=lambda i: (per_predicate[facts[i][0]], -i))
        groups.setdefault(key, []).append(op)
    return tuple((k, tuple(v)) for k, v in sorted(groups.items())), tuple(unkeyed)
