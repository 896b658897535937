"""The geometry layer's scalar kernels: SO(3) exp/log and the pose error on Python floats.

The control loop, the goal selection and the line planner call these once per
step or iteration. For 3-vectors and 3x3 matrices, scalar arithmetic on Python
floats is several times faster than numpy's vectorised routines (whose call
overhead dominates at these sizes). No input is validated here: the public
functions of :mod:`tooluse.geometry.rotations` and :mod:`tooluse.geometry.pose_error`
wrap these kernels, and :func:`~tooluse.geometry.rotations.check_rotation`
validates at the boundaries.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["exp_entries", "log_entries", "pose_error_floats", "pose_error_to_entries"]

#: Below this angle (rad) exp/log use Taylor expansions.
SMALL_ANGLE = 1e-6
#: Below this cosine the log uses the symmetric part (rotation angle near pi).
NEAR_PI_COS = -0.999


def exp_entries(x: float, y: float, z: float) -> tuple[float, ...]:
    """The nine entries (row-major) of ``so3_exp([x, y, z])`` as Python floats."""
    theta2 = x * x + y * y + z * z
    if theta2 < SMALL_ANGLE * SMALL_ANGLE:
        a = 1.0 - theta2 / 6.0  # sin(t)/t
        b = 0.5 - theta2 / 24.0  # (1-cos t)/t^2
    else:
        theta = math.sqrt(theta2)
        a = math.sin(theta) / theta
        b = (1.0 - math.cos(theta)) / theta2
    bxy, bxz, byz = b * x * y, b * x * z, b * y * z
    return (
        1.0 - b * (y * y + z * z), bxy - a * z, bxz + a * y,
        bxy + a * z, 1.0 - b * (x * x + z * z), byz - a * x,
        bxz - a * y, byz + a * x, 1.0 - b * (x * x + y * y),
    )


def log_entries(
    r00: float, r01: float, r02: float,
    r10: float, r11: float, r12: float,
    r20: float, r21: float, r22: float,
) -> tuple[float, float, float]:
    """:func:`~tooluse.geometry.rotations.so3_log` on the nine entries of ``R`` (row-major), as Python floats."""
    vx, vy, vz = r21 - r12, r02 - r20, r10 - r01  # 2 sin(t) a
    c = 0.5 * (r00 + r11 + r22 - 1.0)
    s = 0.5 * math.sqrt(vx * vx + vy * vy + vz * vz)
    theta = math.atan2(s, c)
    if c > NEAR_PI_COS:
        if theta < SMALL_ANGLE:
            k = 0.5 * (1.0 + theta * theta / 6.0)  # t / (2 sin t)
        else:
            k = 0.5 * theta / s
        return (k * vx, k * vy, k * vz)
    # Near pi: a a^T (1 - c) = (R + R^T)/2 - c I; take the largest diagonal's column.
    one_c = 1.0 - c
    d = (r00 - c, r11 - c, r22 - c)
    i = max(range(3), key=d.__getitem__)
    if i == 0:
        col = (d[0], 0.5 * (r01 + r10), 0.5 * (r02 + r20))
    elif i == 1:
        col = (0.5 * (r01 + r10), d[1], 0.5 * (r12 + r21))
    else:
        col = (0.5 * (r02 + r20), 0.5 * (r12 + r21), d[2])
    scale = 1.0 / math.sqrt(max(d[i], 1e-300) * one_c)
    ax, ay, az = col[0] * scale, col[1] * scale, col[2] * scale
    norm = math.sqrt(ax * ax + ay * ay + az * az)
    ax, ay, az = ax / norm, ay / norm, az / norm
    if ax * vx + ay * vy + az * vz < 0.0:  # the sign of sin(t) a
        ax, ay, az = -ax, -ay, -az
    return (theta * ax, theta * ay, theta * az)


def pose_error_floats(T_world_cur: ArrayLike, T_world_goal: ArrayLike) -> tuple[float, ...]:
    """:func:`~tooluse.geometry.pose_error.pose_error` as a tuple of six Python floats (for control loops)."""
    b0, b1, b2, _ = np.asarray(T_world_goal, dtype=float).tolist()
    return pose_error_to_entries(T_world_cur, (*b0, *b1, *b2))


def pose_error_to_entries(T_world_cur: ArrayLike, goal: tuple[float, ...]) -> tuple[float, ...]:
    """:func:`~tooluse.geometry.pose_error.pose_error` to a goal given as the 12 entries of its top three rows (row-major).

    The form :meth:`tooluse.motion.paths.LinePath.pose_entries` returns: a control
    loop then builds no 4x4 array for the reference.
    """
    (a00, a01, a02, ax), (a10, a11, a12, ay), (a20, a21, a22, az), _ = np.asarray(
        T_world_cur, dtype=float
    ).tolist()
    b00, b01, b02, bx, b10, b11, b12, by, b20, b21, b22, bz = goal
    # R = R_goal @ R_cur^T, entry (i, j) = row i of R_goal . row j of R_cur
    wx, wy, wz = log_entries(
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
