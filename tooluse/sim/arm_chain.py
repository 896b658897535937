"""Which joints of a DART skeleton are the arm: the serial chain from a base link to a tip link.

The chain's 1-dof joints (minus locked ones) are the arm's joints, in base-to-tip
order; they are VELOCITY-actuated (exact and kinematic: DART ignores position and
force limits for them, so callers keep ``q`` in range); every other dof of the
skeleton is LOCKED. Every joint gets limit enforcement on (DART leaves it off for
URDF joints).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import dartpy as dart

from tooluse.errors import InputError, UnknownName

__all__ = ["RobotModelError", "arm_chain"]


class RobotModelError(InputError):
    """A robot model file is missing, unreadable, or not a usable arm."""


def arm_chain(
    skeleton: dart.dynamics.Skeleton, base_link: str | None, tip_link: str, locked_joints: Sequence[str], source: str,
) -> tuple[Any, list[Any], set[str]]:
    """(tip body, movable joints base to tip, locked joint names) of the chain from
    ``base_link`` (default: the root) to ``tip_link``; sets the actuators (see the module doc).

    Raises UnknownName (link or joint) and RobotModelError (no such chain, a multi-dof
    joint on it, no movable joint); ``source`` names the model in the messages.
    """
    links = [skeleton.getBodyNode(i).getName() for i in range(skeleton.getNumBodyNodes())]
    tip = skeleton.getBodyNode(tip_link)
    if tip is None:
        raise UnknownName("link", tip_link, links, where=source)
    if base_link is None:
        base = skeleton.getRootBodyNode()
    else:
        base = skeleton.getBodyNode(base_link)
        if base is None:
            raise UnknownName("link", base_link, links, where=source)
    base_name = base.getName()

    all_joints = [skeleton.getJoint(i) for i in range(skeleton.getNumJoints())]
    joint_names = [j.getName() for j in all_joints]
    locked = {locked_joints} if isinstance(locked_joints, str) else set(locked_joints)
    for name in locked:
        if name not in joint_names:
            raise UnknownName("joint", name, joint_names, where=source)

    chain = []
    body = tip
    while body is not None and body.getName() != base_name:
        chain.append(body.getParentJoint())
        body = body.getParentBodyNode()
    if body is None:
        raise RobotModelError(
            f"{source}: tip link '{tip_link}' is not below base link '{base_name}'"
        )
    chain.reverse()
    for joint in chain:
        if joint.getNumDofs() > 1:
            raise RobotModelError(
                f"{source}: joint '{joint.getName()}' has {joint.getNumDofs()} dofs; "
                f"an arm chain may only hold 1-dof and fixed joints"
            )
    movable = [j for j in chain if j.getNumDofs() == 1 and j.getName() not in locked]
    if not movable:
        raise RobotModelError(
            f"{source}: no movable joint between '{base_name}' and '{tip_link}'"
        )
    movable_names = {j.getName() for j in movable}
    for joint in all_joints:
        joint.setLimitEnforcement(True)
        if joint.getNumDofs() > 0:
            joint.setActuatorType(
                dart.dynamics.ActuatorType.VELOCITY
                if joint.getName() in movable_names
                else dart.dynamics.ActuatorType.LOCKED
            )
    return tip, movable, locked
