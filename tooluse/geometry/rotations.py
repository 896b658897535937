"""Rotations: RPY (the report's eq. 4), SO(3) exp/log, quaternions, checkers.

Conventions (DEVELOPERS.md): ``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)`` (extrinsic
x-y-z, scipy ``Rotation.from_euler("xyz", [roll, pitch, yaw])``), extracted as
``roll = atan2(R21, R22)``, ``pitch = -asin(R20)``, ``yaw = atan2(R10, R00)``.
Quaternions are ``[w, x, y, z]``.

The hot-path functions (:func:`so3_exp`, :func:`so3_log`, :func:`cross3`) do
their scalar work on Python floats: for 3-vectors this is several times faster
than numpy's vectorised routines (``np.cross`` costs ~25 µs). They do not
validate their inputs; :func:`check_rotation` does, at the boundaries.
"""

from __future__ import annotations

import logging
import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tooluse.geometry._kernels import exp_entries, log_entries
from tooluse.geometry.exceptions import GeometryError, describe_array, finite_array

__all__ = [
    "check_rotation",
    "cross3",
    "matrix_from_quaternion_wxyz",
    "matrix_from_rpy",
    "quaternion_wxyz_from_matrix",
    "rotation_about_axis",
    "rpy_from_matrix",
    "skew",
    "so3_exp",
    "so3_log",
]

logger = logging.getLogger(__name__)

def check_rotation(R: ArrayLike, name: str = "R", tolerance: float = 1e-6) -> NDArray[np.float64]:
    """Coerce ``R`` to a float (3, 3) array and check it is a proper rotation.

    Raises :class:`GeometryError` naming ``name`` and echoing the received value
    when the shape is wrong, an entry is not finite, ``R Rᵀ`` differs from the
    identity by more than ``tolerance`` or ``det R`` is not +1.
    """
    arr = finite_array(R, (3, 3), "rotation matrix", name)
    deviation = float(np.max(np.abs(arr @ arr.T - np.eye(3))))
    if deviation > tolerance:
        raise GeometryError(
            f"Expected orthonormal rotation matrix {name} (|R R^T - I| <= {tolerance:g}), "
            f"got deviation {deviation:.3g} for {describe_array(arr)}"
        )
    det = float(np.linalg.det(arr))
    if abs(det - 1.0) > 10.0 * tolerance:
        raise GeometryError(
            f"Expected rotation matrix {name} with determinant +1, got {det:.6g} "
            f"for {describe_array(arr)}"
        )
    return arr


def skew(v: ArrayLike) -> NDArray[np.float64]:
    """The cross-product matrix ``[v]x`` with ``skew(a) @ b == a x b``."""
    x, y, z = np.asarray(v, dtype=float).reshape(3).tolist()
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def cross3(a: ArrayLike, b: ArrayLike) -> NDArray[np.float64]:
    """``a x b`` for 3-vectors, written out (about 20x faster than ``np.cross``)."""
    va: Any = a.tolist() if isinstance(a, np.ndarray) else a  # three numbers either way
    vb: Any = b.tolist() if isinstance(b, np.ndarray) else b
    a0, a1, a2 = va
    b0, b1, b2 = vb
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], dtype=np.float64)


def _exp_floats(x: float, y: float, z: float) -> NDArray[np.float64]:
    return np.array(exp_entries(x, y, z)).reshape(3, 3)


def so3_exp(w: ArrayLike) -> NDArray[np.float64]:
    """Rodrigues' formula: the rotation by ``|w|`` rad about ``w / |w|``."""
    vw: Any = w.tolist() if isinstance(w, np.ndarray) else w  # three numbers either way
    x, y, z = vw
    return _exp_floats(float(x), float(y), float(z))


def so3_log(R: ArrayLike) -> NDArray[np.float64]:
    """The rotation vector ``w`` (axis times angle in [0, pi]) with ``so3_exp(w) == R``.

    Robust everywhere: the angle comes from ``atan2(sin, cos)`` (well conditioned
    at 0 and pi), small angles use a Taylor expansion, and near pi the axis is
    read from the symmetric part ``(R + Rᵀ)/2 - cos(t) I = (1 - cos t) a aᵀ``.
    """
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = np.asarray(R, dtype=float).tolist()
    return np.array(log_entries(r00, r01, r02, r10, r11, r12, r20, r21, r22))


