"""A scan of TOML text before :mod:`tomllib` reads it, for what tomllib cannot bound.

tomllib recurses once per nested array or inline table (10⁵ ``[`` exhaust the
stack) and converts integer literals with ``int()`` (beyond Python's int-str
limit of 4300 digits it raises a bare ValueError). :func:`check_toml_text`
walks the text once, with strings and comments skipped, and raises
:class:`~tooluse.errors.SceneError` naming the file, the line and the key.
"""

from __future__ import annotations

import re

from tooluse.errors import SceneError

__all__ = ["check_toml_text", "MAX_NESTING", "MAX_DIGITS"]

MAX_NESTING = 32  # nested arrays / inline tables in one value (the schema needs 1)
MAX_DIGITS = 400  # digits of one number literal (a float ends near 10^308)

# strings (basic, literal, multi-line), comments, brackets, newlines, digit runs
_TOKEN = re.compile(
    r'"""(?:[^"\\]|\\.|"(?!""))*"""|\'\'\'.*?\'\'\'|"(?:[^"\\\n]|\\.)*"|\'[^\'\n]*\'|#[^\n]*'
    r"|[\[\]{}\n]|[0-9_]{%d,}" % (MAX_DIGITS + 1),
    re.DOTALL,
)
_KEY = re.compile(r"^[ \t]*([A-Za-z0-9_.\"' -]+?)[ \t]*=", re.MULTILINE)
_HEADER = re.compile(r"^[ \t]*\[\[?[ \t]*([A-Za-z0-9_.\"' -]+?)[ \t]*\]\]?", re.MULTILINE)


def check_toml_text(text: str, file: str) -> None:
    """Raise SceneError if a value nests deeper than MAX_NESTING or a number is too long."""
    depth = 0
    line = 1
    for match in _TOKEN.finditer(text):
        token = match.group()
        first = token[0]
        if first == "\n":
            line += 1
        elif first in "[{":
            depth += 1
            if depth > MAX_NESTING:
                raise SceneError(file, _key_at(text, match.start()),
                                 f"line {line}: arrays or inline tables nested deeper than {MAX_NESTING}")
        elif first in "]}":
            depth = max(depth - 1, 0)
        elif first in "\"'":
            line += token.count("\n")
        elif first != "#":  # a run of digits
            raise SceneError(file, _key_at(text, match.start()),
                             f"line {line}: a number with more than {MAX_DIGITS} digits")


def _key_at(text: str, pos: int) -> str:
    """``table.key`` for the value at ``pos`` (``block[1].mass``): the last header and key
    before it, arrays of tables (``[[block]]``) counted as the loader numbers them."""
    before = text[:pos]
    keys = list(_KEY.finditer(before))
    key = keys[-1].group(1).strip() if keys else "<toml>"
    counts: dict[str, int] = {}
    path = ""
    for header in _HEADER.finditer(before):
        if keys and header.start() > keys[-1].start():
            break
        name = header.group(1).strip()
        if header.group().lstrip().startswith("[["):
            counts[name] = counts.get(name, -1) + 1
            for sub in [k for k in counts if k.startswith(name + ".")]:
                del counts[sub]  # a new [[block]]: its [[block.hole]] count restarts
        parts = name.split(".")
        path = ".".join(
            f"{part}[{counts['.'.join(parts[: i + 1])]}]" if ".".join(parts[: i + 1]) in counts else part
            for i, part in enumerate(parts)
        )
    return f"{path}.{key}" if path and keys else (path or key)
