"""The kinematic copy of the arm: goal selection and dry runs, never stepped by a World.

A second DartArm on a clone of the arm's skeleton (``forward``/``jacobian`` set
its joints, so they must not run on the arm a World steps), with its own
collision check against the same world bodies. The grasp sets its controlled
frame with the arm's (tooluse.sim.grasp).
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from tooluse.sim.bodies import iso
from tooluse.sim.collision import CollisionMonitor, Contact
from tooluse.sim.robot import DartArm

__all__ = ["KinematicCopy"]


class KinematicCopy:
    """The arm's kinematic copy and its collision check (``monitor``)."""

    def __init__(self, arm: DartArm, world_bodies: Iterable, filtered: bool) -> None:  # type: ignore[type-arg]
        self.arm: DartArm = arm.kinematic_copy()
        self.monitor = CollisionMonitor(self.arm.bodies(), world_bodies, filtered)

    def at(self, q: np.ndarray) -> DartArm:
        """The copy, at joint positions ``q``."""
        self.arm.set_positions(q)
        return self.arm

    def path_collision(self, qs, allowed, held_joint=None, T_world_held=None, T_tip_held=None) -> Contact | None:  # type: ignore[no-untyped-def]
        """The deepest contact (not in ``allowed``) of the copy at any of the configurations
        ``qs``, carrying the object whose FreeJoint is ``held_joint`` (``None``: nothing) at
        ``T_tip_held`` from the tip; the object is put at ``T_world_held`` afterwards."""
        worst: Contact | None = None
        try:
            for q in qs:
                self.arm.set_positions(q)
                if held_joint is not None:
                    held_joint.setTransform(iso(self.arm.T_world_tip() @ T_tip_held))
                hits = self.monitor.check(allowed)
                if hits:
                    worst = max(hits, key=lambda h: h.depth)
                    break
        finally:
            if held_joint is not None:
                held_joint.setTransform(iso(T_world_held))
        return worst
