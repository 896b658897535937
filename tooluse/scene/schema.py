"""Strict reading of TOML tables: every key known, every required key present.

A :class:`Table` wraps one TOML table with its dotted path (``screw[0]``) and
the file it came from, so every error names the file and the key.
"""

from __future__ import annotations

import difflib
import math
import tomllib
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from tooluse.errors import SceneError, format_choices

__all__ = ["Table", "short_repr", "read_toml_file", "MAX_ECHO"]

MAX_ECHO = 60  # characters of a bad value an error message quotes


def read_toml_file(path: Path, kind: str, max_bytes: int) -> tuple[bytes, dict[str, Any]]:
    """The bytes and parsed TOML of a ``kind`` file ("scene", "spec"); every problem is a
    SceneError: not a regular file, larger than ``max_bytes``, not UTF-8, nested or with
    numbers beyond what tomllib can bound (:mod:`tooluse.scene.toml_guard`), not TOML."""
    from tooluse.input_files import UnreadableFile, read_text_bounded
    from tooluse.scene.toml_guard import check_toml_text

    file = str(path)
    try:
        text = read_text_bounded(path, max_bytes)
    except UnreadableFile as exc:
        raise SceneError(file, "<file>", f"cannot read {kind} file: {exc.reason}") from None
    check_toml_text(text, file)
    try:
        return text.encode("utf-8"), tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SceneError(file, "<toml>", f"not valid TOML: {exc}") from None


def short_repr(value: Any) -> str:
    """``repr(value)`` cut to :data:`MAX_ECHO` characters: an error line quotes, never dumps.

    Containers are cut before their repr is built, so a huge or deep value costs nothing."""
    if isinstance(value, (list, tuple)):
        head = ", ".join(short_repr(v) if not isinstance(v, (list, tuple, Mapping)) else "[...]"
                         for v in value[:8])
        text = f"[{head}{', ...' if len(value) > 8 else ''}]"
    elif isinstance(value, Mapping):
        text = "{" + ", ".join(f"{k!s:.20} = ..." for k in list(value)[:4]) + (", ...}" if len(value) > 4 else "}")
    elif isinstance(value, int) and not isinstance(value, bool) and value.bit_length() > 200:
        return f"an integer of about {int(value.bit_length() * 0.30103)} digits"
    else:
        text = repr(value)
    return text if len(text) <= MAX_ECHO else text[: MAX_ECHO - 3] + "..."


def _float(table: "Table", name: str, value: int | float) -> float:
    try:
        return float(value)
    except OverflowError:
        raise table.error(name, f"number too large for a float: {short_repr(value)}") from None


