"""Pose interpolation along the straight line and the SO(3) geodesic.

``interpolate_pose(T0, T1, s)``: the position moves linearly, the orientation
along the shortest rotation, ``R(s) = R0 @ so3_exp(s * so3_log(R0ᵀ R1))``. The
same curve written in world coordinates is ``so3_exp(s * w) @ R0`` with
``w = so3_log(R1 R0ᵀ) = R0 so3_log(R0ᵀ R1)``, which is what
:class:`tooluse.motion.paths.LinePath` uses.
"""

from __future__ import annotations

import logging
import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tooluse.geometry.exceptions import GeometryError
from tooluse.geometry.rotations import so3_exp, so3_log

__all__ = ["interpolate_pose"]

logger = logging.getLogger(__name__)


def interpolate_pose(T0: ArrayLike, T1: ArrayLike, s: float) -> NDArray[np.float64]:
    """The pose a fraction ``s`` in [0, 1] of the way from ``T0`` to ``T1``.

    ``s`` outside [0, 1] (beyond a tiny rounding slack) raises :class:`GeometryError`.
    At exactly half a turn apart the geodesic is not unique; :func:`so3_log`
    picks one of the two.
    """
    s = float(s)
    if not (math.isfinite(s) and -1e-12 <= s <= 1.0 + 1e-12):
        raise GeometryError(f"Expected interpolation fraction s in [0, 1], got {s!r}")
    s = min(1.0, max(0.0, s))
    A = np.asarray(T0, dtype=float)
    B = np.asarray(T1, dtype=float)
    R0 = A[:3, :3]
    out = np.eye(4)
    out[:3, :3] = R0 @ so3_exp(s * so3_log(R0.T @ B[:3, :3]))
    out[:3, 3] = (1.0 - s) * A[:3, 3] + s * B[:3, 3]
    return out
