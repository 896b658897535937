"""The fault campaign tool runs and reports the fields its --json promises."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_bench_faults_json_has_the_campaign_fields() -> None:
    proc = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "bench_faults.py"), "--runs", "2", "--seed", "3", "--json"],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr
    data = json.loads(proc.stdout)
    for key in ("runs", "recoverable", "recovered", "unrecoverable", "reported_with_cause", "rows"):
        assert key in data
    assert data["runs"] == 2 and len(data["rows"]) == 2
    assert data["recoverable"] + data["unrecoverable"] == 2
    assert data["recovered"] <= data["recoverable"]
    row = data["rows"][0]
    assert row["fault"]["kind"] in {"displace", "drop", "move-block", "slip", "block"}
    assert isinstance(row["success"], bool) and "why" in row