class Table:
    """One TOML table read strictly: call :meth:`done` after reading every key."""

    def __init__(self, data: Mapping[str, Any], file: str, path: str) -> None:
        if not isinstance(data, Mapping):
            raise SceneError(file, path or "<top>", f"expected a table, got {type(data).__name__}")
        self.data, self.file, self.path = data, file, path
        self._read: set[str] = set()

    def key(self, name: str) -> str:
        return f"{self.path}.{name}" if self.path else name

    def error(self, name: str, message: str) -> SceneError:
        key = self.key(name)
        return SceneError(self.file, key if len(key) <= MAX_ECHO else key[: MAX_ECHO - 3] + "...", message)

    def _get(self, name: str, default: Any, required: bool) -> Any:
        self._read.add(name)
        if name not in self.data:
            if required:
                unread = [k for k in self.data if k not in self._read]
                close = difflib.get_close_matches(name, unread, n=1, cutoff=0.75)
                hint = f" (found unknown key '{close[0]}': did you mean '{name}'?)" if close else ""
                raise self.error(name, f"missing required key{hint}")
            return default
        return self.data[name]

    def has(self, name: str) -> bool:
        """Whether the optional key ``name`` is given (it counts as a valid key either way)."""
        self._read.add(name)
        return name in self.data

    def string(self, name: str, default: str | None = None, required: bool = True) -> str:
        value = self._get(name, default, required and default is None)
        if not isinstance(value, str) or not value:
            raise self.error(name, f"expected a non-empty string, got {short_repr(value)}")
        return value

    def number(
        self,
        name: str,
        default: float | None = None,
        *,
        positive: bool = False,
        nonnegative: bool = False,
    ) -> float:
        value = self._get(name, default, default is None)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.error(name, f"expected a number, got {short_repr(value)}")
        value = _float(self, name, value)
        if not math.isfinite(value):
            raise self.error(name, f"expected a finite number, got {value!r}")
        if positive and value <= 0:
            raise self.error(name, f"expected a positive number, got {value!r}")
        if nonnegative and value < 0:
            raise self.error(name, f"expected a number >= 0, got {value!r}")
        return value

    def vector(
        self, name: str, length: int, default: Sequence[float] | None = None, *, unit: bool = False
    ) -> tuple[float, ...]:
        value = self._get(name, default, default is None)
        if (
            not isinstance(value, (list, tuple))
            or len(value) != length
            or any(isinstance(v, bool) or not isinstance(v, (int, float)) for v in value)
        ):
            raise self.error(name, f"expected a list of {length} numbers, got {short_repr(value)}")
        out = tuple(_float(self, name, v) for v in value)
        if not all(math.isfinite(v) for v in out):
            raise self.error(name, f"expected finite numbers, got {short_repr(value)}")
        if unit:
            scale = max(abs(v) for v in out)  # (first scaled: [1e308, 1e308, 0] must not overflow)
            out = tuple(v / scale for v in out) if scale > 1.0 else out
            norm = math.sqrt(sum(v * v for v in out))
            if norm < 1e-9:
                raise self.error(name, f"expected a non-zero axis, got {short_repr(value)}")
            out = tuple(v / norm for v in out)
        return out

    def vector3(
        self, name: str, default: Sequence[float] | None = None, *, unit: bool = False
    ) -> tuple[float, float, float]:
        """:meth:`vector` of length 3, typed as a 3-tuple."""
        x, y, z = self.vector(name, 3, default, unit=unit)
        return (x, y, z)

    def numbers(self, name: str, default: Sequence[float] | None = None) -> tuple[float, ...]:
        value = self._get(name, default, default is None)
        if not isinstance(value, (list, tuple)) or any(
            isinstance(v, bool) or not isinstance(v, (int, float)) for v in value
        ):
            raise self.error(name, f"expected a list of finite numbers, got {short_repr(value)}")
        out = tuple(_float(self, name, v) for v in value)
        if not all(math.isfinite(v) for v in out):
            raise self.error(name, f"expected a list of finite numbers, got {short_repr(value)}")
        return out

    def strings(self, name: str, default: Sequence[str] | None = None) -> tuple[str, ...]:
        value = self._get(name, default, default is None)
        if not isinstance(value, (list, tuple)) or not all(isinstance(v, str) and v for v in value):
            raise self.error(name, f"expected a list of strings, got {short_repr(value)}")
        return tuple(value)

    def table(self, name: str, required: bool = True) -> Table | None:
        value = self._get(name, None, required)
        if value is None:
            return None
        return Table(value, self.file, self.key(name))

    def required_table(self, name: str) -> Table:
        """The sub-table ``name``; its absence is an error naming the key."""
        table = self.table(name)
        assert table is not None  # table(required=True) raised if it was missing
        return table

    def tables(self, name: str, required: bool = False) -> list[Table]:
        value = self._get(name, [], required)
        if isinstance(value, Mapping):
            value = [value]
        if not isinstance(value, list):
            raise self.error(name, f"expected an array of tables ([[{name}]]), got {short_repr(value)}")
        return [Table(v, self.file, f"{self.key(name)}[{i}]") for i, v in enumerate(value)]

    def done(self) -> None:
        """Raise on the first key that nothing read: unknown keys are errors."""
        unknown = sorted(set(self.data) - self._read)
        if unknown:
            close = difflib.get_close_matches(unknown[0], sorted(self._read), n=1, cutoff=0.6)
            hint = f" (did you mean '{close[0]}'?)" if close else ""
            raise self.error(unknown[0], f"unknown key{hint}; valid keys: {format_choices(self._read)}")
