"""The machine a run or a benchmark ran on, kept with its numbers so they can be compared.

Absolute speeds (real-time factors, µs per control step, ms per IK query) differ
between machines by factors of two. ``report.json`` records :func:`machine` beside
its package ``versions``; the benchmarks (``tools/bench_*.py``) print
:func:`summary` with every table and add :func:`describe` to every ``--json`` row
as ``machine``. Standard library only.
"""

from __future__ import annotations

import os
import platform
from collections.abc import Iterable
from importlib import metadata

__all__ = ["LIBRARIES", "describe", "machine", "package_versions", "summary"]

#: The libraries that do the benchmarks' work.
LIBRARIES = ("numpy", "scipy", "dartpy")


def _cpu_model() -> str:
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown CPU"


def machine() -> dict[str, object]:
    """``cpu`` (model name), ``cpus`` (count) and ``system`` (OS and release)."""
    return {
        "cpu": _cpu_model(),
        "cpus": os.cpu_count() or 0,
        "system": f"{platform.system()} {platform.release()}",
    }


def package_versions(names: Iterable[str]) -> dict[str, str]:
    """``python`` and each installed distribution's version (``not installed`` if absent)."""
    out = {"python": platform.python_version()}
    for name in names:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def describe(libraries: Iterable[str] = LIBRARIES) -> dict[str, object]:
    """:func:`machine` and :func:`package_versions` in one JSON-ready dict."""
    return {**machine(), **package_versions(libraries)}


def summary(info: dict[str, object] | None = None) -> str:
    """One line: ``machine: <cpu>, <n> CPUs, <system>, Python x.y.z, numpy …, scipy …, dartpy …``."""
    d = describe() if info is None else info
    libs = ", ".join(f"{lib} {d[lib]}" for lib in LIBRARIES)
    return f"machine: {d['cpu']}, {d['cpus']} CPUs, {d['system']}, Python {d['python']}, {libs}"
