"""Damped pseudo-inverse and exact null-space projector."""

from __future__ import annotations

import numpy as np
import pytest

from tests.motion.toy_arm import ToyArm
from tooluse.motion import MotionInputError, damped_pinv, damping_lambda2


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
