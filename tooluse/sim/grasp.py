"""The hand's grasp: the held object, its weld to the hand, its carrier, the controlled frame.

One owner for everything a grasp changes:

- the **held object** and its pose in the hand (``T_tip_held``, the tip body's
  frame to the object's);
- the **hand weld**: a WeldJointConstraint in physics mode; in kinematic mode a
  *kinematic weld*, the object keeping its pose in the hand, its shapes riding
  on a carrier body of the arm (tooluse.sim.carrier);
- the **controlled frame**: while an object is held, the arm and its kinematic
  copy control the object's tip (the scene's tip frame of the screw or tool),
  else the hand's TCP.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import dartpy as dart
import numpy as np

from tooluse.errors import ToolUseError
from tooluse.scene import Scene
from tooluse.sim.bodies import iso
from tooluse.sim.carrier import Carriers
from tooluse.sim.collision import CollisionMonitor
from tooluse.sim.kinematic_copy import KinematicCopy
from tooluse.sim.robot import DartArm

__all__ = ["Grasp", "T_object_tip"]


def T_object_tip(scene: Scene, name: str) -> np.ndarray:
    """The tip frame of a screw or a tool, in the object's frame."""
    if any(s.name == name for s in scene.screws):
        return scene.screw(name).T_screw_tip()
    return scene.tool(name).T_tool_tip()


class Grasp:
    """What the hand holds, and how (see the module doc)."""

    def __init__(self, scene: Scene, arm: DartArm, copy: KinematicCopy, collisions: CollisionMonitor,
                 solver: Any, keep: list[object], physics: bool) -> None:
        self._scene, self._arm, self._copy = scene, arm, copy.arm
        self._monitors = (collisions, copy.monitor)
        self._solver, self._keep, self._physics = solver, keep, physics  # solver: physics welds
        self._carriers = Carriers(arm)
        self.held: str | None = None
        self.carrier: Any = None  # kinematic: the body of the arm that carries the held object's shapes
        self.joint: Any = None  # the held object's FreeJoint
        self.T_tip_held: np.ndarray | None = None
        self._weld: object = None
        # kinematic: (held, T_world_tip, T_tip_held, T_world_held) of the last step
        self._pose: tuple[str, np.ndarray, np.ndarray, np.ndarray] | None = None

    def take(self, name: str, bn: Any, T_world_object: np.ndarray, T_tip_object: np.ndarray | None = None) -> np.ndarray:
        """Weld ``bn`` (object ``name`` at ``T_world_object``) to the hand, put it on the robot
        side of the collision checks, control its tip; return T_tip_object. ``T_tip_object``:
        the object's pose in the hand, given bit for bit (a fork or a replay), instead of the
        one ``T_world_object`` makes (kinematic mode: the carrier then holds it there)."""
        if self.held is not None:
            raise ToolUseError(f"cannot grasp '{name}': the hand already holds '{self.held}'")
        if T_tip_object is None:
            T_tip_object = np.linalg.inv(self._arm.T_world_tip()) @ T_world_object
        else:
            T_tip_object = np.array(T_tip_object, dtype=float)
        weld: object = "kinematic"
        if self._physics:
            weld = dart.constraint.WeldJointConstraint(self._arm.tip_body, bn)
            self._solver.addConstraint(weld)
            self._keep.append(weld)
        self._weld, self.held, self._pose = weld, name, None
        self.T_tip_held, self.joint = T_tip_object, bn.getParentJoint()
        self.carrier = None if self._physics else self._carriers.attach(name, bn, T_tip_object)
        collisions, dry = self._monitors
        collisions.move_to_robot_side(bn, self.carrier)
        dry.move_to_robot_side(bn)  # the dry runs move the object itself
        self.control_tip(T_tip_object)
        return T_tip_object

    def let_go(self, T_world: Callable[[str], np.ndarray], bodies: dict[str, Any]) -> str:
        """Remove the hand's weld; a carried object's body (in ``bodies``) is put where the hand
        left it (``T_world``), back on the world side of the checks; control the TCP. Returns
        the object's name."""
        if self.held is None or self._weld is None:
            raise ToolUseError("cannot release: the hand holds nothing")
        name, carrier, bn = self.held, self.carrier, bodies[self.held]
        if self._physics:
            self._solver.removeConstraint(self._weld)
        if carrier is not None:  # the object's own body goes where the hand left it
            self.joint.setTransform(iso(T_world(name)))
        self._weld, self.held, self.T_tip_held, self.joint, self.carrier = None, None, None, None, None
        self._pose = None
        collisions, dry = self._monitors
        collisions.move_to_world_side(bn, carrier)
        dry.move_to_world_side(bn)
        if carrier is not None:
            self._carriers.detach(name)
        self.control_tcp()
        return name

    def forget_pose(self) -> None:
        self._pose = None

    # ------------------------------------------------------------ controlled frame
    def control_tip(self, T_tip_object: np.ndarray) -> None:
        """Control the held object's tip, the object sitting at ``T_tip_object`` in the hand,
        on the arm and on its kinematic copy."""
        name = self.held
        if name is None:
            raise ToolUseError("cannot control a held object's tip: the hand holds nothing")
        T_tip_frame = T_tip_object @ T_object_tip(self._scene, name)
        for arm in (self._arm, self._copy):
            arm.set_controlled_frame(f"{name} tip", T_tip_frame)

    def control_tcp(self) -> None:
        """Control the hand's TCP, on the arm and on its kinematic copy."""
        for arm in (self._arm, self._copy):
            arm.reset_controlled_frame()

    # ------------------------------------------------------------ kinematic steps
    def follow(self, held_free: bool) -> np.ndarray | None:
        """Kinematic mode: the held object's new pose with the hand (``held_free``: it is not
        screwed in); moves its body unless a carrier does. ``None`` when nothing moves with it."""
        T_tip_held = self.T_tip_held
        if T_tip_held is None or self.held is None or not held_free:
            return None
        T_tip = self._arm.T_world_tip(copy=False)
        T_world_held = T_tip.dot(T_tip_held)
        if self.carrier is None:  # (a carried object moves with the arm by itself)
            self.joint.setTransform(dart.math.Isometry3(T_world_held))
        T_world_held.flags.writeable = False
        self._pose = (self.held, T_tip, T_tip_held, T_world_held)
        return T_world_held

    def pose(self) -> np.ndarray | None:
        """The held object's pose as the last step set it, while the hand and grasp are still those."""
        cached = self._pose
        if cached is None:
            return None
        name, T_tip, T_tip_held, T_pose = cached
        if name == self.held and T_tip_held is self.T_tip_held and T_tip is self._arm.T_world_tip(copy=False):
            return T_pose
        return None
