"""How far frames are from a straight Cartesian line: the check that a motion stayed on it.

The line from ``T_start`` to ``T_goal`` is the set of poses
``L(s) = (p0 + s (p1 − p0), exp(s ω) R0)``, ``s ∈ [0, 1]``, ``ω = log(R1 R0ᵀ)``
(position on the segment, orientation on the SO(3) geodesic, both at the same
``s``: what :class:`~tooluse.motion.paths.LinePath` follows). The deviation of a
pose ``T`` is taken at the ``s`` that minimises the scaled distance
``(‖p − p(s)‖ / position_scale)² + (angle(R, R(s)) / rotation_scale)²``: a pose
off the segment, or with an orientation the line never has at that point,
counts as off the line, whatever its timing. ``s`` is found on a grid of
``grid`` points and refined on a finer grid around the best one (vectorised
over all poses at once); the error of that search is below
``1 / (grid · refine)`` of the line's length and angle.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tooluse.geometry import check_transform, so3_log
from tooluse.motion import MotionInputError

__all__ = ["LineDeviation", "line_deviation"]


class LineDeviation(NamedTuple):
    """Per pose: the distance to the line and the orientation error there (same ``s``)."""

    position_m: NDArray[np.float64]
    orientation_rad: NDArray[np.float64]
    s: NDArray[np.float64]
    """The line parameter in [0, 1] where each pose is closest (scaled distance)."""


def _rotations(R0: NDArray[np.float64], w: NDArray[np.float64], s: NDArray[np.float64]) -> NDArray[np.float64]:
    """``exp(s ω) R0`` for every ``s`` (Rodrigues, vectorised), shape ``s.shape + (3, 3)``."""
    theta = float(np.linalg.norm(w))
    if theta < 1e-12:
        return np.broadcast_to(R0, s.shape + (3, 3)).copy()
    k = w / theta
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    a = (s * theta)[..., None, None]
    E = np.eye(3) + np.sin(a) * K + (1.0 - np.cos(a)) * (K @ K)
    return E @ R0


def _scaled(P, R, p0, dp, R0, w, s, ps, rs):  # type: ignore[no-untyped-def]
    """(scaled distance, position distance, angle) of every pose to L(s); ``s`` is (N, G)."""
    pos = np.linalg.norm(P[:, None, :] - (p0 + s[..., None] * dp), axis=-1)
    Rs = _rotations(R0, w, s)
    cos = 0.5 * (np.einsum("nij,ngij->ng", R, Rs) - 1.0)
    ang = np.arccos(np.clip(cos, -1.0, 1.0))
    return (pos / ps) ** 2 + (ang / rs) ** 2, pos, ang


def line_deviation(
    T_start: ArrayLike,
    T_goal: ArrayLike,
    T_world_frames: ArrayLike,
    position_scale: float = 1e-3,
    rotation_scale: float = 1e-2,
    grid: int = 101,
    refine: int = 41,
) -> LineDeviation:
    """Deviation of each pose of ``T_world_frames`` (N, 4, 4) from the line (module docstring).

    ``position_scale`` (m) and ``rotation_scale`` (rad) weigh the two parts when
    choosing the closest ``s``: use the tolerances a motion is judged by.
    """
    T0 = check_transform(T_start, "T_start")
    T1 = check_transform(T_goal, "T_goal")
    T = np.asarray(T_world_frames, dtype=float)
    if T.ndim != 3 or T.shape[1:] != (4, 4) or not np.all(np.isfinite(T)):
        raise MotionInputError(f"line_deviation: expected finite poses of shape (N, 4, 4), got {T.shape}")
    if not (position_scale > 0 and rotation_scale > 0 and grid >= 2 and refine >= 2):
        raise MotionInputError(
            f"line_deviation: expected positive scales and grids of at least 2 points, got "
            f"{position_scale!r}, {rotation_scale!r}, {grid!r}, {refine!r}"
        )
    p0, dp = T0[:3, 3], T1[:3, 3] - T0[:3, 3]
    R0 = T0[:3, :3]
    w = so3_log(T1[:3, :3] @ R0.T)
    P, R = T[:, :3, 3], T[:, :3, :3]
    n = T.shape[0]
    coarse = np.broadcast_to(np.linspace(0.0, 1.0, grid), (n, grid))
    d, _, _ = _scaled(P, R, p0, dp, R0, w, coarse, position_scale, rotation_scale)
    best = coarse[np.arange(n), np.argmin(d, axis=1)]
    h = 1.0 / (grid - 1)
    fine = np.clip(best[:, None] + np.linspace(-h, h, refine)[None, :], 0.0, 1.0)
    d, pos, ang = _scaled(P, R, p0, dp, R0, w, fine, position_scale, rotation_scale)
    j = np.argmin(d, axis=1)
    rows = np.arange(n)
    return LineDeviation(pos[rows, j], ang[rows, j], fine[rows, j])
