"""Rotations: RPY (eq. 4) against scipy, SO(3) exp/log, quaternions, the checker."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tooluse.errors import InputError
from tooluse.geometry import (
    GeometryError,
    check_rotation,
    cross3,
    matrix_from_quaternion_wxyz,
    matrix_from_rpy,
    quaternion_wxyz_from_matrix,
    rotation_about_axis,
    rpy_from_matrix,
    skew,
    so3_exp,
    so3_log,
)

RNG_SEED = 20240611


def random_rotvecs(n: int, max_angle: float = math.pi, seed: int = RNG_SEED) -> np.ndarray:
    rng = np.random.default_rng(seed)
    axes = rng.normal(size=(n, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    return axes * rng.uniform(0.0, max_angle, size=(n, 1))


def random_rpy(n: int, seed: int = RNG_SEED) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.column_stack(
        [rng.uniform(-math.pi, math.pi, n), rng.uniform(-1.5, 1.5, n), rng.uniform(-math.pi, math.pi, n)]
    )


def test_matrix_from_rpy_matches_scipy_extrinsic_xyz() -> None:
    for rpy in random_rpy(500):
        expected = Rotation.from_euler("xyz", rpy).as_matrix()
        np.testing.assert_allclose(matrix_from_rpy(rpy), expected, atol=1e-12)


def test_matrix_from_rpy_is_rz_ry_rx() -> None:
    roll, pitch, yaw = 0.3, -0.7, 2.1
    Rx = rotation_about_axis([1, 0, 0], roll)
    Ry = rotation_about_axis([0, 1, 0], pitch)
    Rz = rotation_about_axis([0, 0, 1], yaw)
    np.testing.assert_allclose(matrix_from_rpy([roll, pitch, yaw]), Rz @ Ry @ Rx, atol=1e-12)


def test_rpy_round_trip_and_scipy_as_euler() -> None:
    for rpy in random_rpy(500, seed=7):
        R = matrix_from_rpy(rpy)
        got = rpy_from_matrix(R)
        np.testing.assert_allclose(got, rpy, atol=1e-10)
        np.testing.assert_allclose(got, Rotation.from_matrix(R).as_euler("xyz"), atol=1e-10)
    for w in random_rotvecs(500, seed=8):  # arbitrary rotations, not built from RPY
        R = so3_exp(w)
        np.testing.assert_allclose(matrix_from_rpy(rpy_from_matrix(R)), R, atol=1e-10)


def test_rpy_formulas_read_the_documented_entries() -> None:
    R = matrix_from_rpy([0.4, 0.5, -0.6])
    roll, pitch, yaw = rpy_from_matrix(R)
    assert roll == pytest.approx(math.atan2(R[2, 1], R[2, 2]))
    assert pitch == pytest.approx(-math.asin(R[2, 0]))
    assert yaw == pytest.approx(math.atan2(R[1, 0], R[0, 0]))


def test_rpy_from_matrix_clips_pitch_at_gimbal_lock() -> None:
    R = matrix_from_rpy([0.0, math.pi / 2, 0.3])
    R[2, 0] = -1.0 - 1e-15  # rounding past -1 must not raise
    rpy = rpy_from_matrix(R)
    assert rpy[1] == pytest.approx(math.pi / 2)
    np.testing.assert_allclose(matrix_from_rpy(rpy), R, atol=1e-9)


def test_so3_exp_matches_scipy_and_log_inverts_it() -> None:
    for w in random_rotvecs(1000, max_angle=math.pi - 1e-9):
        R = so3_exp(w)
        np.testing.assert_allclose(R, Rotation.from_rotvec(w).as_matrix(), atol=1e-12)
        np.testing.assert_allclose(so3_log(R), w, atol=1e-9)
        np.testing.assert_allclose(so3_log(R), Rotation.from_matrix(R).as_rotvec(), atol=1e-9)


@pytest.mark.parametrize("angle", [0.0, 1e-14, 1e-10, 1e-7, 1e-6, 1e-5, 1e-3])
def test_so3_log_exp_near_zero(angle: float) -> None:
    axis = np.array([0.3, -0.5, 0.81])
    w = axis / np.linalg.norm(axis) * angle
    got = so3_log(so3_exp(w))
    np.testing.assert_allclose(got, w, atol=1e-15 + 1e-9 * angle)
    np.testing.assert_allclose(so3_exp(w), Rotation.from_rotvec(w).as_matrix(), atol=1e-15)


@pytest.mark.parametrize("eps", [0.0, 1e-12, 1e-9, 1e-6, 1e-4, 1e-3, 0.03, 0.05])
@pytest.mark.parametrize("axis", [[1, 0, 0], [0, 1, 0], [0, 0, 1], [0.3, -0.5, 0.81], [-1, -1, 1]])
def test_so3_log_near_pi(eps: float, axis: list[float]) -> None:
    a = np.array(axis, dtype=float)
    a /= np.linalg.norm(a)
    w = a * (math.pi - eps)
    R = so3_exp(w)
    got = so3_log(R)
    np.testing.assert_allclose(so3_exp(got), R, atol=1e-12)
    assert np.linalg.norm(got) == pytest.approx(math.pi - eps, abs=1e-9)
    if eps > 1e-9:  # at exactly pi, +axis and -axis are both right
        np.testing.assert_allclose(got, w, atol=1e-8)


def test_so3_log_angle_stays_within_pi() -> None:
    for w in random_rotvecs(100, max_angle=2 * math.pi, seed=3):
        got = so3_log(so3_exp(w))
        assert np.linalg.norm(got) <= math.pi + 1e-12
        np.testing.assert_allclose(so3_exp(got), so3_exp(w), atol=1e-12)


def test_quaternion_round_trip_and_scipy() -> None:
    for w in random_rotvecs(300, seed=11):
        R = so3_exp(w)
        q = quaternion_wxyz_from_matrix(R)
        assert q[0] >= 0.0
        assert np.linalg.norm(q) == pytest.approx(1.0)
        x, y, z, qw = Rotation.from_matrix(R).as_quat()  # scipy is xyzw
        expected = np.array([qw, x, y, z]) * (1 if qw >= 0 else -1)
        np.testing.assert_allclose(q, expected, atol=1e-12)
        np.testing.assert_allclose(matrix_from_quaternion_wxyz(q), R, atol=1e-12)


def test_quaternion_of_half_turns() -> None:
    for axis in np.eye(3):
        R = rotation_about_axis(axis, math.pi)
        q = quaternion_wxyz_from_matrix(R)
        np.testing.assert_allclose(matrix_from_quaternion_wxyz(q), R, atol=1e-12)


def test_matrix_from_quaternion_normalises_and_rejects_zero() -> None:
    np.testing.assert_allclose(matrix_from_quaternion_wxyz([2.0, 0, 0, 0]), np.eye(3))
    with pytest.raises(GeometryError, match="non-zero quaternion"):
        matrix_from_quaternion_wxyz([0, 0, 0, 0])
    with pytest.raises(GeometryError, match=r"shape \(4,\)"):
        matrix_from_quaternion_wxyz([1, 0, 0])


def test_rotation_about_axis_normalises_axis() -> None:
    np.testing.assert_allclose(
        rotation_about_axis([0, 0, 5.0], 0.3), Rotation.from_rotvec([0, 0, 0.3]).as_matrix(), atol=1e-14
    )
    with pytest.raises(GeometryError, match="non-zero rotation axis"):
        rotation_about_axis([0, 0, 0], 1.0)


def test_skew_and_cross3_agree_with_numpy() -> None:
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(50):
        a, b = rng.normal(size=3), rng.normal(size=3)
        np.testing.assert_allclose(cross3(a, b), np.cross(a, b), atol=1e-14)
        np.testing.assert_allclose(skew(a) @ b, np.cross(a, b), atol=1e-14)
    assert cross3((1.0, 0.0, 0.0), [0.0, 1.0, 0.0]).tolist() == [0.0, 0.0, 1.0]


def test_check_rotation_accepts_and_coerces() -> None:
    R = check_rotation(so3_exp([0.1, 0.2, 0.3]).tolist())
    assert isinstance(R, np.ndarray) and R.dtype == float and R.shape == (3, 3)


def test_check_rotation_rejects_wrong_shape_with_message() -> None:
    with pytest.raises(GeometryError, match=r"Expected rotation matrix R with shape \(3, 3\), got array with shape \(4, 4\)"):
        check_rotation(np.eye(4))
    with pytest.raises(GeometryError, match=r"shape \(3, 3\), got array with shape \(3,\)"):
        check_rotation([1.0, 2.0, 3.0], name="R_world_ee")


def test_check_rotation_rejects_nan() -> None:
    R = np.eye(3)
    R[1, 1] = np.nan
    with pytest.raises(GeometryError, match="finite entries, got array with shape"):
        check_rotation(R)


def test_check_rotation_rejects_non_orthonormal_and_reflections() -> None:
    with pytest.raises(GeometryError, match=r"Expected orthonormal rotation matrix R .*deviation 0\.21"):
        check_rotation(np.diag([1.0, 1.0, 1.1]))
    with pytest.raises(GeometryError, match=r"determinant \+1, got -1"):
        check_rotation(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(GeometryError, match="Expected rotation matrix"):
        check_rotation("not a matrix")


def test_geometry_error_is_an_input_error() -> None:
    assert issubclass(GeometryError, InputError)
    assert GeometryError("x").exit_code == 2
