"""The machine a benchmark ran on, printed with its numbers so they can be compared.

Absolute speeds (real-time factors, µs per step, ms per IK query) differ between
machines by factors of two: the benchmarks print the CPU model, the CPU count and
the versions of Python and of the libraries that do the work with every table,
and add them to every ``--json`` row as ``machine``.
"""

from __future__ import annotations

import os
import platform
from importlib import metadata

__all__ = ["describe", "summary"]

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


def _version(dist: str) -> str:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return "not installed"


def describe() -> dict[str, object]:
    """CPU model, CPU count, OS, Python and library versions (a JSON-ready dict)."""
    return {
        "cpu": _cpu_model(),
        "cpus": os.cpu_count() or 0,
        "system": f"{platform.system()} {platform.release()}",
        "python": platform.python_version(),
        **{lib: _version(lib) for lib in LIBRARIES},
    }


def summary(info: dict[str, object] | None = None) -> str:
    """One line: ``machine: <cpu>, <n> CPUs, Python x.y.z, numpy …, scipy …, dartpy …``."""
    d = describe() if info is None else info
    libs = ", ".join(f"{lib} {d[lib]}" for lib in LIBRARIES)
    return f"machine: {d['cpu']}, {d['cpus']} CPUs, {d['system']}, Python {d['python']}, {libs}"
