"""Forking a world: a fresh kinematic world of the same scene brought into another world's state.

:meth:`SimWorld.fork <tooluse.sim.world.SimWorld.fork>` builds a new kinematic world
(about 10 ms) and :func:`copy_state` brings it into the source's state (kinematic or
physics), mostly through the facade's own events: obstacles added during the run, moved
blocks, seated screws on their joints at the same turn, every loose object's pose, the
arm's joints, the held object in the hand with the same controlled frame, the tool-screw
couplings, and ``time``. Perception then reads the same facts off both, and every
``T_world`` agrees.

Where the state is a number the source computed once (a grasp's pose in the hand, a
coupling's weld, a seated screw's zero frame, an object's FreeJoint coordinates, a
block's placement), the fork takes it **bit for bit** rather than recomputing it from
poses: from a kinematic source the fork is then the same world, so the same skills give
the same trajectory to the last bit. From a physics source, what the hand holds and the
couplings are taken where they are now (the welds drift a little in dynamics).

The fork shares nothing that steps with its source (only the frozen scene), so running
skills on it never changes the source.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from tooluse.errors import ToolUseError
from tooluse.sim.robot import DartArm

if TYPE_CHECKING:
    from tooluse.sim.world import SimWorld

__all__ = ["copy_state", "fresh_arm"]


def fresh_arm(template: DartArm, source: str) -> DartArm:
    """The arm for a fork: a clone of ``template``, an arm of the same robot whose skeleton no
    grasp changed (the source's kinematic copy: a carrier body is made on the stepped arm
    only), at the robot's joints, instead of parsing the URDF again (the most of a build)."""
    return template.clone(source)


def copy_state(source: SimWorld, target: SimWorld) -> None:
    """Bring ``target``, a freshly built kinematic world of ``source``'s scene, into ``source``'s
    state (see the module doc)."""
    if target.physics or target.time != 0.0 or target.held is not None or target.seated_in:
        raise ToolUseError("a fork's target must be a freshly built kinematic world")
    for name, (size, T_world_obstacle) in source.obstacle_boxes.items():
        target.add_obstacle(name, size, T_world_obstacle)
    _place_blocks(source, target)
    _place_objects(source, target)
    target.arm.set_positions(source.arm.applied_positions())  # (positions() would renew the source's key)
    held, seated = source.held, list(source.seated_in.items())
    if held is not None and held in source.seated_in:  # (a screw seated while held: grasped first)
        _grasp(source, target, held)
    for screw, hole in seated:
        target.seat_screw(screw, hole, source.screws.zero_frame(screw))
        target.screws.set_turn(screw, source.screws.turn_of(screw))
    if held is not None and target.held is None:
        _grasp(source, target, held)
    for (tool, screw), T_tool_screw in source.couplings.kinematic_welds.items():
        if source.physics:  # where the dynamics left them (the weld drifts a little)
            T_tool_screw = np.linalg.inv(source.T_world(tool)) @ source.T_world(screw)
        target.couple(tool, screw, T_tool_screw)
    target.time = source.time
    target.cache.invalidate()


def _place_blocks(source: SimWorld, target: SimWorld) -> None:
    """Each block where the source's is (a move_block edit), its placement copied bit for bit."""
    for block in source.scene.blocks:
        placed = source.body(block.name).getParentJoint().getTransformFromParentBodyNode()
        joint = target.body(block.name).getParentJoint()
        if not np.array_equal(placed.matrix(), joint.getTransformFromParentBodyNode().matrix()):
            joint.setTransformFromParentBodyNode(placed)
    target.screws.forget_zero_frame()
    target.cache.invalidate()


def _place_objects(source: SimWorld, target: SimWorld) -> None:
    """Every screw and tool not seated at the source's FreeJoint coordinates, bit for bit (the
    held one too: with a carrier its own body waits where it was grasped, as in the source)."""
    scene = source.scene
    for name in [s.name for s in scene.screws] + [t.name for t in scene.tools]:
        if name in source.seated_in:
            continue
        target.body(name).getParentJoint().setPositions(source.body(name).getParentJoint().getPositions())
    target.cache.invalidate()


def _grasp(source: SimWorld, target: SimWorld, held: str) -> None:
    """The held object in the target's hand as in the source's, controlling the same frame."""
    if source.physics or source.hand.T_tip_held is None:  # where it is in the hand now
        T_tip_object = np.linalg.inv(source.arm.T_world_tip()) @ source.T_world(held)
    else:
        T_tip_object = source.hand.T_tip_held
    target.grasp(held, T_tip_object)
    for arm in (target.arm, target.copy.arm):
        arm.copy_frame_from(source.arm)
    if source.hand.pose() is not None:  # the pose the last step gave it (vs the carrier's: rounding)
        target.hand.follow(held not in source.seated_in)
