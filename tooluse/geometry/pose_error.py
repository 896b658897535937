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

from tooluse.geometry._kernels import pose_error_floats
from tooluse.geometry.exceptions import GeometryError, describe_array
from tooluse.geometry.rotations import so3_log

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
    return np.array(pose_error_floats(T_world_cur, T_world_goal))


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
