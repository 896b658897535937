"""Joint limits: validation, centering gradient, velocity scaling, step limiting."""

from __future__ import annotations

import numpy as np
import pytest

from tests.motion.toy_arm import ToyArm
from tooluse.errors import JointLimitViolation
from tooluse.motion import (
    JointLimits,
    MotionInputError,
    centering_gradient,
    check_joint_positions,
    damped_pinv,
    limit_proximity_weights,
    limit_step_to_range,
    range_normalized_weights,
    scale_to_velocity_limits,
)
from tooluse.motion.limits import bounded_fraction, max_feasible_fraction, step_within_range


def test_joint_limits_validates_and_freezes() -> None:
    lim = JointLimits([-1, -2], [1, 2], [0.5, 0.5])
    assert lim.n_dofs == 2
    np.testing.assert_array_equal(lim.mid, [0, 0])
    with pytest.raises(ValueError):
        lim.lower[0] = 5.0  # read-only
    with pytest.raises(AttributeError):
        lim.lower = np.zeros(2)  # type: ignore[misc]
    with pytest.raises(MotionInputError, match="joint 1 has lower 2.0 >= upper 1.0"):
        JointLimits([0, 2], [1, 1], [1, 1])
    with pytest.raises(MotionInputError, match="non-positive velocity limit 0.0"):
        JointLimits([0, 0], [1, 1], [1, 0])
    with pytest.raises(MotionInputError, match="upper: expected 2 values, got 3"):
        JointLimits([0, 0], [1, 1, 1], [1, 1])
    with pytest.raises(MotionInputError, match="finite"):
        JointLimits([0, np.nan], [1, 1], [1, 1])
    arm = ToyArm()
    np.testing.assert_array_equal(JointLimits.from_model(arm).velocity, arm.velocity_limits)


def test_centering_gradient_definition() -> None:
    lower, upper = np.array([-1.0, 0.0]), np.array([1.0, 4.0])
    w = np.array([2.0, 3.0])
    np.testing.assert_allclose(centering_gradient([0.5, 1.0], lower, upper, w), [-1.0, 3.0])
    # default: range-normalised weights 1/half^2
    np.testing.assert_allclose(range_normalized_weights(lower, upper), [1.0, 0.25])
    np.testing.assert_allclose(centering_gradient([1.0, 4.0], lower, upper), [-1.0, -0.5])


def test_limit_proximity_weights_grow_near_limits() -> None:
    lower, upper = np.array([-2.0]), np.array([2.0])
    assert limit_proximity_weights([0.0], lower, upper)[0] == pytest.approx(1.0)
    w = [limit_proximity_weights([x], lower, upper)[0] for x in (0.0, 1.0, 1.9, 1.999)]
    assert all(b > a for a, b in zip(w, w[1:])) and w[-1] > 100


def test_centering_lowers_the_cost_when_the_task_velocity_is_zero() -> None:
    arm = ToyArm()
    rng = np.random.default_rng(8)
    mid = 0.5 * (arm.lower + arm.upper)
    W = range_normalized_weights(arm.lower, arm.upper)

    def z(q: np.ndarray) -> float:
        return 0.5 * float((q - mid) @ (W * (q - mid)))

    for _ in range(30):
        q = rng.uniform(0.8 * arm.lower, 0.8 * arm.upper)
        J = arm.jacobian(q)
        _, N = damped_pinv(J)
        qdot = N @ centering_gradient(q, arm.lower, arm.upper)  # J+ V with V = 0
        np.testing.assert_allclose(J @ qdot, np.zeros(6), atol=1e-12)  # task unchanged
        assert z(q + 1e-3 * qdot) < z(q)


def test_velocity_scaling_keeps_direction() -> None:
    rng = np.random.default_rng(9)
    vmax = ToyArm().velocity_limits
    for _ in range(50):
        qdot = rng.normal(size=7)
        out = scale_to_velocity_limits(qdot, vmax)
        assert np.all(np.abs(out) <= vmax * (1 + 1e-12))
        s = out @ qdot / (qdot @ qdot)
        np.testing.assert_allclose(out, s * qdot, atol=1e-15)  # parallel, same sense
        assert 0 < s <= 1
        assert np.isclose(np.max(np.abs(out) / vmax), 1.0) or s == 1.0
    small = 0.1 * vmax
    np.testing.assert_array_equal(scale_to_velocity_limits(small, vmax), small)


