"""A pure-numpy Schunk LWA-4D (7-DOF) implementing the KinematicModel protocol.

Kinematics of the 2015 ROS description (schunk_description), as in worlds/robots/lwa4d.urdf: each
joint is a fixed origin transform (xyz, rpy; URDF rpy = Rz(y) Ry(p) Rx(r)) then a
rotation about its local +z; the flange is 0.0824 m beyond joint 7. An optional
``T_flange_frame`` moves the controlled frame (e.g. to the tip of a held tool).
The Jacobian is the analytic geometric one (linear rows first, world frame, at
the controlled frame's origin): column i is ``[z_i x (p - o_i), z_i]``.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tooluse.geometry import make_transform, matrix_from_rpy

HALF_PI = math.pi / 2.0

#: (origin xyz, origin rpy, limit, velocity) of joints 1..7.
LWA4D_JOINTS: tuple[tuple[tuple[float, float, float], tuple[float, float, float], float, float], ...] = (
    ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), 3.1216, 0.43633),
    ((0.0, 0.0, 0.240), (-HALF_PI, -HALF_PI, 0.0), 2.12, 0.43633),
    ((0.0, 0.0, 0.0), (HALF_PI, 0.0, HALF_PI), 3.1216, 0.4189),
    ((0.0, 0.0, 0.328), (-HALF_PI, -HALF_PI, 0.0), 2.16, 0.4189),
    ((0.0, 0.0, 0.0), (HALF_PI, 0.0, HALF_PI), 3.1216, 0.43633),
    ((0.0, 0.0, 0.323), (-HALF_PI, -HALF_PI, 0.0), 2.07, 1.2566),
    ((0.0, 0.0, 0.0), (HALF_PI, 0.0, HALF_PI), 2.94, 1.2566),
)
FLANGE_OFFSET = 0.0824


class ToyArm:
    """LWA-4D forward kinematics and geometric Jacobian in numpy."""

    def __init__(
        self,
        T_world_base: ArrayLike | None = None,
        T_flange_frame: ArrayLike | None = None,
        frame_name: str = "lwa4d_flange",
    ) -> None:
        self.n_dofs = 7
        self.joint_names = tuple(f"arm_{i}_joint" for i in range(1, 8))
        self.lower = np.array([-j[2] for j in LWA4D_JOINTS])
        self.upper = np.array([j[2] for j in LWA4D_JOINTS])
        self.velocity_limits = np.array([j[3] for j in LWA4D_JOINTS])
        self.frame_name = frame_name
        self.T_world_base = np.eye(4) if T_world_base is None else np.array(T_world_base, float)
        flange = make_transform(p=(0.0, 0.0, FLANGE_OFFSET))
        tool = np.eye(4) if T_flange_frame is None else np.asarray(T_flange_frame, float)
        self.T_link7_frame = flange @ tool
        self._origins = [make_transform(matrix_from_rpy(rpy), xyz) for xyz, rpy, _, _ in LWA4D_JOINTS]
        self._cache_q: NDArray[np.float64] | None = None
        self._cache: tuple[NDArray[np.float64], NDArray[np.float64]] | None = None
        self.forward_calls = 0
        self.jacobian_calls = 0

    def _chain(self, q: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """(T_world_frame, 6x7 Jacobian) at q, cached for the last q."""
        if self._cache_q is not None and np.array_equal(q, self._cache_q):
            assert self._cache is not None
            return self._cache
        T = self.T_world_base.copy()
        axes = np.empty((7, 3))
        points = np.empty((7, 3))
        for i, (origin, qi) in enumerate(zip(self._origins, q.tolist())):
            T = T @ origin
            axes[i] = T[:3, 2]
            points[i] = T[:3, 3]
            c, s = math.cos(qi), math.sin(qi)
            rz = np.array([[c, -s, 0.0, 0.0], [s, c, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]])
            T = T @ rz
        T = T @ self.T_link7_frame
        r = T[:3, 3] - points
        J = np.empty((6, 7))
        J[0] = axes[:, 1] * r[:, 2] - axes[:, 2] * r[:, 1]
        J[1] = axes[:, 2] * r[:, 0] - axes[:, 0] * r[:, 2]
        J[2] = axes[:, 0] * r[:, 1] - axes[:, 1] * r[:, 0]
        J[3:] = axes.T
        self._cache_q = q.copy()
        self._cache = (T, J)
        return T, J

    def forward(self, q: ArrayLike) -> NDArray[np.float64]:
        self.forward_calls += 1
        return self._chain(np.asarray(q, dtype=float))[0].copy()

    def jacobian(self, q: ArrayLike) -> NDArray[np.float64]:
        self.jacobian_calls += 1
        return self._chain(np.asarray(q, dtype=float))[1].copy()


#: A comfortable, non-singular configuration (elbow and wrist bent).
Q_READY = np.array([0.3, 0.6, -0.2, 1.2, 0.1, 0.9, 0.2])
