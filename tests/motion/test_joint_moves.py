"""move_joints: quintic joint-space moves within speed limits."""

from __future__ import annotations

import numpy as np
import pytest

from tests.motion.conftest import StepRecorder
from tests.motion.toy_arm import Q_READY, ToyArm
from tooluse.errors import JointLimitViolation, UnreachablePose
from tooluse.motion import ResolvedRateParams, move_joints, quintic
from tooluse.motion.joint_moves import PLAN_VELOCITY_FRACTION, quintic_duration

PARAMS = ResolvedRateParams()


def test_quintic_time_law() -> None:
    assert quintic(0.0) == (0.0, 0.0)
    assert quintic(1.0) == (1.0, 0.0)
    s, ds = quintic(0.5)
    assert s == pytest.approx(0.5) and ds == pytest.approx(15 / 8)
    taus = np.linspace(0, 1, 101)
    values = [quintic(t)[0] for t in taus]
    assert all(b >= a for a, b in zip(values, values[1:]))
    h = 1e-6
    for t in (0.2, 0.5, 0.7):
        assert quintic(t)[1] == pytest.approx((quintic(t + h)[0] - quintic(t - h)[0]) / (2 * h), rel=1e-6)


def test_go_home_reaches_the_goal_within_speed_limits() -> None:
    arm = ToyArm()
    home = np.zeros(7)
    rec = StepRecorder(Q_READY)
    result = move_joints(arm, Q_READY, home, PARAMS, on_step=rec)
    assert np.max(np.abs(result.q - home)) <= PARAMS.joint_tolerance
    qdots = np.array(rec.qdots)
    assert np.all(np.abs(qdots) <= arm.velocity_limits * (1 + 1e-9))
    # the slowest joint uses (almost) its planned share of its limit
    peak = np.max(np.abs(qdots) / arm.velocity_limits)
    assert PLAN_VELOCITY_FRACTION - 0.05 < peak <= 1.0
    # smooth: starts and ends slowly
    assert np.max(np.abs(qdots[0])) < 0.05 and np.max(np.abs(qdots[-1])) < 0.05
    T = quintic_duration(home - Q_READY, arm.velocity_limits, PARAMS.dt)
    assert T <= result.sim_time_s <= T + 0.5
    assert result.position_error_m < 1e-3 and result.orientation_error_rad < 5e-3
    qs = np.array(rec.qs)
    assert np.all(qs >= arm.lower) and np.all(qs <= arm.upper)


def test_without_on_step_and_zero_move() -> None:
    arm = ToyArm()
    result = move_joints(arm, Q_READY, Q_READY, PARAMS)
    assert result.steps <= 2 and np.allclose(result.q, Q_READY)
    goal = Q_READY + 0.3
    result = move_joints(arm, Q_READY, goal, PARAMS)
    assert np.max(np.abs(result.q - goal)) <= PARAMS.joint_tolerance


def test_goal_out_of_range() -> None:
    goal = np.zeros(7)
    goal[3] = -2.5
    with pytest.raises(JointLimitViolation, match="joint 'arm_4_joint' at -2.5000 rad"):
        move_joints(ToyArm(), Q_READY, goal, PARAMS)


def test_a_stuck_simulator_raises_unreachable() -> None:
    arm = ToyArm()
    with pytest.raises(UnreachablePose, match=r"frame 'lwa4d_flange'.*joint-space move not finished"):
        move_joints(arm, Q_READY, np.zeros(7), PARAMS, on_step=lambda qdot, dt: Q_READY)


def test_stop_when() -> None:
    arm = ToyArm()
    result = move_joints(arm, Q_READY, np.zeros(7), PARAMS, stop_when=lambda q: q[3] < 0.6)
    assert result.stopped_early and 0.55 < result.q[3] < 0.6


