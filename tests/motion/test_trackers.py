"""The reference trackers: error, feed-forward and null-space term of each null-space mode."""

from __future__ import annotations

import numpy as np
import pytest

from tests.motion.toy_arm import Q_READY, ToyArm
from tooluse.geometry import pose_error, rotation_about_axis
from tooluse.motion import LinePath, ResolvedRateParams
from tooluse.motion.controller import centering, step_constants
from tooluse.motion.line_planning import JointReference
from tooluse.motion.limits import limit_proximity_weights
from tooluse.motion.trackers import CenteringTracker, GoalTracker, PathTracker, PostureTracker

ARM = ToyArm()
C = step_constants(ARM, ResolvedRateParams())
T0 = ARM.forward(Q_READY)
T1 = T0.copy()
T1[:3, 3] += [0.05, -0.03, 0.04]
T1[:3, :3] = rotation_about_axis([0, 0, 1], 0.3) @ T0[:3, :3]
PATH = LinePath(T0, T1, 0.1, 0.6)
Q = Q_READY + 0.1


def test_error_is_the_pose_error_to_the_reference_and_to_the_end() -> None:
    tracker = CenteringTracker(PATH, C, barrier=False)
    T_cur = ARM.forward(Q)
    for tau in (0.0, 0.3 * PATH.duration, PATH.duration):
        np.testing.assert_allclose(tracker.error(T_cur, tau), pose_error(T_cur, PATH.pose(tau)), atol=1e-12)
    np.testing.assert_allclose(tracker.end_error(T_cur), pose_error(T_cur, T1), atol=1e-12)
    np.testing.assert_array_equal(tracker.T_end, PATH.pose(PATH.duration))


def test_feedforward_is_the_twist_shortened_on_the_last_interval() -> None:
    tracker = CenteringTracker(PATH, C, barrier=False)
    np.testing.assert_array_equal(tracker.feedforward(0.0, PATH.duration), PATH.twist(0.0))
    tau = PATH.duration - 0.4 * C.dt
    np.testing.assert_allclose(tracker.feedforward(tau, 0.4 * C.dt), 0.4 * PATH.twist(tau), rtol=1e-15)


def test_centering_pulls_to_mid_range_with_or_without_the_barrier() -> None:
    np.testing.assert_array_equal(CenteringTracker(PATH, C, False).nullspace(0.0, Q), centering(Q, C))
    barrier = CenteringTracker(PATH, C, True).nullspace(0.0, Q)
    expected = centering(Q, C) * limit_proximity_weights(Q, C.lower, C.upper)
    np.testing.assert_allclose(barrier, expected, rtol=1e-12)


def test_goal_tracker_pulls_along_the_joint_line_to_the_goal() -> None:
    q_goal = Q_READY - 0.2
    tracker = GoalTracker(PATH, C, False, Q_READY, q_goal)
    assert np.allclose(tracker.nullspace(0.0, Q_READY), 0.0)  # at the start of its line
    np.testing.assert_allclose(tracker.nullspace(PATH.duration, Q), C.gain_weights * (q_goal - Q), atol=1e-15)
    half = Q_READY - 0.1
    np.testing.assert_allclose(tracker.nullspace(0.5 * PATH.duration, half), 0.0, atol=1e-15)


def test_posture_tracker_follows_the_joint_reference() -> None:
    ref = JointReference((0.0, PATH.duration), np.array([Q_READY, Q_READY + 0.3]), gain=4.0)
    tracker = PostureTracker(PATH, C.dt, ref)
    tau = 0.25 * PATH.duration
    np.testing.assert_array_equal(tracker.nullspace(tau, Q), ref.posture(tau, Q))


def test_the_base_tracker_has_no_null_space_mode() -> None:
    with pytest.raises(NotImplementedError):
        PathTracker(PATH, C.dt).nullspace(0.0, Q)
