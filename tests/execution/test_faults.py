"""Faults injected on purpose: the task completes when it physically can, and fails
with its cause when it cannot. Every run is a real DART execution of the demo task."""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers import DEMO_SCENE
from tooluse.errors import ExecutionError, InputError
from tooluse.execution import Fault, RunOptions, parse_fault, run_scene
from tooluse.scene import load_scene


@pytest.fixture(scope="module")
def scene():
    return load_scene(DEMO_SCENE)


def run(scene, *specs: str, max_replans: int = 3, seed: int | None = None, out=None):
    options = RunOptions(max_replans=max_replans, faults=tuple(parse_fault(s, scene) for s in specs), seed=seed)
    return run_scene(scene, out_dir=out, options=options)


def failing_run(scene, *specs: str, **kw):
    with pytest.raises(ExecutionError) as info:
        run(scene, *specs, **kw)
    return info.value, info.value.report


def assert_done(report) -> None:
    assert report.success
    assert {"(screwed screw1 hole1)", "(at driver1 rack1)", "(handempty)"} <= set(report.final_facts)


# ------------------------------------------------------------------ parsing
@pytest.mark.parametrize(
    "spec, expected",
    [
        ("displace@1:screw1:0.01,0,0", Fault("displace", 1, "screw1", (0.01, 0.0, 0.0))),
        ("displace@2:driver1:random", Fault("displace", 2, "driver1", None)),
        ("drop@3", Fault("drop", 3)),
        ("move-block@4:block1:0,0.02,0", Fault("move-block", 4, "block1", (0.0, 0.02, 0.0))),
        ("slip@5:0.004", Fault("slip", 5, distance=0.004)),
        ("block@6:rack1", Fault("block", 6, "rack1")),
    ],
)
def test_fault_specs_parse(scene, spec, expected) -> None:
    assert parse_fault(spec, scene) == expected


@pytest.mark.parametrize(
    "spec, needle",
    [
        ("shake@1", "unknown fault kind 'shake'; valid choices: block, displace, drop, move-block, slip"),
        ("drop", "KIND@N"),
        ("drop@0", "KIND@N"),
        ("displace@1:screw7:0,0,0", "unknown object 'screw7'; valid choices: driver1, screw1"),
        ("displace@1:screw1:0,0", "three finite numbers"),
        ("displace@1:screw1:a,b,c", "DX,DY,DZ"),
        ("move-block@1:block9:0,0,0", "unknown block 'block9'"),
        ("slip@1:0.5", "at most 0.1 m"),
        ("block@1:garage", "unknown place 'garage'"),
        ("drop@1:screw1", "takes 0 argument"),
    ],
)
def test_bad_fault_specs_are_input_errors(scene, spec, needle) -> None:
    with pytest.raises(InputError, match="--fault") as info:
        parse_fault(spec, scene)
    assert needle in str(info.value)
    assert info.value.exit_code == 2


# ------------------------------------------------------------------ recoverable
def test_displaced_screw_is_picked_from_where_it_lies(scene) -> None:
    report = run(scene, "displace@1:screw1:0.0,-0.08,0")
    assert_done(report)
    assert report.faults[0]["kind"] == "displace"
    (replan,) = report.replans
    assert replan["at_step"] == 0
    assert "(at screw1 tray1)" in replan["reason"]
    assert replan["facts_missing"] == ["(at screw1 tray1)", "(clear table)"]  # it lies on the table
    assert "(at screw1 table)" in replan["facts_unexpected"]
    assert replan["plan"][0] == "(pick screw1 table)"


def test_dropped_screw_is_picked_up_again(scene) -> None:
    report = run(scene, "drop@2")
    assert_done(report)
    assert report.replans[0]["plan"][:2] == ["(pick screw1 tray1)", "(insert screw1 hole1)"]
    assert report.steps[1].action == "(pick screw1 tray1)"


def test_dropped_driver_while_engaged_is_taken_again(scene) -> None:
    report = run(scene, "drop@6")
    assert_done(report)
    assert "(holding driver1)" in report.replans[0]["facts_missing"]


def test_moved_block_gets_the_screw_inserted_again(scene) -> None:
    report = run(scene, "move-block@3:block1:0.02,0.01,0")
    assert_done(report)
    assert "(aligned screw1 hole1)" in report.replans[0]["facts_missing"]
    assert report.metrics.screw_depth_m["screw1"] == pytest.approx(0.016, abs=5e-4)
    # the screw is in the block where the block now is
    assert report.objects["screw1"]["position"][0] == pytest.approx(0.47, abs=1e-3)


