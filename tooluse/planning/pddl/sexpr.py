"""Tokens -> s-expressions (nested lists that remember where they start).

A missing ``)`` is only visible at the end of the file; to point at the place
where the author forgot it, the reader looks inside the unclosed lists for a
section keyword (``(:action``, ``(:predicates`` ...) that appears deeper than a
section may, and reports ``expected ')' but found '(:action'`` there.

Lists may nest at most :data:`MAX_DEPTH` deep (real domains nest about 10
deep); a deeper ``(`` is a :class:`PDDLSyntaxError` at its position, so no
later reader (parser, normalizer, grounding: all recursive) can exhaust the
Python stack on 500 nested ``(and`` or 10⁵ unclosed parentheses.
"""

from __future__ import annotations

from typing import Union

from tooluse.errors import PDDLSyntaxError

from .lexer import Token, end_position, tokenize

__all__ = ["SList", "SExpr", "read_sexprs", "SECTION_KEYWORDS", "MAX_DEPTH"]

MAX_DEPTH = 100  # deepest nesting of parentheses accepted

#: Keywords that open a top-level section of a domain or a problem.
SECTION_KEYWORDS = frozenset(
    {
        ":requirements", ":types", ":constants", ":predicates", ":functions", ":action",
        ":derived", ":durative-action", ":axiom", ":objects", ":init", ":goal", ":metric",
        ":domain", ":constraints",
    }
)


class SList:
    """A parenthesised list; ``line``/``column`` are those of its ``(``."""

    __slots__ = ("items", "line", "column")
    items: tuple["SExpr", ...]
    line: int
    column: int

    def __init__(self, items: tuple["SExpr", ...], line: int, column: int) -> None:
        self.items = items
        self.line = line
        self.column = column

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, SList) and (self.items, self.line, self.column)
                == (other.items, other.line, other.column))

    def __hash__(self) -> int:
        return hash((self.items, self.line, self.column))

    def __repr__(self) -> str:
        return f"SList({self.items!r}, {self.line}, {self.column})"

    @property
    def head(self) -> str | None:
        """The first item's text if it is a name, else ``None``."""
        if self.items and isinstance(self.items[0], Token):
            return self.items[0].text
        return None

    def describe(self) -> str:
        """How error messages quote the list: ``'(:action'`` or ``'('``."""
        head = self.head
        return f"'({head}'" if head is not None else "'('"


SExpr = Union[Token, SList]


def _misplaced_section(lst: SList, depth: int) -> SList | None:
    """The first list deeper than depth 1 (inside ``define``) headed by a section keyword."""
    for item in lst.items:
        if isinstance(item, SList):
            if depth >= 1 and item.head in SECTION_KEYWORDS:
                return item
            found = _misplaced_section(item, depth + 1)
            if found is not None:
                return found
    return None


def read_sexprs(text: str, filename: str) -> list[SExpr]:
    """Read every top-level s-expression of ``text``; errors name ``filename:line:col``."""
    stack: list[tuple[Token, list[SExpr]]] = []
    top: list[SExpr] = []
    current = top  # the list being filled: that of the innermost open '(' or ``top``
    for token in tokenize(text):
        kind = token.kind
        if kind == "name":
            current.append(token)
        elif kind == "(":
            if len(stack) >= MAX_DEPTH:
                raise PDDLSyntaxError(
                    filename, token.line, token.column,
                    f"parentheses nested deeper than {MAX_DEPTH} levels",
                )
            current = []
            stack.append((token, current))
        else:
            if not stack:
                raise PDDLSyntaxError(filename, token.line, token.column, "unexpected ')'")
            opener, items = stack.pop()
            current = stack[-1][1] if stack else top
            current.append(SList(tuple(items), opener.line, opener.column))
    if stack:
        # Close everything and look for the place where a ')' was forgotten.
        innermost = stack[-1][0]
        node: SList | None = None
        while stack:
            opener, items = stack.pop()
            if node is not None:
                items.append(node)
            node = SList(tuple(items), opener.line, opener.column)
        assert node is not None
        misplaced = _misplaced_section(node, 0)
        if misplaced is not None:
            raise PDDLSyntaxError(
                filename, misplaced.line, misplaced.column,
                f"expected ')' but found {misplaced.describe()}",
            )
        line, column = end_position(text)
        opener_pos = f" (to close the '(' at {innermost.line}:{innermost.column})"
        raise PDDLSyntaxError(
            filename, line, column, f"expected ')' but found end of file{opener_pos}"
        )
    return top