def test_limit_step_to_range_scales_the_whole_step() -> None:
    lower, upper = -np.ones(3), np.ones(3)
    q = np.array([0.0, 0.9, -0.5])
    dq = np.array([0.1, 0.2, -0.1])
    out, i = limit_step_to_range(q, dq, lower, upper)
    assert i == 1
    np.testing.assert_allclose(out, 0.5 * dq)
    assert np.all(q + out <= upper + 1e-15)
    out, i = limit_step_to_range(q, 0.1 * dq, lower, upper)
    assert i is None and np.array_equal(out, 0.1 * dq)
    # at the limit and pushing outward: no motion at all
    out, i = limit_step_to_range([1.0, 0, 0], [0.1, 0.1, 0.1], lower, upper)
    assert i == 0 and np.all(out == 0)
    # outside the range but moving back inward is allowed
    out, i = limit_step_to_range([1.2, 0, 0], [-0.1, 0.1, 0.1], lower, upper)
    assert i is None and np.array_equal(out, [-0.1, 0.1, 0.1])
    out, i = limit_step_to_range([0, -0.95, 0], [0, -0.1, 0], lower, upper)
    assert i == 1 and out[1] == pytest.approx(-0.05)


def test_max_feasible_fraction() -> None:
    vmax = np.array([1.0, 1.0])
    assert max_feasible_fraction(np.array([0.5, 0.0]), np.array([0.2, 0.0]), vmax) == 1.0
    assert max_feasible_fraction(np.array([0.5, 0.0]), np.array([1.0, 0.0]), vmax) == pytest.approx(0.5)
    assert max_feasible_fraction(np.array([0.0, -0.5]), np.array([0.0, -2.0]), vmax) == pytest.approx(0.25)
    assert max_feasible_fraction(np.array([1.0, 0.0]), np.array([1.0, 0.0]), vmax) == 0.0


def test_check_joint_positions_names_the_joint() -> None:
    arm = ToyArm()
    q = np.zeros(7)
    q[6] = 3.0
    with pytest.raises(JointLimitViolation, match=r"joint 'arm_7_joint' at 3.0000 rad is outside its limits \[-2.9400, 2.9400\]"):
        check_joint_positions(q, arm.lower, arm.upper, arm.joint_names)
    with pytest.raises(MotionInputError, match="q: expected 7 values, got 6"):
        check_joint_positions(np.zeros(6), arm.lower, arm.upper, arm.joint_names)


def test_step_within_range_is_the_numpy_test() -> None:
    rng = np.random.default_rng(31)
    lower, upper = -np.linspace(1.0, 2.0, 7), np.linspace(1.5, 2.5, 7)
    dt = 0.005
    inside = outside = 0
    for _ in range(2000):
        q = rng.uniform(lower, upper)
        qdot = rng.normal(scale=40.0, size=7)
        new = q + qdot * dt
        expected = not (np.count_nonzero(new > upper) or np.count_nonzero(new < lower))
        assert step_within_range(q, qdot, lower, upper, dt) == expected
        inside += expected
        outside += not expected
    assert inside > 100 and outside > 100
    # exactly on a bound is inside; a step past it by one ulp is not
    q = upper.copy()
    assert step_within_range(q, np.zeros(7), lower, upper, dt)
    qdot = np.zeros(7)
    qdot[3] = np.spacing(upper[3]) / dt * 2
    assert not step_within_range(q, qdot, lower, upper, dt)


def test_bounded_fraction_stops_at_the_first_bound_reached() -> None:
    lo, hi = np.array([-1.0, 0.0]), np.array([1.0, 2.0])
    assert bounded_fraction(np.array([0.0, 1.0]), np.array([0.5, 0.5]), lo, hi) == 1.0
    assert bounded_fraction(np.array([0.0, 1.0]), np.array([4.0, 0.0]), lo, hi) == pytest.approx(0.25)
    assert bounded_fraction(np.array([0.0, 1.0]), np.array([0.0, -4.0]), lo, hi) == pytest.approx(0.25)
    assert bounded_fraction(np.array([1.0, 1.0]), np.array([1.0, 0.0]), lo, hi) == 0.0
