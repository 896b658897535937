"""The replay benchmark runs, checks bit identity and reports the fields its --json promises (no speed asserted)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_bench_replay_json_has_the_timings_and_finds_the_replay_identical() -> None:
    proc = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "bench_replay.py"), "--scene", str(ROOT / "worlds" / "screwdriver.toml"),
         "--repeat", "1", "--json"],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr
    (row,) = json.loads(proc.stdout)
    assert row["scene"] == "worlds/screwdriver.toml" and row["actions"] == 8 and row["steps"] > 1000
    assert row["bit_identical"] is True
    for key in ("skills", "logged", "replay", "bare"):
        assert row[f"{key}_wall_s"] > 0.0 and row[f"{key}_cpu_s"] > 0.0, key
    assert row["ratio_wall"] > 0.0 and row["replay_us_per_step"] > 0.0
    assert row["machine"]["cpus"] >= 1


def test_bench_replay_refuses_a_bad_repeat() -> None:
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "bench_replay.py"), "--repeat", "0"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and "--repeat" in proc.stderr and "Traceback" not in proc.stderr
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "bench_replay.py"), "--scene", "no/such.toml"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and proc.stderr.startswith("bench_replay: error: ") and "such.toml" in proc.stderr
    assert "Traceback" not in proc.stderr
