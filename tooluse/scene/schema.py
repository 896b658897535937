"""Strict reading of TOML tables: every key known, every required key present.

A :class:`Table` wraps one TOML table with its dotted path (``screw[0]``) and
the file it came from, so every error names the file and the key.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from tooluse.errors import SceneError, format_choices

__all__ = ["Table", "read_toml_file"]


def read_toml_file(path: Path, kind: str, max_bytes: int) -> tuple[bytes, dict[str, Any]]:
    """The bytes and parsed TOML of a ``kind`` file ("scene", "spec"); every problem is a SceneError."""
    file = str(path)
    try:
        size = path.stat().st_size
        if size > max_bytes:
            raise SceneError(file, "<file>", f"{kind} file is {size} bytes; the limit is {max_bytes}")
        raw = path.read_bytes()
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise SceneError(file, "<file>", f"not UTF-8 text: {exc.reason} at byte {exc.start}") from None
    except OSError as exc:
        raise SceneError(file, "<file>", f"cannot read {kind} file: {exc.strerror or exc}") from None
    try:
        return raw, tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SceneError(file, "<toml>", f"not valid TOML: {exc}") from None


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
        return SceneError(self.file, self.key(name), message)

    def _get(self, name: str, default: Any, required: bool) -> Any:
        self._read.add(name)
        if name not in self.data:
            if required:
                raise self.error(name, "missing required key")
            return default
        return self.data[name]

    def has(self, name: str) -> bool:
        return name in self.data

    def string(self, name: str, default: str | None = None, required: bool = True) -> str:
        value = self._get(name, default, required and default is None)
        if not isinstance(value, str) or not value:
            raise self.error(name, f"expected a non-empty string, got {value!r}")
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
            raise self.error(name, f"expected a number, got {value!r}")
        value = float(value)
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
            raise self.error(name, f"expected a list of {length} numbers, got {value!r}")
        out = tuple(float(v) for v in value)
        if not all(math.isfinite(v) for v in out):
            raise self.error(name, f"expected finite numbers, got {value!r}")
        if unit:
            norm = math.sqrt(sum(v * v for v in out))
            if norm < 1e-9:
                raise self.error(name, f"expected a non-zero axis, got {value!r}")
            out = tuple(v / norm for v in out)
        return out

    def numbers(self, name: str, default: Sequence[float] | None = None) -> tuple[float, ...]:
        value = self._get(name, default, default is None)
        if not isinstance(value, (list, tuple)) or any(
            isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v)
            for v in value
        ):
            raise self.error(name, f"expected a list of finite numbers, got {value!r}")
        return tuple(float(v) for v in value)

    def strings(self, name: str, default: Sequence[str] | None = None) -> tuple[str, ...]:
        value = self._get(name, default, default is None)
        if not isinstance(value, (list, tuple)) or not all(isinstance(v, str) and v for v in value):
            raise self.error(name, f"expected a list of strings, got {value!r}")
        return tuple(value)

    def table(self, name: str, required: bool = True) -> Table | None:
        value = self._get(name, None, required)
        if value is None:
            return None
        return Table(value, self.file, self.key(name))

    def tables(self, name: str, required: bool = False) -> list[Table]:
        value = self._get(name, [], required)
        if isinstance(value, Mapping):
            value = [value]
        if not isinstance(value, list):
            raise self.error(name, f"expected an array of tables ([[{name}]]), got {value!r}")
        return [Table(v, self.file, f"{self.key(name)}[{i}]") for i, v in enumerate(value)]

    def done(self) -> None:
        """Raise on the first key that nothing read: unknown keys are errors."""
        unknown = sorted(set(self.data) - self._read)
        if unknown:
            raise self.error(unknown[0], f"unknown key; valid keys: {format_choices(self._read)}")
