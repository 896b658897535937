"""PDDL tokens with their positions (1-based line and column).

PDDL is case-insensitive: every name is lowercased here, once. A comment runs
from ``;`` to the end of the line.
"""

from __future__ import annotations

import re
from typing import Literal

__all__ = ["Token", "TokenKind", "tokenize"]

TokenKind = Literal["(", ")", "name"]

_TOKEN = re.compile(r"(?P<ws>[ \t\r\f\v]+)|(?P<nl>\n)|(?P<comment>;[^\n]*)|(?P<paren>[()])|(?P<name>[^\s();]+)")


class Token:
    """One token: ``kind`` is ``"("``, ``")"`` or ``"name"``; ``text`` is lowercased.
    Immutable by convention (a plain slotted class: tokens are made by the thousand)."""

    __slots__ = ("kind", "text", "line", "column")
    kind: TokenKind
    text: str
    line: int
    column: int

    def __init__(self, kind: TokenKind, text: str, line: int, column: int) -> None:
        self.kind, self.text, self.line, self.column = kind, text, line, column

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, Token) and (self.kind, self.text, self.line, self.column)
                == (other.kind, other.text, other.line, other.column))

    def __hash__(self) -> int:
        return hash((self.kind, self.text, self.line, self.column))

    def __repr__(self) -> str:
        return f"Token({self.kind!r}, {self.text!r}, {self.line}, {self.column})"

    def describe(self) -> str:
        """The token as an error message quotes it."""
        return f"'{self.text}'"


def tokenize(text: str) -> list[Token]:
    """Split PDDL text into tokens; names are lowercased, comments dropped."""
    tokens: list[Token] = []
    line, line_start = 1, 0
    for match in _TOKEN.finditer(text):
        group = match.lastgroup
        if group == "nl":
            line += 1
            line_start = match.end()
        elif group == "paren":
            paren = match.group()
            kind: TokenKind = "(" if paren == "(" else ")"
            tokens.append(Token(kind, paren, line, match.start() - line_start + 1))
        elif group == "name":
            tokens.append(Token("name", match.group().lower(), line, match.start() - line_start + 1))
    return tokens


def end_position(text: str) -> tuple[int, int]:
    """Line and column just after the last character of ``text`` (for EOF errors)."""
    line = text.count("\n") + 1
    last_nl = text.rfind("\n")
    return line, len(text) - last_nl
