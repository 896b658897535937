"""The machine a run or a benchmark ran on (report.json, the benchmarks' tables)."""

from __future__ import annotations

import platform

import numpy as np

from tooluse import machine_info
from tooluse.execution.report import RunReport


def test_describe_names_the_cpu_and_the_versions() -> None:
    d = machine_info.describe()
    assert d["python"] == platform.python_version()
    assert d["numpy"] == np.__version__
    assert isinstance(d["cpus"], int) and d["cpus"] >= 1
    assert isinstance(d["cpu"], str) and d["cpu"]


def test_summary_is_one_line_with_every_field() -> None:
    d = {"cpu": "Some CPU @ 1.0GHz", "cpus": 3, "system": "Linux 6", "python": "3.11.7",
         "numpy": "2.0", "scipy": "1.1", "dartpy": "not installed"}
    line = machine_info.summary(d)
    assert line == ("machine: Some CPU @ 1.0GHz, 3 CPUs, Linux 6, Python 3.11.7, "
                    "numpy 2.0, scipy 1.1, dartpy not installed")


def test_package_versions_mark_what_is_missing() -> None:
    v = machine_info.package_versions(["numpy", "no-such-distribution-xyz"])
    assert v == {"python": platform.python_version(), "numpy": np.__version__,
                 "no-such-distribution-xyz": "not installed"}


def test_report_json_records_the_machine() -> None:
    d = RunReport(scene="s.toml", goal="(g)").to_dict()
    assert d["machine"] == machine_info.machine()
    assert set(d["machine"]) == {"cpu", "cpus", "system"}
    assert d["versions"]["dartpy"] != "not installed"
