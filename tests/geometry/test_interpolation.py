"""Pose interpolation: endpoints, geodesic, constant rate."""

from __future__ import annotations

import numpy as np
import pytest

from tooluse.geometry import (
    GeometryError,
    interpolate_pose,
    make_transform,
    orientation_error,
    position_error,
    so3_exp,
    so3_log,
)


def test_endpoints_and_midpoint() -> None:
    rng = np.random.default_rng(23)
    for _ in range(50):
        T0 = make_transform(so3_exp(rng.normal(size=3)), rng.normal(size=3))
        T1 = make_transform(so3_exp(rng.normal(size=3)), rng.normal(size=3))
        np.testing.assert_allclose(interpolate_pose(T0, T1, 0.0), T0, atol=1e-12)
        np.testing.assert_allclose(interpolate_pose(T0, T1, 1.0), T1, atol=1e-10)
        mid = interpolate_pose(T0, T1, 0.5)
        np.testing.assert_allclose(mid[:3, 3], 0.5 * (T0[:3, 3] + T1[:3, 3]), atol=1e-12)
        total = orientation_error(T0, T1)
        assert orientation_error(T0, mid) == pytest.approx(total / 2, abs=1e-9)
        assert orientation_error(mid, T1) == pytest.approx(total / 2, abs=1e-9)
        # body-frame and world-frame geodesics coincide
        w = so3_log(T1[:3, :3] @ T0[:3, :3].T)
        np.testing.assert_allclose(mid[:3, :3], so3_exp(0.5 * w) @ T0[:3, :3], atol=1e-10)


def test_rate_is_uniform() -> None:
    T0 = make_transform(so3_exp([0.1, 0.2, 0.3]), [0, 0, 0])
    T1 = make_transform(so3_exp([-1.0, 0.5, 2.0]), [1, 2, 3])
    poses = [interpolate_pose(T0, T1, s) for s in np.linspace(0, 1, 11)]
    steps_p = [position_error(a, b) for a, b in zip(poses, poses[1:])]
    steps_r = [orientation_error(a, b) for a, b in zip(poses, poses[1:])]
    np.testing.assert_allclose(steps_p, steps_p[0], rtol=1e-9)
    np.testing.assert_allclose(steps_r, steps_r[0], rtol=1e-7)


def test_fraction_out_of_range() -> None:
    T = np.eye(4)
    with pytest.raises(GeometryError, match=r"s in \[0, 1\], got 1.5"):
        interpolate_pose(T, T, 1.5)
    with pytest.raises(GeometryError, match="nan"):
        interpolate_pose(T, T, float("nan"))
