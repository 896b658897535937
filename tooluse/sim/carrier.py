"""Kinematic grasps: the held object's shapes ride on a body of the arm's own skeleton.

In kinematic mode a grasp is a *kinematic weld*: the object keeps its pose in the
hand. Moving the object's own FreeJoint to that pose at every control step costs
a pose conversion and a DART call per step; instead, while it is held, a body of
the arm's skeleton, welded to the tip at the grasp's relative pose and named like
the object, carries copies of the object's collision shapes. DART's forward
kinematics then moves them with the arm, the collision checks see them on the
robot side under the object's name, and the object's own body is set once, to
where the hand leaves it, at release.

A carrier body is made at an object's first grasp and kept (with no shapes while
the object is not held): dartpy 6.20 cannot remove a BodyNode from a skeleton.
"""

from __future__ import annotations

import logging
from typing import Any

import dartpy as dart
import numpy as np

from tooluse.sim.bodies import iso, remove_shape_nodes
from tooluse.sim.robot import DartArm

__all__ = ["Carriers"]

log = logging.getLogger(__name__)


class Carriers:
    """The carrier bodies of one arm, one per object name."""

    def __init__(self, arm: DartArm) -> None:
        self._arm = arm
        self._bodies: dict[str, dart.dynamics.BodyNode] = {}

    def attach(self, name: str, body: dart.dynamics.BodyNode, T_tip_object: np.ndarray) -> Any:
        """The carrier of ``name`` with copies of ``body``'s collision shapes at ``T_tip_object``.

        ``None`` when the arm's skeleton already has a body of that name (the
        collision checks name bodies: the object is then moved step by step).
        """
        carrier = self._bodies.get(name)
        if carrier is None:
            skel = self._arm.skeleton
            if any(skel.getBodyNode(i).getName() == name for i in range(skel.getNumBodyNodes())):
                log.debug("the arm has a body named %r: %s is not carried", name, name)
                return None
            _, carrier = skel.createWeldJointAndBodyNodePair(self._arm.tip_body)
            carrier.setName(name)
            self._bodies[name] = carrier
        carrier.getParentJoint().setTransformFromParentBodyNode(iso(T_tip_object))
        for i in range(body.getNumShapeNodes()):
            shape_node = body.getShapeNode(i)
            if shape_node.hasCollisionAspect():
                copy = carrier.createShapeNode(shape_node.getShape())
                copy.setRelativeTransform(shape_node.getRelativeTransform())
                copy.createCollisionAspect()
                del copy  # no ShapeFrame handle may outlive this call (dartpy exit crash)
            del shape_node
        return carrier

    def detach(self, name: str) -> None:
        """The carrier of ``name`` gives up its shapes (take it off the collision checks first)."""
        remove_shape_nodes(self._bodies[name])
