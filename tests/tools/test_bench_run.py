"""The execution benchmark runs and reports the fields its --json promises (no speed asserted)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_bench_run_json_has_the_timing_fields_and_the_breakdown() -> None:
    proc = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "bench_run.py"), "--scene", str(ROOT / "worlds" / "screwdriver.toml"),
         "--modes", "kinematic", "--no-cli", "--json"],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr
    (row,) = json.loads(proc.stdout)
    assert row["scene"] == "screwdriver" and row["mode"] == "kinematic" and row["success"] is True
    assert row["control_steps"] > 1000 and row["sim_s"] > 10.0
    assert row["machine"]["cpus"] >= 1 and row["machine"]["cpu"] and row["machine"]["dartpy"] != "not installed"
    for key in ("wall_s", "cpu_s", "real_time_factor", "cpu_real_time_factor", "median_step_us",
                "p95_step_us", "controller_step_us"):
        assert row[key] > 0.0, key
    parts = row["breakdown_cpu_us_per_step"]
    assert set(parts) == {"controller", "world_step", "contact_check", "recorder", "motion_planning"}
    for key in ("world_step", "contact_check", "recorder", "controller"):
        assert parts[key] > 0.0, (key, parts)
    assert "cli_real_time_factor" not in row  # --no-cli
