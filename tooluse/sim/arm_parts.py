"""Which bodies of an arm's skeleton play which part: the base on the table, the hand.

Both come from the skeleton's structure alone (joint types and the arm's chain), so
they hold for any URDF arm: a world uses the base to allow its contact with the
table, and the hand to expand ``<hand>`` in the contact pairs a skill allows.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tooluse.sim.robot import DartArm

__all__ = ["base_body_names", "hand_body_names"]


def base_body_names(arm: DartArm) -> list[str]:
    """Bodies that stand on the table: the root and, when the first joint turns about
    the vertical (a base yaw joint, as on most arms), the link it turns: neither can
    be moved into the table, so their contact with it is not a collision."""
    root = arm.skeleton.getRootBodyNode()
    names = [root.getName()]
    first = arm.skeleton.getJoint(arm.joint_names[0])
    axis = first.getChildBodyNode().getWorldTransform().rotation() @ np.asarray(first.getAxis())
    parent = first.getParentBodyNode()
    if parent is not None and parent.getName() == root.getName() and abs(axis[2]) > 0.999:
        names.append(first.getChildBodyNode().getName())
    return names


def hand_body_names(arm: DartArm) -> frozenset[str]:
    """The tip body and every body attached to it by fixed or locked joints (fingers)."""
    arm_joints = set(arm.joint_names)

    def rigid(joint: Any) -> bool:
        return joint.getNumDofs() == 0 or joint.getName() not in arm_joints

    bn = arm.tip_body
    names = {bn.getName()}
    while bn.getParentJoint() is not None and rigid(bn.getParentJoint()):
        parent = bn.getParentBodyNode()
        if parent is None:
            break
        names.add(parent.getName())
        bn = parent
    # children of that rigid group (fingers)
    frontier = [bn]
    while frontier:
        cur = frontier.pop()
        for i in range(cur.getNumChildBodyNodes()):
            child = cur.getChildBodyNode(i)
            if rigid(child.getParentJoint()):
                names.add(child.getName())
                frontier.append(child)
    return frozenset(names)
