"""The motion kernels agree with the numpy expressions they replace."""

from __future__ import annotations

import numpy as np

from tooluse.motion._kernels import eigvalsh, fast_solve, full_svd, joints_inside, range_scale, thin_svd
from tooluse.motion.limits import limit_step_to_range


def test_raw_linear_algebra_agrees_with_numpy() -> None:
    rng = np.random.default_rng(11)
    for _ in range(10):
        J = rng.normal(size=(6, 7))
        U, s, Vt = thin_svd(J)
        assert np.allclose((U * s) @ Vt, J) and np.allclose(s, np.linalg.svd(J, compute_uv=False))
        Uf, sf, Vtf = full_svd(J)
        assert Vtf.shape == (7, 7) and np.allclose(J @ Vtf[-1], 0.0, atol=1e-12)
        A = J @ J.T
        assert np.allclose(eigvalsh(A), np.linalg.eigvalsh(A))
        b = rng.normal(size=6)
        assert np.allclose(fast_solve(A, b), np.linalg.solve(A, b))


def test_joints_inside_is_the_numpy_test() -> None:
    rng = np.random.default_rng(2)
    lower, upper, vmax, dt = -np.ones(7), np.ones(7), np.full(7, 2.0), 0.1
    bounds = tuple(zip(lower.tolist(), upper.tolist(), vmax.tolist()))
    for _ in range(200):
        q, x = rng.uniform(-1, 1, 7), rng.normal(scale=1.5, size=7)
        new = q + x * dt
        expected = bool(np.all(np.abs(x) <= vmax) and np.all(new <= upper) and np.all(new >= lower))
        assert joints_inside(x, q, bounds, dt) == expected


def test_range_scale_stops_the_first_joint_at_its_bound() -> None:
    q, lower, upper = np.array([0.0, 0.9]), -np.ones(2), np.ones(2)
    s, i = range_scale(q, np.array([0.5, 0.4]), lower, upper)
    assert i == 1 and s == (1.0 - 0.9) / 0.4
    assert range_scale(q, np.array([0.5, 0.05]), lower, upper) == (1.0, None)
    outside = np.array([1.2, 0.0])  # moving back inward is allowed
    assert range_scale(outside, np.array([-0.1, 0.0]), lower, upper) == (1.0, None)
    d, j = limit_step_to_range(q, [0.5, 0.4], lower, upper)
    assert j == 1 and np.allclose(d, np.array([0.5, 0.4]) * s)
