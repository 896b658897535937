"""The tables of ``docs/outputs.md``, rendered from :mod:`tooluse.outputs` (its fields' descriptions
and :data:`~tooluse.outputs.TRAJECTORY_ARRAYS`); ``tools/update_docs.py`` writes them.
Standard library only."""

from __future__ import annotations

import dataclasses
import types
from collections.abc import Mapping
from typing import Any, Union, get_args, get_origin, get_type_hints

from tooluse.outputs import TRAJECTORY_ARRAYS, Report

__all__ = ["field_rows", "markdown_table", "trajectory_markdown"]


def _type_name(tp: Any) -> str:
    origin, args = get_origin(tp), get_args(tp)
    if origin in (Union, types.UnionType):
        return " \\| ".join(_type_name(a) for a in args if a is not type(None)) + " \\| null"
    if origin is tuple:
        if args[-1] is Ellipsis:
            return f"list of {_type_name(args[0])}"
        return f"list of {len(args)} {_type_name(args[0])}"
    if origin is Mapping:
        return f"name → {_type_name(args[1])}"
    if tp is Any:
        return "any"
    return {"str": "string", "float": "number", "int": "integer", "bool": "boolean"}.get(
        tp.__name__, tp.__name__)


def _inner_dataclass(tp: Any) -> type | None:
    """The record type a field holds (itself, in a list, or as a mapping's values)."""
    if isinstance(tp, type) and dataclasses.is_dataclass(tp):
        return tp
    for arg in get_args(tp):
        inner = _inner_dataclass(arg)
        if inner is not None:
            return inner
    return None


def field_rows(cls: type = Report, prefix: str = "") -> list[tuple[str, str, str]]:
    """(dotted key, type, description) of every field, nested records expanded after it."""
    rows: list[tuple[str, str, str]] = []
    hints = get_type_hints(cls)
    for f in dataclasses.fields(cls):
        key, tp = prefix + f.name, hints[f.name]
        rows.append((key, _type_name(tp), f.metadata["doc"]))
        inner = _inner_dataclass(tp)
        if inner is not None:
            sep = "[]." if get_origin(tp) is tuple else ".NAME." if get_origin(tp) is Mapping else "."
            rows.extend(field_rows(inner, key + sep))
    return rows


def markdown_table(cls: type = Report) -> str:
    """The field table of ``docs/outputs.md`` for ``report.json``."""
    lines = ["| key | type | meaning |", "|---|---|---|"]
    lines += [f"| `{key}` | {kind} | {doc} |" for key, kind, doc in field_rows(cls)]
    return "\n".join(lines) + "\n"


def trajectory_markdown() -> str:
    """The array table of ``docs/outputs.md`` for ``trajectory.npz``."""
    lines = ["| array | shape | meaning |", "|---|---|---|"]
    lines += [f"| `{name}` | {shape} | {doc} |" for name, shape, doc in TRAJECTORY_ARRAYS]
    return "\n".join(lines) + "\n"