def test_a_reference_model_takes_every_query_away_from_the_measured_joints() -> None:
    """With ``reference``, the executing model is asked only at the joints the steps measured."""

    class Asked(ToyArm):
        def __init__(self) -> None:
            super().__init__()
            self.asked: list[np.ndarray] = []

        def forward(self, q):  # type: ignore[no-untyped-def]
            self.asked.append(np.array(q, dtype=float))
            return super().forward(q)

    goal = Q_READY + 0.3
    plain = move_joints(ToyArm(), Q_READY, goal, PARAMS, on_step=StepRecorder(Q_READY))
    arm, copy, rec = Asked(), ToyArm(), StepRecorder(Q_READY)
    result = move_joints(arm, Q_READY, goal, PARAMS, on_step=rec, reference=copy)
    np.testing.assert_array_equal(result.q, plain.q)
    assert result.steps == plain.steps
    assert result.max_path_deviation_m == plain.max_path_deviation_m
    measured = [Q_READY, *rec.qs]
    assert len(arm.asked) >= result.steps
    for q in arm.asked:
        assert any(np.array_equal(q, m) for m in measured)


def test_follow_joint_reference_with_the_quintic_is_move_joints() -> None:
    """move_joints is the joint follower on the quintic reference, step for step."""
    from tooluse.motion import follow_joint_reference

    arm = ToyArm()
    goal = Q_READY + np.array([0.4, -0.3, 0.2, -0.5, 0.1, 0.3, -0.2])
    duration = quintic_duration(goal - Q_READY, arm.velocity_limits, PARAMS.dt)

    class Quintic:
        def __init__(self) -> None:
            self.duration = duration

        def sample(self, t: float) -> tuple[np.ndarray, np.ndarray]:
            s, ds = quintic(t / duration)
            return Q_READY + s * (goal - Q_READY), (ds / duration) * (goal - Q_READY)

    rec_a, rec_b = StepRecorder(Q_READY), StepRecorder(Q_READY)
    a = move_joints(arm, Q_READY, goal, PARAMS, on_step=rec_a)
    b = follow_joint_reference(arm, Q_READY, Quintic(), PARAMS, on_step=rec_b)
    np.testing.assert_array_equal(np.array(rec_a.qdots), np.array(rec_b.qdots))
    assert a.steps == b.steps and a.max_path_deviation_m == b.max_path_deviation_m


def test_follow_joint_reference_tracks_a_timed_polyline_within_limits() -> None:
    """A planned transit's piecewise-straight path is followed at its corners, within the limits."""
    from tooluse.motion import follow_joint_reference
    from tooluse.transit import time_parametrize

    arm = ToyArm()
    corner = Q_READY + np.array([0.5, 0.0, 0.0, -0.4, 0.0, 0.0, 0.0])
    goal = corner + np.array([0.0, -0.3, 0.3, 0.0, 0.2, 0.0, 0.0])
    timed = time_parametrize([Q_READY, corner, goal], arm.velocity_limits, 4.0, fraction=0.9)
    rec = StepRecorder(Q_READY)
    result = follow_joint_reference(arm, Q_READY, timed, PARAMS, on_step=rec)
    assert np.max(np.abs(result.q - goal)) <= PARAMS.joint_tolerance
    qdots, qs = np.array(rec.qdots), np.array(rec.qs)
    assert np.all(np.abs(qdots) <= arm.velocity_limits * (1 + 1e-9))
    # the arm passes the corner (the reference stops there), and stays near the reference
    assert np.min(np.abs(qs - corner).max(axis=1)) < 1e-3
    for k in range(0, len(qs), 10):
        q_ref, _ = timed.sample((k + 1) * PARAMS.dt)
        assert np.abs(qs[k] - q_ref).max() < 0.02
    assert timed.duration <= result.sim_time_s <= timed.duration + 0.5
    # joint accelerations stay near the time law's (4 rad/s² · 0.9), not the step changes of a jump
    acc = np.abs(np.diff(qdots, axis=0)) / PARAMS.dt
    assert np.percentile(acc, 99) < 6.0