def test_slipped_grasp_is_measured_and_compensated(scene) -> None:
    report = run(scene, "slip@2:0.006")
    assert_done(report)
    assert report.replans == []  # the executor re-measures the grasp before each action
    assert report.metrics.screw_axis_error_deg["screw1"] < 1.0


def test_blocked_spot_that_nobody_needs_changes_nothing(scene) -> None:
    report = run(scene, "block@2:spot1")
    assert_done(report)
    assert "blocked" in report.faults[0]["effect"]
    assert "(clear spot1)" not in report.final_facts


# ------------------------------------------------------------------ unrecoverable
def test_screw_knocked_off_the_table_fails_with_its_cause(scene) -> None:
    error, report = failing_run(scene, "displace@1:screw1:0.8,0,0")
    assert not report.success
    assert "cannot recover" in report.error and "(screwed screw1 hole1) is unreachable" in report.error
    assert report.objects["screw1"]["position"][2] < -0.5  # on the floor
    assert error.exit_code == 1


def test_blocked_rack_fails_naming_the_rack(scene) -> None:
    error, report = failing_run(scene, "block@6:rack1")
    assert "(clear rack1)" in report.error
    assert "(at driver1 rack1)" in report.error
    assert report.steps[-1].ok  # what was done before is reported


def test_without_replanning_the_first_mismatch_stops_the_run(scene) -> None:
    error, report = failing_run(scene, "drop@2", max_replans=0)
    assert "gave up after 0 replan(s)" in str(error)
    assert "(insert screw1 hole1)" in str(error) and "(holding screw1)" in str(error)


def test_replans_are_bounded(scene) -> None:
    error, report = failing_run(scene, "drop@2", "drop@3", max_replans=1)
    assert len(report.replans) == 1
    assert "gave up after 1 replan(s)" in report.error


def test_a_block_moved_out_of_reach_is_learnt_once_and_never_retried(scene) -> None:
    error, report = failing_run(scene, "move-block@3:block1:0.8,0,0", max_replans=2)
    # the insert that cannot reach the block is found on the fork and excluded: not tried again
    assert [k["action"] for k in report.knowledge] == ["(insert screw1 hole1)"]
    assert report.knowledge[0]["phase"] == "refinement" and report.knowledge[0]["kind"] == "excluded"
    assert [s.action for s in report.steps] == ["(pick screw1 tray1)", "(insert screw1 hole1)"]
    assert "cannot recover" in report.error and "(insert screw1 hole1) excluded" in report.error
    assert error.exit_code == 1


# ------------------------------------------------------------------ reproducible
def test_random_faults_are_reproducible_from_the_seed(scene, tmp_path) -> None:
    a = run(scene, "displace@1:screw1:random", seed=5, out=tmp_path / "a")
    b = run(scene, "displace@1:screw1:random", seed=5, out=tmp_path / "b")
    c = run(scene, "displace@1:screw1:random", seed=6)
    assert a.faults[0]["offset"] == b.faults[0]["offset"] != c.faults[0]["offset"]
    qa, qb = np.load(tmp_path / "a" / "trajectory.npz")["q"], np.load(tmp_path / "b" / "trajectory.npz")["q"]
    assert np.array_equal(qa, qb)
    assert a.seed == 5


@pytest.mark.parametrize("spec", ["displace@1:screw1:0.0,-0.08,0", "drop@2", "drop@6",
                                  "move-block@3:block1:0.02,0.01,0", "slip@2:0.006"])
def test_recorded_object_poses_are_the_dart_poses_through_faults(scene, spec, monkeypatch) -> None:
    """The world reads a still object's pose (and a screw's depth) once per change: faults
    must make it read again."""
    from tooluse.sim.world import SimWorld

    real = SimWorld.object_poses
    checked = [0]

    def checking(self, names):  # type: ignore[no-untyped-def]
        poses = real(self, names)
        for name, T in zip(names, poses):
            # the held pose is the hand's times the grasp: DART's FreeJoint returns it to ~1e-12
            np.testing.assert_allclose(T, self.T_world(name), rtol=0, atol=1e-9, err_msg=name)
        checked[0] += 1
        return poses

    real_depths = SimWorld.screw_depths
    depths_checked = [0]

    def checking_depths(self, names):  # type: ignore[no-untyped-def]
        depths = real_depths(self, names)
        fresh = [self.screws.depth(n) if n in self.seated_in else np.nan for n in names]
        np.testing.assert_array_equal(depths, fresh)
        depths_checked[0] += 1
        return depths

    monkeypatch.setattr(SimWorld, "object_poses", checking)
    monkeypatch.setattr(SimWorld, "screw_depths", checking_depths)
    assert_done(run(scene, spec))
    assert checked[0] > 1000  # every control step was recorded and compared
    assert depths_checked[0] > 1000  # and every step with a seated screw
