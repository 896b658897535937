"""Range saturation in the null space: bounds kept, task kept while the others can carry it."""

from __future__ import annotations

import numpy as np

from dataclasses import replace

from tests.motion.toy_arm import Q_READY, ToyArm
from tooluse.motion import ResolvedRateParams
from tooluse.motion.controller import StepConstants, step_constants
from tooluse.motion.pseudo_inverse import damped_pinv
from tooluse.motion.saturation import fast_qdot, limited_qdot, saturated_qdot, velocity_bounds

SMIN, DAMP = 0.05, 0.05


def constants(lower=None, upper=None, vmax=None) -> StepConstants:  # type: ignore[no-untyped-def]
    """The toy arm's step constants (dt 0.005, damping below σ 0.05), with other limits if given."""
    c = step_constants(ToyArm(), ResolvedRateParams(dt=0.005, damping_sigma_min=SMIN, max_damping=DAMP))
    lower = c.lower if lower is None else lower
    upper = c.upper if upper is None else upper
    vmax = c.vmax if vmax is None else vmax
    bounds = tuple(zip(lower.tolist(), upper.tolist(), vmax.tolist()))
    return replace(c, lower=lower, upper=upper, vmax=vmax, mid=0.5 * (lower + upper), bounds=bounds)


def test_velocity_bounds_include_the_ranges() -> None:
    q = np.array([0.0, 0.99])
    lo, hi = velocity_bounds(q, np.array([-1.0, -1.0]), np.array([1.0, 1.0]), np.array([1.0, 1.0]), 0.1)
    np.testing.assert_allclose(hi, [1.0, 0.1])
    np.testing.assert_allclose(lo, [-1.0, -1.0])


def test_free_case_is_the_plain_pseudo_inverse() -> None:
    arm = ToyArm()
    J = arm.jacobian(Q_READY)
    V = np.array([0.01, 0.0, 0.0, 0.0, 0.0, 0.0])
    qdot, sigma, j = limited_qdot(J, Q_READY, V, np.zeros(6), np.zeros(7), constants())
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
    qdot, sigma, j = saturated_qdot(J, V, np.zeros(6), np.zeros(7), lo, hi, constants())
    assert j == k and qdot[k] == 0.0
    assert np.all(qdot >= lo - 1e-12) and np.all(qdot <= hi + 1e-12)
    if sigma == 1.0:  # the other six carried the task
        np.testing.assert_allclose(J @ qdot, V, atol=1e-9)


def _svd_reference(J, q, V_fb, V_ff, h):  # type: ignore[no-untyped-def]
    """``J⁺(V_fb + V_ff) + N h`` from the damped SVD (the path before the fast one)."""
    J_pinv, N = damped_pinv(J, SMIN, DAMP)
    return J_pinv @ (V_fb + V_ff) + N @ h


def test_fast_path_equals_the_svd_result_on_random_configurations() -> None:
    arm = ToyArm()
    rng = np.random.default_rng(21)
    fast = 0
    for _ in range(200):
        q = rng.uniform(0.6 * arm.lower, 0.6 * arm.upper)
        J = arm.jacobian(q)
        V_fb, V_ff = rng.normal(scale=0.01, size=6), rng.normal(scale=0.02, size=6)
        h = rng.normal(scale=0.05, size=7)
        qdot, sigma, j = limited_qdot(J, q, V_fb, V_ff, h, constants())
        lo, hi = velocity_bounds(q, arm.lower, arm.upper, arm.velocity_limits, 0.005)
        ref = _svd_reference(J, q, V_fb, V_ff, h)
        if np.all(ref >= lo) and np.all(ref <= hi):  # no bound binds: the unsaturated answer
            assert sigma == 1.0 and j is None
            np.testing.assert_allclose(qdot, ref, atol=1e-10)
            fast += 1
        else:  # a bound binds: saturation, as without the fast path
            expected = saturated_qdot(J, V_fb, V_ff, h, lo, hi, constants())
            np.testing.assert_allclose(qdot, expected[0], atol=1e-10)
            assert (sigma, j) == expected[1:]
        assert np.all(qdot >= lo - 1e-12) and np.all(qdot <= hi + 1e-12)
    assert fast > 100


def test_near_a_singularity_the_damped_svd_path_is_taken() -> None:
    arm = ToyArm()
    q = np.array([0.0, 1e-3, 0.0, 1e-3, 0.0, 1e-3, 0.0])  # almost stretched straight up
    J = arm.jacobian(q)
    assert np.linalg.svd(J, compute_uv=False)[-1] < SMIN
    V = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.01])
    qdot, sigma, j = limited_qdot(J, q, V, np.zeros(6), np.zeros(7), constants())
    ref = _svd_reference(J, q, V, np.zeros(6), np.zeros(7))
    lo, hi = velocity_bounds(q, arm.lower, arm.upper, arm.velocity_limits, 0.005)
    assert np.all(ref >= lo) and np.all(ref <= hi)  # no bound binds here
    np.testing.assert_allclose(qdot, ref, atol=1e-12)  # damped: not the plain inverse
    assert not np.allclose(qdot, np.linalg.pinv(J) @ V)
    assert sigma == 1.0 and j is None


def test_fast_qdot_is_limited_qdot_common_case_or_none() -> None:
    arm = ToyArm()
    J = arm.jacobian(Q_READY)
    V_fb, V_ff = np.array([0.01, 0.0, -0.01, 0.0, 0.02, 0.0]), np.array([0.0, 0.02, 0.0, 0.01, 0.0, 0.0])
    h = 0.05 * (0.5 * (arm.lower + arm.upper) - Q_READY)
    x = fast_qdot(J, Q_READY, V_fb + V_ff, h, constants())
    qdot, sigma, j = limited_qdot(J, Q_READY, V_fb, V_ff, h, constants())
    assert x is not None and sigma == 1.0 and j is None
    np.testing.assert_array_equal(x, qdot)  # the same arithmetic
    # a step that would leave a range, a speed limit exceeded, a singular Jacobian: None
    k = int(np.argmax(np.abs(x)))
    lower, upper = arm.lower.copy(), arm.upper.copy()
    if x[k] > 0:
        upper[k] = Q_READY[k] + 0.5 * x[k] * 0.005
    else:
        lower[k] = Q_READY[k] + 0.5 * x[k] * 0.005
    assert fast_qdot(J, Q_READY, V_fb + V_ff, h, constants(lower, upper)) is None
    assert fast_qdot(J, Q_READY, V_fb + V_ff, h, constants(vmax=0.5 * np.abs(x))) is None
    J_singular = J.copy()
    J_singular[5] = J_singular[4]
    assert fast_qdot(J_singular, Q_READY, V_fb + V_ff, h, constants()) is None
