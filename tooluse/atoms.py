"""Ground atoms, the one value type of symbolic facts: ``("at", "screw1", "table")``.

Perception produces them, the planner reads and writes them, execution monitoring
compares them. They live here, outside every layer, because perception must not
import the planner. Standard library only, and nothing from tooluse.
"""

from __future__ import annotations

__all__ = ["Atom", "format_atom"]

#: A ground atom: the predicate, then its arguments, all lowercase names.
Atom = tuple[str, ...]


def format_atom(atom: Atom) -> str:
    """``("holding", "screw1")`` -> ``"(holding screw1)"``; ``("handempty",)`` -> ``"(handempty)"``."""
    return "(" + " ".join(atom) + ")"
