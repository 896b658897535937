"""The kinematic model the motion layer controls (a structural protocol).

A model is anything with the attributes and methods below; the DART-backed arm
in :mod:`tooluse.sim` implements it, and ``tests/motion/toy_arm.py`` is a pure
numpy implementation for tests. The motion layer never imports a simulator.

Conventions: ``forward(q)`` returns ``T_world_frame`` (4x4) of the controlled
frame (flange, TCP, or the tip of a grasped tool); ``jacobian(q)`` is the (6, n)
geometric Jacobian of that frame, **linear rows first**, world coordinates,
taken at the frame's origin, so ``V = J(q) @ qdot`` is the frame's twist.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

__all__ = ["KinematicModel"]


@runtime_checkable
class KinematicModel(Protocol):
    """Forward kinematics, Jacobian and limits of one controlled frame."""

    #: Number of actuated joints ``n``.
    n_dofs: int
    #: Joint names, in the order of ``q`` (used in error messages).
    joint_names: tuple[str, ...]
    #: Lower joint position limits (rad), shape (n,).
    lower: NDArray[np.float64]
    #: Upper joint position limits (rad), shape (n,).
    upper: NDArray[np.float64]
    #: Joint speed limits (rad/s, positive), shape (n,).
    velocity_limits: NDArray[np.float64]
    #: Name of the controlled frame (used in error messages).
    frame_name: str

    def forward(self, q: NDArray[np.float64]) -> NDArray[np.float64]:
        """``T_world_frame`` at joint positions ``q`` (4x4)."""
        ...

    def jacobian(self, q: NDArray[np.float64]) -> NDArray[np.float64]:
        """Geometric Jacobian (6, n), linear rows first, world frame, at the frame origin."""
        ...
