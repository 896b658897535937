"""follow_path on the numpy LWA-4D: convergence, tracking, limits, failures."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest

from tests.motion.conftest import StepRecorder
from tests.motion.toy_arm import Q_READY, ToyArm
from tooluse.errors import CollisionError, JointLimitViolation, UnreachablePose
from tooluse.geometry import make_transform, pose_error, rotation_about_axis, so3_log
from tooluse.motion import LinePath, MotionInputError, ResolvedRateParams, ScrewPath, follow_path

PARAMS = ResolvedRateParams()


def goal_from(T0: np.ndarray, dp: list[float], axis: list[float], angle: float) -> np.ndarray:
    T = T0.copy()
    T[:3, 3] += dp
    T[:3, :3] = rotation_about_axis(axis, angle) @ T0[:3, :3]
    return T


def distance_to_segment(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    ab = b - a
    s = float(np.clip((p - a) @ ab / (ab @ ab), 0.0, 1.0))
    return float(np.linalg.norm(p - (a + s * ab)))


GOALS = [
    ([0.05, -0.08, 0.06], [0, 1, 0], 0.3),
    ([-0.10, 0.05, 0.0], [1, 0, 0], -0.2),
    ([0.0, 0.12, -0.05], [0, 0, 1], 0.5),
    ([0.02, 0.02, 0.02], [1, 1, 0], 0.0),
]


@pytest.mark.parametrize(("dp", "axis", "angle"), GOALS)
def test_line_converges_tracks_and_respects_limits(dp: list[float], axis: list[float], angle: float) -> None:
    arm = ToyArm()
    T0 = arm.forward(Q_READY)
    T_goal = goal_from(T0, dp, axis, angle)
    path = LinePath(T0, T_goal, PARAMS.linear_speed, PARAMS.angular_speed)
    rec = StepRecorder(Q_READY)
    result = follow_path(arm, Q_READY, path, PARAMS, on_step=rec)

    # converged, and the result reports the real residuals
    assert not result.stopped_early and result.blocked_joint is None
    T_final = arm.forward(result.q)
    e = pose_error(T_final, T_goal)
    assert np.linalg.norm(e[:3]) <= PARAMS.position_tolerance
    assert np.linalg.norm(e[3:]) <= PARAMS.orientation_tolerance
    assert result.position_error_m == pytest.approx(np.linalg.norm(e[:3]), abs=1e-12)
    assert result.orientation_error_rad == pytest.approx(np.linalg.norm(e[3:]), abs=1e-12)
    assert result.steps == len(rec.qdots)
    assert result.sim_time_s == pytest.approx(result.steps * PARAMS.dt)
    np.testing.assert_array_equal(result.q, rec.q)

    # tracked the straight line
    assert result.max_path_deviation_m < 2e-3
    p0, p1 = T0[:3, 3], T_goal[:3, 3]
    cross_track = max(distance_to_segment(arm.forward(q)[:3, 3], p0, p1) for q in rec.qs)
    assert cross_track < 2e-3

    # never beyond a joint range or a speed limit, at any recorded step
    qs, qdots = np.array(rec.qs), np.array(rec.qdots)
    assert np.all(qs >= arm.lower) and np.all(qs <= arm.upper)
    assert np.all(np.abs(qdots) <= arm.velocity_limits * (1 + 1e-9))


def test_kinematic_integration_without_on_step_gives_the_same_motion() -> None:
    arm = ToyArm()
    T0 = arm.forward(Q_READY)
    path = LinePath(T0, goal_from(T0, *GOALS[0]), 0.1, 0.6)
    a = follow_path(arm, Q_READY, path, PARAMS)
    b = follow_path(arm, Q_READY, path, PARAMS, on_step=StepRecorder(Q_READY))
    assert a.steps == b.steps
    np.testing.assert_allclose(a.q, b.q, atol=1e-12)


def test_too_fast_path_is_slowed_down_not_left_behind() -> None:
    arm = ToyArm()
    T0 = arm.forward(Q_READY)
    T_goal = goal_from(T0, [0.0, 0.15, -0.05], [0, 0, 1], 0.0)
    path = LinePath(T0, T_goal, linear_speed=0.5, angular_speed=2.0)  # joints cannot do this
    rec = StepRecorder(Q_READY)
    result = follow_path(arm, Q_READY, path, PARAMS, on_step=rec)
    assert result.sim_time_s > 1.5 * path.duration  # the reference waited for the arm
    assert result.max_path_deviation_m < 2e-3
    assert np.all(np.abs(np.array(rec.qdots)) <= arm.velocity_limits * (1 + 1e-9))
    assert np.isclose(np.max(np.abs(np.array(rec.qdots)) / arm.velocity_limits), 1.0)


def test_out_of_reach_raises_quickly_with_frame_and_residual() -> None:
    arm = ToyArm()
    T0 = arm.forward(Q_READY)
    T_goal = T0.copy()
    T_goal[:3, 3] = [1.2, 0.3, 0.5]  # 1.3 m from the shoulder; the arm reaches ~0.73 m
    path = LinePath(T0, T_goal, 0.1, 0.6)
    start = time.perf_counter()
    with pytest.raises(UnreachablePose, match=r"unreachable pose for frame 'lwa4d_flange': residual 0\.\d+ > tolerance 0\.0005") as info:
        follow_path(arm, Q_READY, path, PARAMS)
    assert time.perf_counter() - start < 10.0
    err = info.value
    assert err.frame == "lwa4d_flange" and err.tolerance == PARAMS.position_tolerance
    reach = np.linalg.norm(T_goal[:3, 3] - [0, 0, 0.240]) - (0.328 + 0.323 + 0.0824)
    assert err.residual >= reach - 1e-3  # it is at least as far as geometry says
    # the budget is bounded: path steps plus the settle budget, never more
    bound = math.ceil(PARAMS.max_time_factor * path.duration / PARAMS.dt) + PARAMS.max_settle_steps
    assert arm.jacobian_calls <= bound


def screw_setup(q7: float) -> tuple[ToyArm, np.ndarray, np.ndarray]:
    tool = make_transform(p=[0.0, 0.0, 0.12])  # a screwdriver: the tip 12 cm beyond the flange
    arm = ToyArm(T_flange_frame=tool, frame_name="driver_tip")
    q0 = Q_READY.copy()
    q0[6] = q7
    return arm, q0, arm.forward(q0)


@pytest.mark.parametrize(("angle", "pitch"), [(4.0, 0.01), (2.0, 0.0125), (-1.5, 0.007)])
def test_screw_path_turns_by_the_angle_and_advances_by_pitch_times_turns(angle: float, pitch: float) -> None:
    arm, q0, T0 = screw_setup(2.5 if angle > 0 else -0.5)
    axis = -T0[:3, 2]  # drive along the tool shaft, away from the hand
    path = ScrewPath(T0, T0[:3, 3], axis, angle, pitch, PARAMS.angular_speed)
    rec = StepRecorder(q0)
    result = follow_path(arm, q0, path, PARAMS, on_step=rec)
    frames = [arm.forward(q) for q in rec.qs]
    # accumulated rotation about the axis (works beyond half a turn)
    turned = sum(float(so3_log(b[:3, :3] @ a[:3, :3].T) @ axis) for a, b in zip(frames, frames[1:]))
    assert turned == pytest.approx(angle, abs=2 * PARAMS.orientation_tolerance)
    advance = float((frames[-1][:3, 3] - T0[:3, 3]) @ axis)
    assert advance == pytest.approx(pitch * angle / (2 * math.pi), abs=PARAMS.position_tolerance)
    # the tip stays on the axis and the frame's own axis stays aligned with it
    for T in frames:
        off = T[:3, 3] - T0[:3, 3]
        assert np.linalg.norm(off - (off @ axis) * axis) < 1e-3
        assert float(-T[:3, 2] @ axis) > math.cos(2e-3)
    assert result.max_path_deviation_m < 1e-3 and not result.stopped_early
    qs = np.array(rec.qs)
    assert np.all(qs >= arm.lower) and np.all(qs <= arm.upper)


@pytest.mark.parametrize("saturate", [True, False])
def test_screw_blocked_by_the_wrist_names_the_joint_and_stays_in_range(saturate: bool) -> None:
    # saturating the wrist would leave the other joints too ill-conditioned to turn the tool
    plain = ResolvedRateParams(saturate_limits=saturate)
    arm, q0, T0 = screw_setup(2.8)  # joint 7 near its +2.94 limit
    path = ScrewPath(T0, T0[:3, 3], -T0[:3, 2], -3.0, 0.01, plain.angular_speed)  # turns joint 7 up
    rec = StepRecorder(q0)
    with pytest.raises(UnreachablePose, match=r"frame 'driver_tip'.*blocked by joint 'arm_7_joint' at its range limit"):
        follow_path(arm, q0, path, plain, on_step=rec)
    qs = np.array(rec.qs)
    assert np.all(qs >= arm.lower) and np.all(qs <= arm.upper)
    assert qs[:, 6].max() == pytest.approx(arm.upper[6])
    assert len(rec.qdots) < 2 * PARAMS.max_settle_steps + path.duration / PARAMS.dt


def test_stop_when_stops_early() -> None:
    arm = ToyArm()
    T0 = arm.forward(Q_READY)
    T_goal = goal_from(T0, [0.0, 0.0, 0.10], [1, 0, 0], 0.0)
    path = LinePath(T0, T_goal, 0.1, 0.6)

    def moved_3cm(q: np.ndarray) -> bool:
        return bool(arm.forward(q)[2, 3] - T0[2, 3] > 0.03)

    result = follow_path(arm, Q_READY, path, PARAMS, stop_when=moved_3cm)
    assert result.stopped_early
    z = arm.forward(result.q)[2, 3] - T0[2, 3]
    assert 0.03 < z < 0.03 + 0.1 * PARAMS.dt * 1.01
    assert result.steps < path.duration / PARAMS.dt
    assert result.position_error_m == pytest.approx(0.10 - z, abs=1e-4)  # vs the path end


def test_on_step_errors_propagate() -> None:
    arm = ToyArm()
    T0 = arm.forward(Q_READY)
    path = LinePath(T0, goal_from(T0, *GOALS[0]), 0.1, 0.6)
    calls = []

    def collide(qdot: np.ndarray, dt: float) -> np.ndarray:
        calls.append(1)
        if len(calls) == 5:
            raise CollisionError("arm_link_4", "table", 0.002)
        return Q_READY

    with pytest.raises(CollisionError, match="'arm_link_4' and 'table'"):
        follow_path(arm, Q_READY, path, PARAMS, on_step=collide)
    with pytest.raises(MotionInputError, match=r"on_step: expected it to return joint positions with shape \(7,\)"):
        follow_path(arm, Q_READY, path, PARAMS, on_step=lambda qdot, dt: np.zeros(3))


def test_start_out_of_range_raises_joint_limit_violation() -> None:
    arm = ToyArm()
    q0 = Q_READY.copy()
    q0[1] = 2.5
    path = LinePath(np.eye(4), np.eye(4), 0.1, 0.6)
    with pytest.raises(JointLimitViolation, match="joint 'arm_2_joint' at 2.5000 rad"):
        follow_path(arm, q0, path, PARAMS)


def test_starting_off_the_path_converges_to_it() -> None:
    arm = ToyArm()
    T0 = arm.forward(Q_READY)
    start = T0.copy()
    start[:3, 3] += [0.0, 0.0, 0.01]  # the path starts 1 cm above the frame
    path = LinePath(start, goal_from(start, [0.05, 0, 0], [0, 0, 1], 0.0), 0.1, 0.6)
    result = follow_path(arm, Q_READY, path, PARAMS)
    assert result.position_error_m <= PARAMS.position_tolerance
    assert 0.0095 < result.max_path_deviation_m < 0.0105


def test_track_runs_a_custom_tracker_as_docs_control_loop_shows() -> None:
    from tooluse.motion.controller import step_constants
    from tooluse.motion.follow import SaturatingSolver, track
    from tooluse.motion.limits import check_joint_positions
    from tooluse.motion.trackers import PathTracker

    class HoldJoint(PathTracker):
        def __init__(self, path, c, q0):  # type: ignore[no-untyped-def]
            super().__init__(path, c.dt)
            self._q0 = q0.copy()

        def nullspace(self, tau, q):  # type: ignore[no-untyped-def]
            h = 0.0 * q
            h[0] = 2.0 * (self._q0[0] - q[0])
            return h

    arm = ToyArm()
    T0 = arm.forward(Q_READY)
    path = LinePath(T0, goal_from(T0, [0.05, -0.08, 0.06], [0, 1, 0], 0.3), 0.1, 0.6)
    c = step_constants(arm, PARAMS)
    q = check_joint_positions(Q_READY, c.lower, c.upper, arm.joint_names)
    held = track(arm, q, HoldJoint(path, c, q), SaturatingSolver(arm.jacobian, c), c, PARAMS)
    free = follow_path(arm, Q_READY, path, PARAMS)
    assert held.position_error_m <= PARAMS.position_tolerance
    # the null space kept joint 0 nearer its start than the default centering did
    assert abs(held.q[0] - Q_READY[0]) < abs(free.q[0] - Q_READY[0])
