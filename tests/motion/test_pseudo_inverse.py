"""Damped pseudo-inverse and exact null-space projector."""

from __future__ import annotations

import numpy as np
import pytest

from tests.motion.toy_arm import ToyArm
from tooluse.motion import MotionInputError, damped_pinv, damping_lambda2
from tooluse.motion.pseudo_inverse import undamped_pinv_solve


def well_conditioned_jacobians(n: int = 30, seed: int = 1) -> list[np.ndarray]:
    arm = ToyArm()
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        J = arm.jacobian(rng.uniform(arm.lower, arm.upper))
        if np.linalg.svd(J, compute_uv=False)[-1] > 0.06:
            out.append(J)
    return out


def test_equals_right_inverse_away_from_singularities() -> None:
    for J in well_conditioned_jacobians():
        J_pinv, N = damped_pinv(J)
        np.testing.assert_allclose(J_pinv, J.T @ np.linalg.inv(J @ J.T), atol=1e-10)
        np.testing.assert_allclose(J @ J_pinv, np.eye(6), atol=1e-10)


def test_nullspace_projector_is_exact() -> None:
    rng = np.random.default_rng(2)
    for J in well_conditioned_jacobians(10):
        _, N = damped_pinv(J)
        np.testing.assert_allclose(N, N.T, atol=1e-12)
        np.testing.assert_allclose(N @ N, N, atol=1e-12)
        assert np.trace(N) == pytest.approx(1.0)  # 7 - rank 6
        h = rng.normal(size=7)
        np.testing.assert_allclose(J @ N @ h, np.zeros(6), atol=1e-12)


def test_bounded_at_a_singular_configuration() -> None:
    arm = ToyArm()
    J = arm.jacobian(np.zeros(7))  # stretched straight up: rank 3
    assert np.linalg.svd(J, compute_uv=False)[-1] < 1e-9
    J_pinv, N = damped_pinv(J, sigma_min=0.05, max_damping=0.05)
    assert np.all(np.isfinite(J_pinv))
    # with max_damping == sigma_min every gain sigma/(sigma^2+lambda^2) is <= 1/sigma_min
    assert np.linalg.norm(J_pinv, 2) <= 1 / 0.05 + 1e-9
    rng = np.random.default_rng(3)
    for _ in range(5):
        h = rng.normal(size=7)
        np.testing.assert_allclose(J @ N @ h, np.zeros(6), atol=1e-12)
    assert np.trace(N) == pytest.approx(7 - np.linalg.matrix_rank(J))
    # and close to it the gains stay bounded too
    for eps in (1e-2, 1e-4, 1e-6):
        Jn = arm.jacobian(np.array([0, eps, 0, eps, 0, eps, 0]))
        assert np.linalg.norm(damped_pinv(Jn)[0], 2) <= 1 / 0.05 + 1e-9


def test_damping_grows_smoothly() -> None:
    assert damping_lambda2(0.2, 0.05, 0.05) == 0.0
    assert damping_lambda2(0.05, 0.05, 0.05) == 0.0
    assert damping_lambda2(0.0, 0.05, 0.05) == pytest.approx(0.05**2)
    values = [damping_lambda2(s, 0.05, 0.05) for s in np.linspace(0.05, 0.0, 50)]
    assert all(b >= a for a, b in zip(values, values[1:]))
    # continuous at the threshold
    assert damping_lambda2(0.05 - 1e-9, 0.05, 0.05) < 1e-10


def test_damped_inverse_is_continuous_through_threshold() -> None:
    U, _ = np.linalg.qr(np.random.default_rng(4).normal(size=(6, 6)))
    V, _ = np.linalg.qr(np.random.default_rng(5).normal(size=(7, 7)))
    def J_with(smin: float) -> np.ndarray:
        return U @ np.diag([1.0, 0.8, 0.6, 0.4, 0.2, smin]) @ V[:, :6].T
    a = damped_pinv(J_with(0.05 + 1e-9))[0]
    b = damped_pinv(J_with(0.05 - 1e-9))[0]
    np.testing.assert_allclose(a, b, atol=1e-5)


def test_rejects_bad_input() -> None:
    with pytest.raises(MotionInputError, match=r"finite 2-D Jacobian, got array with shape \(6,\)"):
        damped_pinv(np.ones(6))
    J = np.ones((6, 7))
    J[0, 0] = np.nan
    with pytest.raises(MotionInputError, match="finite"):
        damped_pinv(J)
    with pytest.raises(MotionInputError, match="sigma_min > 0"):
        damped_pinv(np.ones((6, 7)), sigma_min=0.0)


# ------------------------------------------------- the control loop's fast path


def with_singular_values(s: np.ndarray, rng: np.random.Generator, n: int = 7) -> np.ndarray:
    """A random m x n matrix with the singular values ``s`` (descending)."""
    m = s.size
    U, _ = np.linalg.qr(rng.normal(size=(m, m)))
    V, _ = np.linalg.qr(rng.normal(size=(n, n)))
    return (U * s) @ V[:, :m].T


def test_fast_solve_equals_the_pseudo_inverse_on_random_matrices() -> None:
    rng = np.random.default_rng(11)
    checked = 0
    for _ in range(300):
        J = rng.normal(size=(6, 7)) * rng.uniform(0.2, 2.0)
        r = rng.normal(size=6)
        sigma = np.linalg.svd(J, compute_uv=False)
        x = undamped_pinv_solve(J, r, 0.05)
        if sigma[-1] <= 0.05:
            assert x is None
            continue
        assert x is not None
        checked += 1
        expected = np.linalg.pinv(J) @ r
        np.testing.assert_allclose(x, expected, rtol=0, atol=1e-10 * max(1.0, np.abs(expected).max()))
        # and it is what the damped SVD path gives (no damping above the threshold)
        np.testing.assert_allclose(x, damped_pinv(J, 0.05, 0.05).pinv @ r, atol=1e-9)
        np.testing.assert_allclose(J @ x, r, atol=1e-9)  # a right inverse
    assert checked > 250


def test_fast_solve_declines_at_and_below_the_damping_threshold() -> None:
    rng = np.random.default_rng(12)
    for smallest in (0.049, 0.02, 1e-6, 0.0):
        J = with_singular_values(np.array([2.0, 1.5, 1.0, 0.5, 0.2, smallest]), rng)
        assert undamped_pinv_solve(J, rng.normal(size=6), 0.05) is None
    J = with_singular_values(np.array([2.0, 1.5, 1.0, 0.5, 0.2, 0.051]), rng)
    x = undamped_pinv_solve(J, np.ones(6), 0.05)
    assert x is not None
    np.testing.assert_allclose(x, np.linalg.pinv(J) @ np.ones(6), atol=1e-8)


def test_fast_solve_declines_non_finite_input() -> None:
    J = ToyArm().jacobian(np.full(7, 0.3))
    J[2, 3] = np.nan
    with np.errstate(invalid="ignore"):  # LAPACK flags the NaN; the SVD path then reports it
        assert undamped_pinv_solve(J, np.ones(6), 0.05) is None


def test_fast_solve_on_the_toy_arm() -> None:
    rng = np.random.default_rng(13)
    for J in well_conditioned_jacobians(20, seed=4):
        r = rng.normal(size=6)
        x = undamped_pinv_solve(J, r, 0.05)
        assert x is not None
        np.testing.assert_allclose(x, J.T @ np.linalg.solve(J @ J.T, r), atol=1e-10)
