"""The clutter benchmark runs two scenes on a real local Ray (DART, OMPL) and reports its fields."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_bench_scenes_json_has_the_rates_the_bound_and_the_machine() -> None:
    proc = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "bench_scenes.py"), "--n", "2", "--seed", "0", "--workers", "1", "--json"],
        capture_output=True, text=True, timeout=900,
    )
    assert proc.returncode == 0, proc.stderr
    data = json.loads(proc.stdout)
    assert data["scenes"] == 2 and [r["index"] for r in sorted(data["rows"], key=lambda r: r["index"])] == [0, 1]
    assert data["backend"] == "local Ray, 1 CPUs" and data["machine"]["cpus"] >= 1
    for row in data["rows"]:
        assert isinstance(row["bound"]["feasible"], bool) and row["bound"]["time_s"] > 0
        assert row["params"]["fixtures"] >= 1  # a clutter sample
        assert row["moved"] == (row["steps"] > 0)
    ok = sum(r["success"] for r in data["rows"])
    assert data["success"]["k"] == ok and data["success"]["n"] == 2
    lo, hi = data["success"]["ci95"]
    assert 0.0 <= lo <= ok / 2 <= hi <= 1.0
    under = [r for r in data["rows"] if r["bound"]["feasible"]]
    assert data["under_bound"]["k"] == len(under)
    assert data["median_planning_s"] is not None and data["median_planning_s"] > 0


def test_bench_scenes_refuses_an_unknown_arm_in_one_line() -> None:
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "bench_scenes.py"), "--arm", "ur5"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert "invalid choice: 'ur5' (choose from 'lwa4d', 'panda')" in proc.stderr
