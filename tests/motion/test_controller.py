"""ResolvedRateParams validation and the resolved-rate step."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from tests.motion.toy_arm import Q_READY, ToyArm
from tooluse.motion import MotionInputError, ResolvedRateParams, rate_step
from tooluse.motion.controller import step_constants, tracking_qdot


def test_defaults_and_frozen() -> None:
    p = ResolvedRateParams()
    assert (p.dt, p.linear_speed, p.angular_speed) == (0.005, 0.10, 0.6)
    assert (p.position_tolerance, p.orientation_tolerance, p.feedback_gain) == (5e-4, 5e-3, 10.0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.dt = 0.01  # type: ignore[misc]


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"dt": 0.0}, r"ResolvedRateParams.dt: expected a positive number, got 0.0"),
        ({"position_tolerance": -1.0}, "position_tolerance"),
        ({"feedback_gain": -1.0}, "feedback_gain: expected a non-negative number"),
        ({"feedback_gain": 250.0}, r"feedback_gain \* dt = 1.25 must be < 1"),
        ({"max_settle_steps": 0}, "max_settle_steps: expected an int >= 1, got 0"),
        ({"max_settle_steps": 2.5}, "max_settle_steps"),
        ({"max_time_factor": 0.5}, "max_time_factor: expected a number >= 1"),
        ({"max_time_factor": float("inf")}, "max_time_factor"),
        ({"weights": (1.0, -2.0)}, "weights: expected non-negative numbers"),
        ({"linear_speed": float("nan")}, "linear_speed"),
    ],
)
def test_params_validation(kwargs: dict, message: str) -> None:
    with pytest.raises(MotionInputError, match=message):
        ResolvedRateParams(**kwargs)


def test_weights_must_match_the_model() -> None:
    with pytest.raises(MotionInputError, match="expected 7 values .* got 3"):
        step_constants(ToyArm(), ResolvedRateParams(weights=(1.0, 1.0, 1.0)))


def test_rate_step_realises_the_twist_and_nullspace_leaves_it_unchanged() -> None:
    arm = ToyArm()
    V = np.array([0.02, -0.01, 0.015, 0.05, -0.02, 0.1])
    J = arm.jacobian(Q_READY)
    with_null = rate_step(arm, Q_READY, V, ResolvedRateParams(nullspace_gain=0.5))
    without = rate_step(arm, Q_READY, V, ResolvedRateParams(nullspace_gain=0.0))
    assert not np.allclose(with_null, without)  # the centering term does something
    np.testing.assert_allclose(J @ with_null, V, atol=1e-12)
    np.testing.assert_allclose(J @ without, V, atol=1e-12)
    np.testing.assert_allclose(without, np.linalg.pinv(J) @ V, atol=1e-12)


def test_rate_step_respects_speed_limits_and_keeps_task_direction() -> None:
    arm = ToyArm()
    rng = np.random.default_rng(12)
    J = arm.jacobian(Q_READY)
    for _ in range(20):
        V = rng.normal(size=6)  # far beyond what the joints can do
        qdot = rate_step(arm, Q_READY, V, ResolvedRateParams())
        assert np.all(np.abs(qdot) <= arm.velocity_limits * (1 + 1e-12))
        assert np.isclose(np.max(np.abs(qdot) / arm.velocity_limits), 1.0)
        achieved = J @ qdot
        s = achieved @ V / (V @ V)
        assert s > 0
        np.testing.assert_allclose(achieved, s * V, atol=1e-10)


def test_rate_step_validates_shapes() -> None:
    with pytest.raises(MotionInputError, match=r"q with shape \(7,\) and V with shape \(6,\), got \(7,\) and \(3,\)"):
        rate_step(ToyArm(), Q_READY, np.zeros(3), ResolvedRateParams())


def test_tracking_priorities_feedback_then_feedforward_then_centering() -> None:
    arm = ToyArm()
    params = ResolvedRateParams()
    c = step_constants(arm, params)
    J = arm.jacobian(Q_READY)
    V_fb = np.array([0.005, 0.0, 0.0, 0.0, 0.0, 0.0])
    V_ff = np.array([0.0, 0.0, 0.5, 0.0, 0.0, 0.0])  # too fast for the joints
    qdot, sigma = tracking_qdot(J, Q_READY, V_fb, V_ff, c, params)
    assert 0.0 < sigma < 1.0
    assert np.all(np.abs(qdot) <= c.vmax * (1 + 1e-12))
    np.testing.assert_allclose(J @ qdot, V_fb + sigma * V_ff, atol=1e-12)
    qdot, sigma = tracking_qdot(J, Q_READY, V_fb, 0.01 * V_ff, c, params)
    assert sigma == 1.0
    np.testing.assert_allclose(J @ qdot, V_fb + 0.01 * V_ff, atol=1e-12)


def test_rate_step_shortens_the_centering_term_before_the_task() -> None:
    arm = ToyArm()
    J = arm.jacobian(Q_READY)
    V = np.array([0.0, 0.0, 0.08, 0.0, 0.0, 0.0])
    task = np.linalg.pinv(J) @ V
    assert np.max(np.abs(task) / arm.velocity_limits) < 1.0  # the task alone fits
    strong = ResolvedRateParams(nullspace_gain=50.0)  # the centering term alone would not
    qdot = rate_step(arm, Q_READY, V, strong)
    assert np.all(np.abs(qdot) <= arm.velocity_limits * (1 + 1e-12))
    assert np.isclose(np.max(np.abs(qdot) / arm.velocity_limits), 1.0)
    np.testing.assert_allclose(J @ qdot, V, atol=1e-12)  # the task is delivered in full
    assert not np.allclose(qdot, task)  # and some centering is still there
