"""The whole screwdriver task, perceived, planned and executed in DART."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from tests.helpers import DEMO_SCENE as DEMO
from tooluse.execution import run_scene
from tooluse.execution.executor import RunOptions
from tooluse.scene import load_scene

EXPECTED_PLAN = [
    "(pick screw1 tray1)",
    "(insert screw1 hole1)",
    "(release screw1 hole1)",
    "(grasp-tool driver1 rack1)",
    "(engage driver1 screw1 hole1)",
    "(drive driver1 screw1 hole1)",
    "(disengage driver1 screw1)",
    "(return-tool driver1 rack1)",
]


PANDA = DEMO.with_name("screwdriver_panda.toml")
SCENES = {"lwa4d": DEMO, "panda": PANDA}


@pytest.fixture(scope="module", params=sorted(SCENES))
def scene_file(request):
    """The task on both arms: the LWA-4D and the Franka Panda (example-robot-data)."""
    return SCENES[request.param]


@pytest.fixture(scope="module")
def demo_run(tmp_path_factory, scene_file):
    out = tmp_path_factory.mktemp("demo")
    report = run_scene(load_scene(scene_file), out_dir=out)
    return report, out


def test_demo_succeeds_with_the_reports_sequence(demo_run) -> None:
    report, _ = demo_run
    assert report.success
    assert report.error is None
    assert report.plan == EXPECTED_PLAN
    assert [s.action for s in report.steps] == EXPECTED_PLAN
    assert all(s.ok for s in report.steps)


def test_demo_final_state_meets_the_done_criteria(demo_run, scene_file) -> None:
    report, _ = demo_run
    scene = load_scene(scene_file)
    m = report.metrics
    seated = scene.hole("hole1").seated_depth
    assert abs(m.screw_depth_m["screw1"] - seated) <= 0.5e-3
    assert m.screw_axis_error_deg["screw1"] <= 1.0
    assert m.tool_offset_from_place_m["driver1"] is not None
    assert m.tool_offset_from_place_m["driver1"] <= 5e-3
    assert m.ratchet_strokes >= 2
    assert m.joint_limit_violations == 0
    assert m.collisions == 0
    assert {"(screwed screw1 hole1)", "(at driver1 rack1)", "(handempty)"} <= set(report.final_facts)


def test_demo_writes_report_trajectory_and_summary(demo_run) -> None:
    report, out = demo_run
    data = json.loads((out / "report.json").read_text())
    for key in ("success", "goal", "plan", "steps", "final_facts", "objects", "metrics", "error"):
        assert key in data
    for key in ("action", "ok", "sim_time_s", "wall_time_s", "position_error_m", "orientation_error_rad", "iterations"):
        assert key in data["steps"][0]
    for key in ("ratchet_strokes", "joint_limit_violations", "collisions", "max_path_deviation_m", "screw_depth_m"):
        assert key in data["metrics"]
    assert set(data["objects"]["screw1"]) == {"position", "quaternion_wxyz"}
    assert data["success"] is True
    traj = np.load(out / "trajectory.npz")
    n = len(traj["time"])
    assert n == data["metrics"]["control_steps"] + 1
    assert traj["q"].shape == (n, 7)
    assert traj["tcp_xyz"].shape == (n, 3)
    assert traj["object_xyz"].shape == (n, 2, 3)
    assert np.all(np.diff(traj["time"]) > 0)
    assert traj["time"][-1] == pytest.approx(report.sim_time_s)
    # the recorded screw depth ends at the reported depth
    assert traj["screw_depth"][-1, 0] == pytest.approx(report.metrics.screw_depth_m["screw1"], abs=1e-9)
    png = (out / "summary.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20_000


def test_the_tcp_path_stays_above_the_table(demo_run) -> None:
    _, out = demo_run
    traj = np.load(out / "trajectory.npz")
    assert traj["tcp_xyz"][:, 2].min() > 0.0
    assert np.isfinite(traj["q"]).all()


def test_same_scene_same_trajectory(demo_run, scene_file, tmp_path) -> None:
    _, out = demo_run
    run_scene(load_scene(scene_file), out_dir=tmp_path)
    a, b = np.load(out / "trajectory.npz"), np.load(tmp_path / "trajectory.npz")
    assert np.array_equal(a["q"], b["q"])
    assert np.array_equal(a["object_xyz"], b["object_xyz"])


def test_drive_turned_the_screw_by_its_pitch(demo_run, scene_file) -> None:
    report, out = demo_run
    traj = np.load(out / "trajectory.npz")
    depth = traj["screw_depth"][:, 0]
    seated = depth[~np.isnan(depth)]
    assert seated[0] == pytest.approx(load_scene(scene_file).execution.insert_depth, abs=5e-4)
    assert np.all(np.diff(seated) >= -1e-6)  # never backs out
    q = traj["object_quat_wxyz"][:, 0, :]
    assert math.isclose(float(np.linalg.norm(q[-1])), 1.0, abs_tol=1e-9)


@pytest.fixture(scope="module")
def physics_run(tmp_path_factory, scene_file):
    out = tmp_path_factory.mktemp("physics")
    report = run_scene(load_scene(scene_file), out_dir=out, options=RunOptions(physics=True))
    return report, out


def test_the_task_succeeds_in_physics_mode(physics_run, scene_file) -> None:
    """DART dynamics: gravity, weld grasps, the screw on a ScrewJoint with friction."""
    report, out = physics_run
    assert report.success and report.error is None
    assert report.plan == EXPECTED_PLAN
    m = report.metrics
    seated = load_scene(scene_file).hole("hole1").seated_depth
    assert abs(m.screw_depth_m["screw1"] - seated) <= 0.5e-3
    assert m.screw_axis_error_deg["screw1"] <= 1.0
    assert m.collisions == 0 and m.joint_limit_violations == 0
    assert m.tool_offset_from_place_m["driver1"] <= 5e-3
    data = json.loads((out / "report.json").read_text())
    assert data["metrics"]["real_time_factor"] > 0.0


def test_a_plan_file_runs_the_same_trajectory(demo_run, scene_file, tmp_path) -> None:
    """The plan file is the seam: executing ``tooluse plan``'s output is the planned run."""
    report, out = demo_run
    plan_file = tmp_path / "demo.plan"
    plan_file.write_text("; written by the test\n" + "\n".join(report.plan) + "\n; cost = 8\n")
    replayed = run_scene(load_scene(scene_file), out_dir=tmp_path / "run",
                         options=RunOptions(plan_file=plan_file))
    assert replayed.success and replayed.plan == report.plan and not replayed.replans
    assert replayed.options["plan_file"] == str(plan_file)
    a, b = np.load(out / "trajectory.npz"), np.load(tmp_path / "run" / "trajectory.npz")
    assert sorted(a.files) == sorted(b.files)
    for key in a.files:
        nan_ok = a[key].dtype.kind == "f"  # screw_depth is NaN while no screw is seated
        assert np.array_equal(a[key], b[key], equal_nan=nan_ok), key
