"""Indexes the grounded task is built with: set bits of a mask and the successor index
(operators keyed by one precondition fact)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from .pddl.ast import Atom

if TYPE_CHECKING:
    from .task import Operator

__all__ = ["bits", "successor_index"]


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
