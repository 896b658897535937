"""The batch benchmark runs its ways on a real local Ray and checks they agree."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

pytest.importorskip("ray")


def test_bench_batch_json_compares_serial_and_ray_on_the_same_rows() -> None:
    proc = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "bench_batch.py"), "--runs", "2", "--workers", "1", "--json"],
        capture_output=True, text=True, timeout=900,
    )
    assert proc.returncode == 0, proc.stderr
    data = json.loads(proc.stdout)
    assert data["same_rows"] is True and [w["way"] for w in data["ways"]] == ["serial", "Ray, 1 worker"]
    assert all(w["wall_s"] > 0 and w["runs_per_min"] > 0 for w in data["ways"])
    assert data["ways"][1]["ray_start_s"] > 0 and data["serial_run_s"] > 0
    assert "ray_overhead_share_of_a_run" in data and "load_before" in data and data["machine"]["cpus"] >= 1
