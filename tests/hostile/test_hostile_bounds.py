"""Bounded resources at run time: the step bounds of one motion and of one run, and faults
that a run never reaches (the load-time refusals are in test_hostile_scene.py)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tests.helpers import DEMO_SCENE
from tests.motion.toy_arm import Q_READY, ToyArm
from tests.hostile.conftest import assert_refused
from tooluse.errors import MotionError
from tooluse.motion import LinePath, ResolvedRateParams, follow_path, move_joints


def test_a_motion_over_its_step_bound_is_refused_before_its_first_step() -> None:
    arm = ToyArm()
    T0 = arm.forward(Q_READY)
    T1 = T0.copy()
    T1[:3, 3] += [0.0, 0.0, 0.1]
    params = ResolvedRateParams(max_motion_steps=1000)
    steps: list[int] = []

    def on_step(qdot, dt):  # type: ignore[no-untyped-def]
        steps.append(1)
        return Q_READY

    slow = LinePath(T0, T1, linear_speed=1e-4, angular_speed=0.6)  # 1000 s: 800 000 steps
    with pytest.raises(MotionError, match=r"would take up to 8006\d\d control steps; the limit is 1000 "):
        follow_path(arm, Q_READY, slow, params, on_step=on_step)
    with pytest.raises(MotionError, match="the limit is 100"):
        move_joints(arm, Q_READY, Q_READY + 0.5, ResolvedRateParams(max_settle_steps=10, max_motion_steps=100),
                    on_step=on_step)
    assert steps == []
    # the same line at a sane speed fits the default bound and arrives
    fast = LinePath(T0, T1, linear_speed=0.1, angular_speed=0.6)
    assert follow_path(arm, Q_READY, fast, ResolvedRateParams()).position_error_m < 1e-3


def test_a_motion_that_may_stop_early_is_cut_at_the_bound() -> None:
    arm = ToyArm()
    T0 = arm.forward(Q_READY)
    T1 = T0.copy()
    T1[:3, 3] += [0.0, 0.0, 0.1]
    slow = LinePath(T0, T1, linear_speed=1e-4, angular_speed=0.6)
    count = [0]

    def stop_when(q: np.ndarray) -> bool:
        count[0] += 1
        return False

    with pytest.raises(MotionError):
        follow_path(arm, Q_READY, slow, ResolvedRateParams(max_motion_steps=1000), stop_when=stop_when)
    assert count[0] <= 1000


def test_a_run_over_its_step_bound_ends_with_exit_4_and_a_report(cli, tmp_path: Path, monkeypatch) -> None:
    import tooluse.execution.recorder as recorder

    monkeypatch.setattr(recorder, "MAX_RUN_STEPS", 400)
    out = tmp_path / "run"
    outcome = cli("run", DEMO_SCENE, "--out", out, "--json")
    line = [l for l in outcome.stderr.splitlines() if l.startswith("tooluse: error:")]
    assert outcome.code == 4, outcome.stderr
    assert line == ["tooluse: error: a run may take at most 400 control steps (tooluse.bounds)"]
    report = json.loads((out / "report.json").read_text())
    assert report["exit_code"] == 4 and report["success"] is False
    assert report["error_type"] == "LimitReached"
    with np.load(out / "trajectory.npz") as data:
        assert data["time"].shape == (400,)


def test_a_fault_beyond_the_plan_is_warned_and_reported(cli, tmp_path: Path) -> None:
    out = tmp_path / "run"
    outcome = cli("run", DEMO_SCENE, "--out", out, "--json", "--fault", "block@999:rack1")
    assert outcome.code == 0, outcome.stderr
    assert any("block@999:rack1 not applied" in w for w in outcome.warnings), outcome.warnings
    report = json.loads((out / "report.json").read_text())
    assert report["success"] is True
    [fault] = report["faults"]
    assert fault["spec"] == "block@999:rack1" and fault["applied"] is False
    assert "executed 8 action(s)" in fault["effect"]


def test_a_bad_time_limit_on_run_names_the_option(cli, tmp_path: Path) -> None:
    out = tmp_path / "never"
    assert_refused(cli("run", DEMO_SCENE, "--time-limit", "-1", "--out", out), 2, "run: --time-limit:")
    assert not out.exists()
