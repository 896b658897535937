"""Pose errors: the quantity resolved-rate feedback drives to zero.

``pose_error(T_world_cur, T_world_goal) = [p_goal - p_cur, log(R_goal R_curᵀ)]``
(DEVELOPERS.md): world frame, linear first, so ``V = K e`` moves the current
pose toward the goal. The rotation part is the world-frame rotation vector that
takes ``R_cur`` to ``R_goal``: ``so3_exp(e[3:]) @ R_cur == R_goal``.

:func:`pose_error` runs once per control step and does no validation.

For convenience this module also re-exports :class:`GeometryError` (defined in
:mod:`tooluse.geometry.exceptions` to keep the import graph acyclic).
"""

from __future__ import annotations

import logging
import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tooluse.geometry.exceptions import GeometryError, describe_array
from tooluse.geometry.rotations import _log_floats, so3_log

__all__ = [
    "GeometryError",
    "axis_angle_between",
    "orientation_error",
    "pose_error",
    "position_error",
]

logger = logging.getLogger(__name__)


def pose_error(T_world_cur: ArrayLike, T_world_goal: ArrayLike) -> NDArray[np.float64]:
    """``[p_goal - p_cur, so3_log(R_goal @ R_curᵀ)]`` (shape (6,), world frame, linear first)."""
    return np.array(_pose_error_floats(T_world_cur, T_world_goal))


def _pose_error_floats(T_world_cur: ArrayLike, T_world_goal: ArrayLike) -> tuple[float, ...]:
    """:func:`pose_error` as a tuple of six Python floats (for control loops)."""
    b0, b1, b2, _ = np.asarray(T_world_goal, dtype=float).tolist()
    return _pose_error_to(T_world_cur, (*b0, *b1, *b2))


def _pose_error_to(T_world_cur: ArrayLike, goal: tuple[float, ...]) -> tuple[float, ...]:
    """:func:`pose_error` to a goal given as the 12 entries of its top three rows (row-major).

    The form :meth:`tooluse.motion.paths.LinePath.pose_entries` returns: a control
    loop then builds no 4x4 array for the reference.
    """
    (a00, a01, a02, ax), (a10, a11, a12, ay), (a20, a21, a22, az), _ = np.asarray(
        T_world_cur, dtype=float
    ).tolist()
    b00, b01, b02, bx, b10, b11, b12, by, b20, b21, b22, bz = goal
    # R = R_goal @ R_cur^T, entry (i, j) = row i of R_goal . row j of R_cur
    wx, wy, wz = _log_floats(
        b00 * a00 + b01 * a01 + b02 * a02,
        b00 * a10 + b01 * a11 + b02 * a12,
        b00 * a20 + b01 * a21 + b02 * a22,
        b10 * a00 + b11 * a01 + b12 * a02,
        b10 * a10 + b11 * a11 + b12 * a12,
        b10 * a20 + b11 * a21 + b12 * a22,
        b20 * a00 + b21 * a01 + b22 * a02,
        b20 * a10 + b21 * a11 + b22 * a12,
        b20 * a20 + b21 * a21 + b22 * a22,
    )
    return (bx - ax, by - ay, bz - az, wx, wy, wz)


def position_error(T1: ArrayLike, T2: ArrayLike) -> float:
    """Distance (m) between the origins of ``T1`` and ``T2``."""
    d = np.asarray(T2, dtype=float)[:3, 3] - np.asarray(T1, dtype=float)[:3, 3]
    return math.sqrt(float(d @ d))


def orientation_error(T1: ArrayLike, T2: ArrayLike) -> float:
    """Angle (rad, in [0, pi]) of the relative rotation ``R1ᵀ R2``."""
    R1 = np.asarray(T1, dtype=float)[:3, :3]
    R2 = np.asarray(T2, dtype=float)[:3, :3]
    w = so3_log(R1.T @ R2)
    return math.sqrt(float(w @ w))


def axis_angle_between(a: ArrayLike, b: ArrayLike) -> float:
    """Angle (rad, in [0, pi]) between the directions ``a`` and ``b``.

    The vectors are normalised first (zero vectors raise :class:`GeometryError`);
    ``atan2(|a x b|, a . b)`` stays accurate near 0 and pi where ``acos`` does not.
    """
    u = np.asarray(a, dtype=float).reshape(-1)
    v = np.asarray(b, dtype=float).reshape(-1)
    if u.shape != (3,) or v.shape != (3,):
        raise GeometryError(
            f"Expected two vectors with shape (3,), got {describe_array(a)} and {describe_array(b)}"
        )
    nu, nv = math.sqrt(float(u @ u)), math.sqrt(float(v @ v))
    if not (nu > 1e-12 and nv > 1e-12) or not (math.isfinite(nu) and math.isfinite(nv)):
        raise GeometryError(
            f"Expected non-zero finite directions, got {describe_array(a)} and {describe_array(b)}"
        )
    u0, u1, u2 = (u / nu).tolist()
    v0, v1, v2 = (v / nv).tolist()
    cx, cy, cz = u1 * v2 - u2 * v1, u2 * v0 - u0 * v2, u0 * v1 - u1 * v0
    return math.atan2(math.sqrt(cx * cx + cy * cy + cz * cz), u0 * v0 + u1 * v1 + u2 * v2)
