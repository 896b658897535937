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


def test_bench_batch_accounts_for_every_second_of_each_worker_slot() -> None:
    proc = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "bench_batch.py"), "--runs", "2", "--workers", "1", "--plain", "--json"],
        capture_output=True, text=True, timeout=900,
    )
    assert proc.returncode == 0, proc.stderr
    data = json.loads(proc.stdout)
    assert data["same_rows"] is True
    assert [w["way"] for w in data["ways"]] == ["serial", "Ray, 1 worker", "plain processes, 1"]
    for w in data["ways"]:
        # one slot: its wall time is its tasks plus its idle time before, between and after them
        accounted = (data["runs"] * (w["mean_task_s"] + w["idle_between_per_task_s"]) + w["idle_before_first_s"]
                     + w["idle_after_last_s"] + w["idle_unused_slots_s"])
        assert abs(accounted - w["wall_s"]) < 0.01 * w["wall_s"], w
        assert w["processes"] == 1 and 0 < w["first_to_last_s"] <= w["wall_s"]
    serial, ray, plain = data["ways"]
    assert serial["cpu_s"]["driver"] > 0 and serial["cpu_s"]["workers"] == 0
    assert ray["cpu_s"]["workers"] > 0 and ray["cpu_s"]["ray"] > 0  # the worker and the Ray daemons are found
    assert plain["cpu_s"]["workers"] > 0
