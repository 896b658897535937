"""The machine line the benchmarks print with their numbers."""

from __future__ import annotations

import platform
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))

import machine  # noqa: E402


def test_describe_names_the_cpu_and_the_versions() -> None:
    d = machine.describe()
    assert d["python"] == platform.python_version()
    assert d["numpy"] == np.__version__
    assert isinstance(d["cpus"], int) and d["cpus"] >= 1
    assert isinstance(d["cpu"], str) and d["cpu"]


def test_summary_is_one_line_with_every_field() -> None:
    d = {"cpu": "Some CPU @ 1.0GHz", "cpus": 3, "system": "Linux 6", "python": "3.11.7",
         "numpy": "2.0", "scipy": "1.1", "dartpy": "not installed"}
    line = machine.summary(d)
    assert line == ("machine: Some CPU @ 1.0GHz, 3 CPUs, Linux 6, Python 3.11.7, "
                    "numpy 2.0, scipy 1.1, dartpy not installed")
