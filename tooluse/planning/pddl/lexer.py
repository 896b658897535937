"""PDDL tokens with their positions (1-based line and column).

PDDL is case-insensitive: every name is lowercased here, once. A comment runs
from ``;`` to the end of the line.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Literal

__all__ = ["Token", "TokenKind", "tokenize"]

TokenKind = Literal["(", ")", "name"]

_TOKEN = re.compile(r"(?P<ws>[ \t\r\f\v]+)|(?P<nl>\n)|(?P<comment>;[^\n]*)|(?P<paren>[()])|(?P<name>[^\s();]+)")


@dataclass(frozen=True, slots=True)
class Token:
    """One token: ``kind`` is ``"("``, ``")"`` or ``"name"``; ``text`` is lowercased."""

    kind: TokenKind
    text: str
    line: int
    column: int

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
