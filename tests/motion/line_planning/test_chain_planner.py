"""plan_path / follow_planned on the numpy LWA-4D: a chain inside the ranges, on the line."""

from __future__ import annotations

import numpy as np
import pytest

from tests.motion.conftest import StepRecorder
from tests.motion.toy_arm import Q_READY, ToyArm
from tooluse.errors import UnreachablePose
from tooluse.geometry import orientation_error, position_error
from tooluse.motion import LinePath, MotionInputError, ResolvedRateParams, follow_path
from tools.line_deviation import line_deviation
from tooluse.motion.line_planning.chain_planner import RedundancyParams, follow_planned, plan_path

PARAMS = ResolvedRateParams(dt=0.01, linear_speed=0.25, angular_speed=1.0, max_time_factor=20.0)
#: The demo's home pose (the reach benchmark's LWA-4D start).
HOME = np.radians([0.0, 15.0, 0.0, 95.0, 0.0, 70.0, 0.0])
#: A target configuration whose straight line from HOME the plain follower cannot
#: follow (a joint range blocks it) but a start self-motion makes possible.
Q_HARD = np.array([-1.913, -1.213, 2.239, -1.612, -1.269, -0.03, 2.055])
#: A target whose line passes within 0.16 m of the shoulder: its waypoints have no IK.
Q_THROUGH_SHOULDER = np.array([0.812, -0.856, 1.509, 0.96, -1.756, 1.366, 0.927])


def test_planned_chain_is_on_the_path_inside_the_ranges_and_within_speed() -> None:
    arm = ToyArm()
    rp = RedundancyParams()
    path = LinePath(arm.forward(HOME), arm.forward(Q_HARD), 0.25, 1.0)
    planned = plan_path(arm, HOME, path, rp)
    ref, timed = planned.posture, planned.path
    assert ref.times == timed.times and timed.duration >= path.duration
    np.testing.assert_allclose(ref.qs[0], HOME, atol=1e-4)
    for t, q in zip(ref.times, ref.qs):
        T = timed.pose(t)
        assert position_error(arm.forward(q), T) < 1e-4 and orientation_error(arm.forward(q), T) < 1e-3
    inner = ref.qs[1:]
    assert np.all(inner >= arm.lower + rp.limit_margin - 1e-12)
    assert np.all(inner <= arm.upper - rp.limit_margin + 1e-12)
    speeds = np.abs(np.diff(ref.qs, axis=0)) / np.diff(ref.times)[:, None]
    assert np.all(speeds <= rp.speed_fraction * arm.velocity_limits * (1 + 1e-9))
    assert np.abs(np.diff(ref.qs, axis=0)).max() <= rp.max_joint_step + 1e-9
    np.testing.assert_allclose(timed.pose(timed.duration), path.T_goal, atol=1e-12)


def test_a_line_the_plain_follower_cannot_follow_is_followed_with_a_start_self_motion() -> None:
    arm = ToyArm()
    T0, T_goal = arm.forward(HOME), arm.forward(Q_HARD)
    path = LinePath(T0, T_goal, PARAMS.linear_speed, PARAMS.angular_speed)
    with pytest.raises(UnreachablePose, match="blocked by joint"):
        follow_path(arm, HOME, path, PARAMS)

    rec = StepRecorder(HOME)
    result, planned = follow_planned(arm, HOME, path, PARAMS, on_step=rec)
    assert planned.start_self_motion_rad > 0.5  # the posture had to change before moving
    assert position_error(arm.forward(result.q), T_goal) <= PARAMS.position_tolerance
    assert orientation_error(arm.forward(result.q), T_goal) <= PARAMS.orientation_tolerance
    qs = np.array(rec.qs)
    assert np.all(qs >= arm.lower) and np.all(qs <= arm.upper)
    assert np.all(np.abs(np.array(rec.qdots)) <= arm.velocity_limits * (1 + 1e-9))
    # on the line at every step: within 1 mm of the segment and 0.01 rad of the geodesic
    dev = line_deviation(T0, T_goal, np.array([arm.forward(q) for q in qs]))
    assert dev.position_m.max() < 1e-3 and dev.orientation_rad.max() < 1e-2
    # during the start self-motion the frame stays at the start pose
    hold = planned.path.times[int(np.argmax(np.array(planned.path.phases) > 0.0)) - 1]
    still = qs[: int(hold / PARAMS.dt)]
    assert len(still) > 10
    assert max(position_error(arm.forward(q), T0) for q in still) < 1e-3


