"""Seated screws: a screw standing in its hole becomes a ScrewJoint body of the block.

dartpy cannot change a joint's type, so the free screw's skeleton is removed and
a ScrewJoint body is made on the block in its place: q = 0 is the pose it was
seated at, rotation and advance along the hole axis are coupled by the screw's pitch, and the joint's range stops the tip
at the hole's bottom and at the entry. Kinematic mode turns it by a held tool's
turn about the screw axis (:meth:`ScrewJoints.turn`); physics mode gives it
Coulomb friction, so it does not back-drive.

The simulator's seating rule (:func:`catching_hole`): a screw let go standing
in a hole (axis, radial offset and depth within the ``SEAT_*`` tolerances) is
caught by the thread and seated.
"""

from __future__ import annotations

import logging
import math
from typing import Any, NamedTuple

import dartpy as dart
import numpy as np

from tooluse.scene import Scene
from tooluse.sim.bodies import add_screw_shapes, iso
from tooluse.sim.clearance import reach_from_axis
from tooluse.snapshot import Snapshot, stands_in

__all__ = ["SCREW_FRICTION", "SeatedScrew", "ScrewJoints", "catching_hole"]

log = logging.getLogger(__name__)

SCREW_FRICTION = 0.05  # N·m of Coulomb friction on a seated screw's joint (physics: no back-driving)
# The seating rule: a released screw is caught by a hole when it stands in it this well
SEAT_ANGLE_TOL = math.radians(1.0)  # rad: screw axis vs hole axis
SEAT_RADIAL_TOL = 0.5e-3  # m: screw tip from the hole axis
SEAT_MIN_DEPTH = 0.5e-3  # m: the tip at least this far inside the entry
SEAT_DEPTH_MARGIN = 0.5e-3  # m: and at most this far past the bottom


def catching_hole(snap: Snapshot, scene: Scene, screw: str) -> str | None:
    """The first hole of the scene that catches ``screw`` let go as in ``snap``, or ``None``
    (for an object that is not a screw, too)."""
    if not any(s.name == screw for s in scene.screws):
        return None
    spec = scene.screw(screw)
    for hole in scene.holes:
        if stands_in(snap, spec, hole, SEAT_ANGLE_TOL, SEAT_RADIAL_TOL, SEAT_MIN_DEPTH, SEAT_DEPTH_MARGIN):
            return hole.name
    return None


class SeatedScrew(NamedTuple):
    """What the kinematic mode needs per seated screw."""

    skeleton: Any  # the block's skeleton, which carries the screw joint
    dof: int  # the screw joint's dof index in that skeleton
    block: Any  # the block's BodyNode (the joint's parent)
    R_block_joint: np.ndarray  # the joint's zero frame in the block's frame
    axis: tuple[float, float, float]  # the joint axis in its zero frame (unit)
    lower: float  # joint range (rad)
    upper: float
    depth0: float  # tip depth below the hole's entry at q = 0 (m)
    pitch: float  # m per revolution
    radius: float  # how far the screw's shapes reach from its axis, at most (m)

    def turn_distance(self, angle: float) -> float:
        """How far any point of the screw's shapes moves, at most, when it turns ``angle`` (rad):
        the arc at ``radius`` plus the advance along the axis."""
        return abs(angle) * (self.radius + abs(self.pitch) / (2.0 * math.pi))


