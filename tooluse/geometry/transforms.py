"""Homogeneous transforms (4x4 arrays named ``T_<to>_<from>``).

``T_world_ee`` maps end-effector coordinates to world coordinates
(``p_world = T_world_ee @ p_ee``); compose left to right,
``T_world_tip = T_world_ee @ T_ee_tip``. Scene files give angles in degrees:
:func:`transform_from_xyz_rpy_deg` is the one place that converts them.
"""

from __future__ import annotations

import logging

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tooluse.geometry.exceptions import GeometryError, finite_array
from tooluse.geometry.rotations import check_rotation, matrix_from_rpy, rpy_from_matrix

__all__ = [
    "check_transform",
    "check_vector3",
    "invert_transform",
    "make_transform",
    "pose_vector",
    "rotation",
    "transform_from_xyz_rpy_deg",
    "translation",
]

logger = logging.getLogger(__name__)


def check_vector3(v: ArrayLike, name: str = "p") -> NDArray[np.float64]:
    """Coerce ``v`` to a finite float array of shape (3,), or raise :class:`GeometryError`."""
    return finite_array(v, (3,), "vector", name)


def check_transform(T: ArrayLike, name: str = "T", tolerance: float = 1e-6) -> NDArray[np.float64]:
    """Coerce ``T`` to a float (4, 4) array and check it is a rigid transform.

    Checks the shape, finiteness, the bottom row ``[0, 0, 0, 1]`` and that the
    upper-left block is a rotation (:func:`check_rotation`); raises
    :class:`GeometryError` naming ``name`` and echoing the value.
    """
    arr = finite_array(T, (4, 4), "transform", name)
    if float(np.max(np.abs(arr[3] - (0.0, 0.0, 0.0, 1.0)))) > tolerance:
        raise GeometryError(
            f"Expected transform {name} with bottom row [0, 0, 0, 1], got {arr[3].tolist()}"
        )
    check_rotation(arr[:3, :3], name=f"rotation block of {name}", tolerance=tolerance)
    return arr


def make_transform(R: ArrayLike | None = None, p: ArrayLike | None = None) -> NDArray[np.float64]:
    """The 4x4 transform with rotation ``R`` (default identity) and translation ``p`` (default 0)."""
    T = np.eye(4)
    if R is not None:
        T[:3, :3] = check_rotation(R)
    if p is not None:
        T[:3, 3] = check_vector3(p, "p")
    return T


def invert_transform(T: ArrayLike) -> NDArray[np.float64]:
    """``T⁻¹ = [Rᵀ, -Rᵀ p]`` (exact for rigid transforms; no general matrix inverse)."""
    arr = np.asarray(T, dtype=float)
    Rt = arr[:3, :3].T
    out = np.eye(4)
    out[:3, :3] = Rt
    out[:3, 3] = -(Rt @ arr[:3, 3])
    return out


def transform_from_xyz_rpy_deg(xyz: ArrayLike, rpy_deg: ArrayLike) -> NDArray[np.float64]:
    """The transform of a scene-file pose: position in metres, RPY in degrees."""
    p = check_vector3(xyz, "xyz")
    rpy = check_vector3(rpy_deg, "rpy_deg")
    T = np.eye(4)
    T[:3, :3] = matrix_from_rpy(np.radians(rpy))
    T[:3, 3] = p
    return T


def translation(T: ArrayLike) -> NDArray[np.float64]:
    """The translation ``p`` of ``T`` (a copy, shape (3,))."""
    return np.array(np.asarray(T, dtype=float)[:3, 3])


def rotation(T: ArrayLike) -> NDArray[np.float64]:
    """The rotation block ``R`` of ``T`` (a copy, shape (3, 3))."""
    return np.array(np.asarray(T, dtype=float)[:3, :3])


def pose_vector(T: ArrayLike) -> NDArray[np.float64]:
    """The report's pose 6-vector ``[x, y, z, roll, pitch, yaw]`` (eq. 4 RPY, radians)."""
    arr = np.asarray(T, dtype=float)
    return np.concatenate((arr[:3, 3], rpy_from_matrix(arr[:3, :3])))

