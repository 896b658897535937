"""The reaching benchmark's position-only ceiling, and the LWA-4D shoulder ball it rests on."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

import bench_reach as br  # noqa: E402

SHOULDER = np.array([0.0, 0.0, 0.24])


@pytest.fixture(scope="module")
def lwa4d():  # type: ignore[no-untyped-def]
    spec = br.default_arms()[0]
    arm = br.load_arm(spec.urdf, base_link=spec.base, tip_link=spec.tip)
    return arm, np.radians(spec.start_deg)


def _segment_distance(p0: np.ndarray, p1: np.ndarray, x: np.ndarray) -> float:
    d = p1 - p0
    t = float(np.clip((x - p0) @ d / (d @ d), 0.0, 1.0))
    return float(np.linalg.norm(p0 + t * d - x))


def test_no_lwa4d_configuration_puts_the_tcp_inside_the_shoulder_ball(lwa4d) -> None:  # type: ignore[no-untyped-def]
    arm, _ = lwa4d
    rng = np.random.default_rng(0)
    qs = rng.uniform(arm.lower, arm.upper, size=(20000, arm.n_dofs))
    qs[::2, 3] = np.where(rng.random(10000) < 0.5, arm.lower[3], arm.upper[3])  # elbow at a limit
    d = np.array([np.linalg.norm(arm.forward(q)[:3, 3] - SHOULDER) for q in qs])
    assert d.min() >= br.LWA4D_SHOULDER_BALL_M - 1e-6
    assert d.min() < br.LWA4D_SHOULDER_BALL_M + 0.01  # the bound is close to what the arm reaches


def test_position_ceiling_refuses_lines_through_the_ball_and_passes_clear_ones(lwa4d) -> None:  # type: ignore[no-untyped-def]
    arm, q0 = lwa4d
    p0 = arm.forward(q0)[:3, 3].copy()
    rng = np.random.default_rng(1)
    through = clear = None
    while through is None or clear is None:
        T = arm.forward(rng.uniform(arm.lower, arm.upper)).copy()
        d = _segment_distance(p0, T[:3, 3], SHOULDER)
        if through is None and d < 0.05:
            through = T
        if clear is None and d > 0.3:
            clear = T
    q, _, _ = br.position_ceiling(arm, q0.copy(), through)
    assert not br.reached(arm, q, through)
    q, _, _ = br.position_ceiling(arm, q0.copy(), clear)
    assert br.reached(arm, q, clear)


def test_bench_reach_json_rows() -> None:
    proc = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "bench_reach.py"), "--arm", "lwa4d", "--n", "3",
         "--only", "position only", "goal selection", "--json"],
        capture_output=True, text=True, timeout=600,
    )
    assert proc.returncode == 0, proc.stderr
    rows = json.loads(proc.stdout)
    assert [r["solver"] for r in rows] == ["ceiling, position only (any orientation)", "goal selection"]
    for r in rows:
        assert 0.0 <= r["success_rate"] <= 1.0 and r["median_ms"] > 0.0 and r["n"] == 3
    assert rows[1]["success_rate"] == 1.0
    assert rows[0]["machine"] == rows[1]["machine"] and rows[0]["machine"]["numpy"] == np.__version__
