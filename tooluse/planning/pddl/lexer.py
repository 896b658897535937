"""PDDL tokens with their positions (1-based line and column).

PDDL is case-insensitive: every name is lowercased here, once. A comment runs
from ``;`` to the end of the line.
"""

from __future__ import annotations

import re
from typing import Literal

__all__ = ["Token", "TokenKind", "tokenize"]

TokenKind = Literal["(", ")", "name"]

_TOKEN = re.compile(r"[()]|[^\s();]+")  # within a line, comment cut off


class Token:
    """One token: ``kind`` is ``"("``, ``")"`` or ``"name"``; ``text`` is lowercased.
    Immutable by convention (a plain slotted class: tokens are made by the thousand)."""

    __slots__ = ("kind", "text", "line", "column")
    kind: TokenKind
    text: str
    line: int
    column: int

    def __init__(self, kind: TokenKind, text: str, line: int, column: int) -> None:
        self.kind = kind  # one assignment a line: faster than unpacking a tuple
        self.text = text
        self.line = line
        self.column = column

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
    """Split PDDL text into tokens; names are lowercased, comments dropped.

    Line by line (only ``\\n`` ends a line); ASCII text is lowercased in one go
    (lowercasing can change the length of other text, so it goes token by token)."""
    tokens: list[Token] = []
    append = tokens.append
    whole = text.isascii()
    if whole:
        text = text.lower()
    for line, chunk in enumerate(text.split("\n"), 1):
        cut = chunk.find(";")
        if cut >= 0:
            chunk = chunk[:cut]
        for match in _TOKEN.finditer(chunk):
            word = match.group()
            if word == "(":
                append(Token("(", word, line, match.start() + 1))
            elif word == ")":
                append(Token(")", word, line, match.start() + 1))
            else:
                append(Token("name", word if whole else word.lower(), line, match.start() + 1))
    return tokens


def end_position(text: str) -> tuple[int, int]:
    """Line and column just after the last character of ``text`` (for EOF errors)."""
    line = text.count("\n") + 1
    last_nl = text.rfind("\n")
    return line, len(text) - last_nl