#: Targets (the reach benchmark's first seed-1 draws, rounded) for lines from the singular
#: mid-range pose q = 0, the arm stretched straight up.
Q_FROM_SINGULAR = [
    [0.074, 1.91, -2.222, 1.938, -1.175, -0.317, 1.927],
    [-0.567, 0.21, -2.95, 1.095, 0.238, -0.705, 1.696],
    [-1.229, -0.197, -2.285, -0.419, -1.851, -0.984, 1.472],
    [-1.371, -0.063, 3.001, 1.994, 1.403, 0.171, -1.312],
]


@pytest.mark.parametrize("q_target", Q_FROM_SINGULAR)
def test_a_planned_line_from_a_singular_start_stays_on_the_line(q_target: list[float]) -> None:
    """Damping near the singularity would take the frame 1.7-15 mm off these lines (it did
    with damping below a smallest singular value of 0.01); the planned chain needs none."""
    arm = ToyArm()
    q0 = np.zeros(arm.n_dofs)
    assert np.linalg.svd(arm.jacobian(q0), compute_uv=False).min() < 1e-9  # singular
    T0, T_goal = arm.forward(q0), arm.forward(np.array(q_target))
    path = LinePath(T0, T_goal, PARAMS.linear_speed, PARAMS.angular_speed)
    rec = StepRecorder(q0)
    result, _ = follow_planned(arm, q0, path, PARAMS, on_step=rec)
    assert position_error(arm.forward(result.q), T_goal) <= PARAMS.position_tolerance
    dev = line_deviation(T0, T_goal, np.array([arm.forward(q) for q in rec.qs]))
    assert dev.position_m.max() < 1e-3 and dev.orientation_rad.max() < 1e-2


def test_without_start_self_motion_the_same_line_has_no_chain() -> None:
    arm = ToyArm()
    path = LinePath(arm.forward(HOME), arm.forward(Q_HARD), 0.25, 1.0)
    with pytest.raises(UnreachablePose, match=r"no configuration within the joint ranges.*planned up to \d+% of the path"):
        plan_path(arm, HOME, path, RedundancyParams(start_self_motion=False))


def test_a_line_through_the_unreachable_core_raises_with_the_fraction_planned() -> None:
    arm = ToyArm()
    path = LinePath(arm.forward(HOME), arm.forward(Q_THROUGH_SHOULDER), 0.25, 1.0)
    with pytest.raises(UnreachablePose, match=r"frame 'lwa4d_flange'.*planned up to \d+% of the path") as info:
        plan_path(arm, HOME, path)
    assert info.value.residual == pytest.approx(position_error(arm.forward(HOME), path.T_goal))


def test_zero_length_path_plans_a_trivial_chain() -> None:
    arm = ToyArm()
    T = arm.forward(Q_READY)
    planned = plan_path(arm, Q_READY, LinePath(T, T, 0.1, 0.6), RedundancyParams(start_self_motion=False))
    np.testing.assert_allclose(planned.posture.qs, np.array([Q_READY, Q_READY]), atol=1e-4)
    result = follow_path(arm, Q_READY, planned.path, PARAMS, posture=planned.posture)
    assert result.position_error_m <= PARAMS.position_tolerance


def test_posture_reference_needs_saturation_and_no_goal_posture() -> None:
    arm = ToyArm()
    path = LinePath(arm.forward(Q_READY), arm.forward(Q_READY), 0.1, 0.6)
    planned = plan_path(arm, Q_READY, path)
    with pytest.raises(MotionInputError, match="posture reference needs saturate_limits=True"):
        follow_path(arm, Q_READY, planned.path, ResolvedRateParams(saturate_limits=False),
                    posture=planned.posture)
    with pytest.raises(MotionInputError, match="q_goal given: True"):
        follow_path(arm, Q_READY, planned.path, PARAMS, q_goal=Q_READY, posture=planned.posture)


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("position_step", 0.0, "position_step: expected a positive number, got 0.0"),
        ("beam_width", 0, "beam_width: expected an int >= 1, got 0"),
        ("branches", 1.5, "branches: expected an int >= 0, got 1.5"),
        ("limit_margin", -0.1, "limit_margin: expected a non-negative number, got -0.1"),
        ("speed_fraction", 1.5, r"speed_fraction: expected a number in \(0, 1\], got 1.5"),
    ],
)
def test_params_are_validated(field: str, value: float, message: str) -> None:
    with pytest.raises(MotionInputError, match=message):
        RedundancyParams(**{field: value})
