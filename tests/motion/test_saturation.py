"""Range saturation in the null space: bounds kept, task kept while the others can carry it."""

from __future__ import annotations

import numpy as np

from tests.motion.toy_arm import Q_READY, ToyArm
from tooluse.motion.saturation import limited_qdot, saturated_qdot, velocity_bounds

SMIN, DAMP = 0.05, 0.05


def test_velocity_bounds_include_the_ranges() -> None:
    q = np.array([0.0, 0.99])
    lo, hi = velocity_bounds(q, np.array([-1.0, -1.0]), np.array([1.0, 1.0]), np.array([1.0, 1.0]), 0.1)
    np.testing.assert_allclose(hi, [1.0, 0.1])
    np.testing.assert_allclose(lo, [-1.0, -1.0])


def test_free_case_is_the_plain_pseudo_inverse() -> None:
    arm = ToyArm()
    J = arm.jacobian(Q_READY)
    V = np.array([0.01, 0.0, 0.0, 0.0, 0.0, 0.0])
    qdot, sigma, j = limited_qdot(J, Q_READY, V, np.zeros(6), np.zeros(7), arm.lower, arm.upper,
                                  arm.velocity_limits, 0.005, SMIN, DAMP)
    np.testing.assert_allclose(qdot, np.linalg.pinv(J) @ V, atol=1e-12)
    assert sigma == 1.0 and j is None


def test_a_joint_at_its_limit_is_saturated_and_the_task_is_kept() -> None:
    arm = ToyArm()
    q = Q_READY.copy()
    J = arm.jacobian(q)
    V = np.array([0.02, -0.01, 0.01, 0.0, 0.05, 0.0])
    x = np.linalg.pinv(J) @ V
    k = int(np.argmax(np.abs(x)))
    # put joint k's range right at q so the plain solution would leave it
    lower, upper = arm.lower.copy(), arm.upper.copy()
    if x[k] > 0:
        upper[k] = q[k]
    else:
        lower[k] = q[k]
    lo, hi = velocity_bounds(q, lower, upper, arm.velocity_limits, 0.005)
    qdot, sigma, j = saturated_qdot(J, V, np.zeros(6), np.zeros(7), lo, hi, arm.velocity_limits, SMIN, DAMP)
    assert j == k and qdot[k] == 0.0
    assert np.all(qdot >= lo - 1e-12) and np.all(qdot <= hi + 1e-12)
    if sigma == 1.0:  # the other six carried the task
        np.testing.assert_allclose(J @ qdot, V, atol=1e-9)