class ScrewJoints:
    """The seated screws of one world: which hole each is in, their joints and frames."""

    def __init__(self, world: dart.simulation.World, physics: bool) -> None:
        self._world, self.physics = world, bool(physics)
        self.seated_in: dict[str, str] = {}  # screw -> hole
        self.joints: dict[str, Any] = {}  # screw -> its ScrewJoint
        self._frames: dict[str, SeatedScrew] = {}
        # kinematic: R_world_joint0ᵀ of a welded, seated screw (its block cannot move while
        # a tool is welded to it: moving a block unwelds first), see turn
        self._zero_rotation: dict[str, np.ndarray] = {}

    def frame(self, screw: str) -> SeatedScrew:
        return self._frames[screw]

    def seat(self, screw: str, hole: str, scene: Scene, bodies: dict[str, Any], T_world_screw: np.ndarray,
             T_block_screw: np.ndarray | None = None) -> Any:
        """The ScrewJoint body for ``screw`` at ``T_world_screw`` in ``hole`` of ``scene``, on
        the hole's block (in ``bodies``), in place of the free screw's skeleton. ``T_block_screw``:
        the joint's zero frame in the block's frame, given bit for bit (a fork), instead of
        the one ``T_world_screw`` makes."""
        spec, hole_spec = scene.screw(screw), scene.hole(hole)
        self._world.removeSkeleton(bodies[screw].getSkeleton())
        block_bn = bodies[hole_spec.block]
        if T_block_screw is None:
            T_block_screw = np.linalg.inv(block_bn.getWorldTransform().matrix()) @ T_world_screw
        T_block_hole = hole_spec.T_block_hole()
        axis_block = T_block_hole[:3, 2]
        axis_screw = T_block_screw[:3, :3].T @ axis_block
        depth = float((T_block_screw[:3, 3] - T_block_hole[:3, 3]) @ axis_block)
        props = dart.dynamics.ScrewJointProperties()
        props.mName = f"{screw}_in_{hole}"
        props.mAxis = axis_screw
        props.mPitch = spec.pitch
        props.mT_ParentBodyToJoint = iso(T_block_screw)
        props.mIsPositionLimitEnforced = True
        turns_per_m = 2 * math.pi / spec.pitch
        props.mPositionLowerLimits = np.array([-depth * turns_per_m])
        props.mPositionUpperLimits = np.array([(hole_spec.depth - depth) * turns_per_m])
        joint, bn = block_bn.getSkeleton().createScrewJointAndBodyNodePair(block_bn, props)
        bn.setName(screw)
        add_screw_shapes(bn, spec)
        bn.setCollidable(False)  # physics: the thread is the joint; the shaft would fight the block
        joint.setActuatorType(dart.dynamics.ActuatorType.FORCE)
        if self.physics:
            joint.setCoulombFriction(0, SCREW_FRICTION)
        unit = np.asarray(axis_screw, dtype=float) / np.linalg.norm(axis_screw)
        self._frames[screw] = SeatedScrew(
            block_bn.getSkeleton(), 0, block_bn, T_block_screw[:3, :3].copy(), tuple(unit.tolist()),
            float(joint.getPositionLowerLimit(0)), float(joint.getPositionUpperLimit(0)),
            depth, float(spec.pitch), reach_from_axis(bn, unit),
        )
        self._zero_rotation.pop(screw, None)
        for name, frames in self._frames.items():  # dof indices change with the skeleton
            index = self.joints.get(name, joint).getIndexInSkeleton(0)
            self._frames[name] = frames._replace(dof=index)
        self.seated_in[screw] = hole
        self.joints[screw] = joint
        log.info("%s seated in %s on a ScrewJoint (pitch %.4g m/rev, depth %.4g m)", screw, hole, spec.pitch, depth)
        return bn

    def depth(self, screw: str) -> float | None:
        """Tip depth (m) below its hole's entry of a seated screw, from its joint; ``None`` if not seated.

        The ScrewJoint advances ``pitch · q / 2π`` along the hole axis from the depth
        it was seated at (q = 0), so this needs no pose (cheap enough for every step).
        """
        frames = self._frames.get(screw)
        if frames is None:
            return None
        return frames.depth0 + frames.pitch * frames.skeleton.getPosition(frames.dof) / (2.0 * math.pi)

    def turn(self, screw: str, T_world_wanted: np.ndarray) -> float:
        """Set the screw's joint to the turn about its axis closest to ``T_world_wanted``
        (clamped to its range); return how far it turned (rad, 0.0 if not at all)."""
        skel, dof, block_bn, R_block_joint, axis, lower, upper, _, _, _ = self._frames[screw]
        R0T = self._zero_rotation.get(screw)
        if R0T is None:  # the joint's zero frame in the world, transposed
            R0T = self._zero_rotation[screw] = (block_bn.getTransform().matrix()[:3, :3] @ R_block_joint).T
        # the wanted rotation relative to the joint's zero frame: a turn about ``axis``
        (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = R0T.dot(T_world_wanted[:3, :3]).tolist()
        ax, ay, az = axis
        sin = 0.5 * (ax * (r21 - r12) + ay * (r02 - r20) + az * (r10 - r01))
        theta = math.atan2(sin, 0.5 * (r00 + r11 + r22 - 1.0))
        q_prev = skel.getPosition(dof)  # the Skeleton's: 30x faster than ScrewJoint's
        q = q_prev + (theta - q_prev + math.pi) % (2 * math.pi) - math.pi
        q = lower if q < lower else (upper if q > upper else q)
        if q == q_prev:
            return 0.0
        skel.setPosition(dof, q)
        return q - q_prev

    def zero_frame(self, screw: str) -> np.ndarray:
        """A seated screw's joint zero frame in its block's frame (``T_block_screw`` of :meth:`seat`)."""
        return self.joints[screw].getTransformFromParentBodyNode().matrix()

    def set_turn(self, screw: str, q: float) -> None:
        """Set a seated screw's joint to ``q`` (rad) as it is, unclamped (a fork copies one)."""
        frames = self._frames[screw]
        frames.skeleton.setPosition(frames.dof, q)

    def turn_of(self, screw: str) -> float:
        """A seated screw's joint position (rad)."""
        frames = self._frames[screw]
        return float(frames.skeleton.getPosition(frames.dof))

    def stop(self, screw: str) -> bool:
        """Zero a seated screw's joint velocity; False if ``screw`` is not seated."""
        joint = self.joints.get(screw)
        if joint is None:
            return False
        joint.setVelocities(np.zeros(1))
        return True

    def forget_zero_frame(self, screw: str | None = None) -> None:
        """A block moved or a tool left the screw: read the joint's zero frame again."""
        if screw is None:
            self._zero_rotation.clear()
        else:
            self._zero_rotation.pop(screw, None)