def rotation_about_axis(axis: ArrayLike, angle: float) -> NDArray[np.float64]:
    """The rotation by ``angle`` rad about ``axis`` (normalised; must be non-zero)."""
    a = np.asarray(axis, dtype=float).reshape(-1)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise GeometryError(f"Expected finite axis with shape (3,), got {describe_array(axis)}")
    n = math.sqrt(float(a @ a))
    if n < 1e-12:
        raise GeometryError(f"Expected non-zero rotation axis, got {describe_array(axis)}")
    if not math.isfinite(angle):
        raise GeometryError(f"Expected finite rotation angle, got {angle!r}")
    f = float(angle) / n
    return _exp_floats(float(a[0]) * f, float(a[1]) * f, float(a[2]) * f)


def matrix_from_rpy(rpy: ArrayLike) -> NDArray[np.float64]:
    """``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)`` from ``[roll, pitch, yaw]`` (rad)."""
    roll, pitch, yaw = np.asarray(rpy, dtype=float).reshape(3).tolist()
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def rpy_from_matrix(R: ArrayLike) -> NDArray[np.float64]:
    """``[roll, pitch, yaw]`` of ``R`` (eq. 4); pitch in [-pi/2, pi/2].

    At the gimbal lock (``|R20| = 1``) roll and yaw are not separable; the
    formulas then still return a valid pair (``atan2`` of tiny numbers).
    """
    m = np.asarray(R, dtype=float)
    roll = math.atan2(m[2, 1], m[2, 2])
    pitch = -math.asin(min(1.0, max(-1.0, float(m[2, 0]))))
    yaw = math.atan2(m[1, 0], m[0, 0])
    return np.array([roll, pitch, yaw])


def quaternion_wxyz_from_matrix(R: ArrayLike) -> NDArray[np.float64]:
    """Unit quaternion ``[w, x, y, z]`` of ``R`` (Shepperd's method), with ``w >= 0``."""
    (m00, m01, m02), (m10, m11, m12), (m20, m21, m22) = np.asarray(R, dtype=float).tolist()
    tr = m00 + m11 + m22
    if tr >= max(m00, m11, m22):
        s = 2.0 * math.sqrt(max(1.0 + tr, 0.0))
        q = (0.25 * s, (m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s)
    elif m00 >= m11 and m00 >= m22:
        s = 2.0 * math.sqrt(max(1.0 + m00 - m11 - m22, 0.0))
        q = ((m21 - m12) / s, 0.25 * s, (m01 + m10) / s, (m02 + m20) / s)
    elif m11 >= m22:
        s = 2.0 * math.sqrt(max(1.0 + m11 - m00 - m22, 0.0))
        q = ((m02 - m20) / s, (m01 + m10) / s, 0.25 * s, (m12 + m21) / s)
    else:
        s = 2.0 * math.sqrt(max(1.0 + m22 - m00 - m11, 0.0))
        q = ((m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s, 0.25 * s)
    out = np.array(q)
    out /= math.sqrt(float(out @ out))
    if out[0] < 0.0:
        out = -out
    return out


def matrix_from_quaternion_wxyz(q: ArrayLike) -> NDArray[np.float64]:
    """Rotation matrix of the quaternion ``[w, x, y, z]`` (normalised first)."""
    arr = np.asarray(q, dtype=float).reshape(-1)
    if arr.shape != (4,) or not np.all(np.isfinite(arr)):
        raise GeometryError(
            f"Expected finite quaternion [w, x, y, z] with shape (4,), got {describe_array(q)}"
        )
    n = math.sqrt(float(arr @ arr))
    if n < 1e-12:
        raise GeometryError(f"Expected non-zero quaternion, got {describe_array(q)}")
    w, x, y, z = (arr / n).tolist()
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )
