"""The kinematic copy of the arm: goal selection and dry runs, never stepped by a World.

A second DartArm on a clone of the arm's skeleton (``forward``/``jacobian`` set
its joints, so they must not run on the arm a World steps), with its own
collision check against the same world bodies. The grasp sets its controlled
frame with the arm's (tooluse.sim.grasp).
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

import numpy as np

from tooluse.sim.bodies import iso
from tooluse.sim.collision import CollisionMonitor, Contact
from tooluse.sim.robot import DartArm

__all__ = ["KinematicCopy"]


class KinematicCopy:
    """The arm's kinematic copy and its collision check (``monitor``)."""

    def __init__(self, arm: DartArm, world_bodies: Iterable[Any], filtered: bool) -> None:
        self._source = arm
        self.arm: DartArm = arm.kinematic_copy()
        self.monitor = CollisionMonitor(self.arm.bodies(), world_bodies, filtered)

    def at(self, q: np.ndarray) -> DartArm:
        """The copy, at joint positions ``q``."""
        self.arm.set_positions(q)
        return self.arm

    def path_collision(self, qs: Iterable[np.ndarray], allowed: Iterable[frozenset[str]],
                       held: tuple[Any, np.ndarray] | None = None) -> Contact | None:
        """The deepest contact (not in ``allowed``) of the copy at any of the configurations
        ``qs``; ``held``: (FreeJoint, T_world) of the object the arm holds, carried along as
        the arm holds it and put back at that pose afterwards."""
        if held is not None:
            joint, T_world_held = held
            T_tip_held = np.linalg.inv(self._source.T_world_tip()) @ T_world_held
            saved = joint.getPositions()  # (put back bit for bit: a transform round trip is not)
        worst: Contact | None = None
        try:
            for q in qs:
                self.arm.set_positions(q)
                if held is not None:
                    joint.setTransform(iso(self.arm.T_world_tip() @ T_tip_held))
                hits = self.monitor.check(allowed)
                if hits:
                    worst = max(hits, key=lambda h: h.depth)
                    break
        finally:
            if held is not None:
                joint.setPositions(saved)
        return worst
