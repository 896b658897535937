"""Transforms: construction, inversion, scene poses in degrees, the checker."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tooluse.geometry import (
    GeometryError,
    check_transform,
    invert_transform,
    make_transform,
    matrix_from_rpy,
    pose_vector,
    rotation,
    so3_exp,
    transform_from_xyz_rpy_deg,
    translation,
)


def random_transforms(n: int, seed: int = 5) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    return [make_transform(so3_exp(rng.normal(size=3)), rng.normal(size=3)) for _ in range(n)]


def test_make_transform_defaults_and_parts() -> None:
    np.testing.assert_array_equal(make_transform(), np.eye(4))
    R = so3_exp([0.1, -0.2, 0.3])
    T = make_transform(R, [1, 2, 3])
    np.testing.assert_allclose(rotation(T), R)
    np.testing.assert_allclose(translation(T), [1, 2, 3])
    np.testing.assert_array_equal(T[3], [0, 0, 0, 1])
    with pytest.raises(GeometryError, match=r"Expected vector p with shape \(3,\), got array with shape \(2,\)"):
        make_transform(p=[1, 2])
    with pytest.raises(GeometryError, match="orthonormal"):
        make_transform(R=2 * np.eye(3))


def test_translation_and_rotation_return_copies() -> None:
    T = make_transform(p=[1, 2, 3])
    translation(T)[0] = 99
    rotation(T)[0, 0] = 99
    assert T[0, 3] == 1 and T[0, 0] == 1


def test_invert_transform_round_trip() -> None:
    for T in random_transforms(50):
        Ti = invert_transform(T)
        np.testing.assert_allclose(T @ Ti, np.eye(4), atol=1e-12)
        np.testing.assert_allclose(Ti, np.linalg.inv(T), atol=1e-12)


def test_composition_convention() -> None:
    T_world_ee = make_transform(so3_exp([0, 0, math.pi / 2]), [1, 0, 0])
    T_ee_tip = make_transform(p=[0.1, 0, 0])
    T_world_tip = T_world_ee @ T_ee_tip
    np.testing.assert_allclose(translation(T_world_tip), [1.0, 0.1, 0.0], atol=1e-12)
    p_ee = np.array([0.1, 0, 0, 1])
    np.testing.assert_allclose((T_world_ee @ p_ee)[:3], [1.0, 0.1, 0.0], atol=1e-12)


def test_transform_from_xyz_rpy_deg() -> None:
    T = transform_from_xyz_rpy_deg([0.1, 0.2, 0.3], [10, -20, 30])
    expected = Rotation.from_euler("xyz", [10, -20, 30], degrees=True).as_matrix()
    np.testing.assert_allclose(T[:3, :3], expected, atol=1e-12)
    np.testing.assert_allclose(T[:3, 3], [0.1, 0.2, 0.3])
    with pytest.raises(GeometryError, match="rpy_deg"):
        transform_from_xyz_rpy_deg([0, 0, 0], [1, 2])


def test_pose_vector_is_xyz_rpy() -> None:
    rpy = np.array([0.2, -0.4, 1.3])
    T = make_transform(matrix_from_rpy(rpy), [1, -2, 3])
    np.testing.assert_allclose(pose_vector(T), [1, -2, 3, *rpy], atol=1e-12)


def test_check_transform_accepts_lists() -> None:
    T = check_transform(np.eye(4).tolist(), "T_world_box")
    assert T.dtype == float and T.shape == (4, 4)


def test_check_transform_rejections_echo_the_value() -> None:
    with pytest.raises(GeometryError, match=r"Expected transform T_world_box with shape \(4, 4\), got array with shape \(3, 3\)"):
        check_transform(np.eye(3), "T_world_box")
    bad = np.eye(4)
    bad[0, 3] = np.inf
    with pytest.raises(GeometryError, match="finite entries"):
        check_transform(bad)
    bad = np.eye(4)
    bad[3, 0] = 0.5
    with pytest.raises(GeometryError, match=r"bottom row \[0, 0, 0, 1\], got \[0.5, 0.0, 0.0, 1.0\]"):
        check_transform(bad)
    bad = np.eye(4)
    bad[:3, :3] *= 1.01
    with pytest.raises(GeometryError, match="rotation block of T"):
        check_transform(bad)
