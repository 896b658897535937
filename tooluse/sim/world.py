"""The scene as a dartpy World: the facade the skills, the executor and the edits use.

Two modes, the same API (``SimWorld(scene, physics=False)``), each a stepper
(tooluse.sim.stepping): **kinematic** (the default: joints integrated, held
objects and coupled screws follow along kinematic welds, nothing else moves)
and **physics** (DART dynamics: gravity, contacts, WeldJointConstraints).
In both modes the contacts between the robot side and the world side are
checked every step (tooluse.sim.collision); only the pairs a skill allows are
not collisions.

The parts, one concept each: building (tooluse.sim.building), the grasp
(tooluse.sim.grasp), seated screws and their seating rule
(tooluse.sim.screw_joints), tool-screw couplings (tooluse.sim.coupling),
physics place holds (tooluse.sim.place_holds), the pose cache
(tooluse.sim.pose_cache) and the kinematic copy (tooluse.sim.kinematic_copy).
Everything that changes the world between steps is an event method here.
"""

from __future__ import annotations

import logging

import numpy as np

from tooluse.errors import CollisionError, ToolUseError, UnknownName
from tooluse.scene import Scene
from tooluse.sim.arm_parts import base_body_names, hand_body_names
from tooluse.sim.bodies import build_obstacle, iso
from tooluse.sim.building import build_world, home_positions
from tooluse.sim.collision import CollisionMonitor, Contact
from tooluse.sim.coupling import Couplings
from tooluse.sim.grasp import Grasp
from tooluse.sim.kinematic_copy import KinematicCopy
from tooluse.sim.place_holds import PlaceHolds
from tooluse.sim.pose_cache import PoseCache
from tooluse.sim.robot import DartArm
from tooluse.sim.screw_joints import ScrewJoints, catching_hole
from tooluse.sim.stepping import KinematicStepper, PhysicsStepper
from tooluse.snapshot import Snapshot

__all__ = ["SimWorld", "HAND"]

log = logging.getLogger(__name__)

HAND = "<hand>"  # in allowed contact pairs: any body rigidly attached to the arm's tip


class SimWorld:
    """Builds and steps the DART world of a scene; every change to it goes through here."""

    def __init__(self, scene: Scene, physics: bool = False) -> None:
        self.scene, self.physics = scene, bool(physics)
        self._parts = parts = build_world(scene, self.physics)
        self.world, self.arm, self.bodies = parts.world, parts.arm, parts.bodies
        self.hand_bodies = hand_body_names(self.arm)
        filtered = not self.physics  # kinematic: no solver sees the shapes, checks may filter
        self.collisions = CollisionMonitor(self.arm.bodies(), self.bodies.values(), filtered)
        self.copy = KinematicCopy(self.arm, self.bodies.values(), filtered)
        if filtered:  # most steps then need no check (tooluse.sim.clearance)
            self.collisions.enable_clearance(self.arm)
        for name in base_body_names(self.arm):
            self.collisions.allow_always(self.arm.skeleton.getBodyNode(name), self.bodies["table"])
            self.copy.monitor.allow_always(self.copy.arm.skeleton.getBodyNode(name), self.bodies["table"])
        solver, keep = self.world.getConstraintSolver(), parts.keep
        self.cache = PoseCache(self.T_world, self.collisions.invalidate_clearance, enabled=not self.physics)
        self.hand = Grasp(scene, self.arm, self.copy.arm, solver, keep, self.physics)
        self.screws = ScrewJoints(self.physics)  # seated screws (see seat_screw)
        self.seated_in, self.screw_joints = self.screws.seated_in, self.screws.joints
        self.couplings = Couplings(self.screws, self.cache, self.T_world, self.bodies, solver, keep, self.physics)
        self.couplings.clearance = self.collisions.clearance
        self.places = PlaceHolds(scene, self.T_world, self.bodies, solver, keep)
        self.time = 0.0
        self.obstacles: dict[str, np.ndarray] = {}  # name -> centre, added by edits
        self.arm.set_positions(home_positions(scene, self.arm))
        self._stepper = (PhysicsStepper(self.world, self.arm, self.collisions) if self.physics
                         else KinematicStepper(self.world, self.arm, self.collisions, self._follow))
        if self.physics:
            for name in [s.name for s in scene.screws] + [t.name for t in scene.tools]:
                self._hold_in_place(name)

    # ----------------------------------------------------------------- queries
    @property
    def held(self) -> str | None:
        return self.hand.held

    def body(self, name: str):  # type: ignore[no-untyped-def]
        try:
            return self.bodies[name]
        except KeyError:
            raise UnknownName("object", name, self.bodies, where=str(self.scene.file)) from None

    def T_world(self, name: str) -> np.ndarray:
        carrier = self.hand.carrier
        if carrier is not None and self.hand.held == name:  # held: its carrier has the pose
            return carrier.getTransform().matrix()  # type: ignore[attr-defined]
        # getTransform() is the world pose, about twice as fast as getWorldTransform()
        return self.body(name).getTransform().matrix()

    def object_poses(self, names: list[str]) -> list[np.ndarray]:
        """``T_world`` of each named object, e.g. for a recorder (arrays not to be changed);
        kinematic mode reads DART only for what moved (tooluse.sim.pose_cache)."""
        held, T_held, pose = self.hand.held, self.hand.pose(), self.cache.pose
        return [(T_held if T_held is not None else self.T_world(n)) if n == held else pose(n) for n in names]

    def screw_depths(self, names: list[str]) -> tuple[float, ...]:
        """:meth:`screw_depth` of each named screw, NaN for one not seated (e.g. for a recorder)."""
        return self.cache.depths(names, self.screws.depth, self.seated_in)

    def screw_depth(self, screw: str) -> float | None:
        """Tip depth (m) below its hole's entry of a seated screw, from its joint; ``None`` if not seated."""
        return self.screws.depth(screw)

    def snapshot(self) -> Snapshot:
        objects = [s.name for s in self.scene.screws] + [t.name for t in self.scene.tools]
        return Snapshot(
            time=self.time,
            poses={n: self.T_world(n) for n in objects},
            blocks={b.name: self.T_world(b.name) for b in self.scene.blocks},
            T_world_tcp=self.arm.T_world_tip(),
            held=self.held,
            tool_welds=self.couplings.pairs,
            obstacles=dict(self.obstacles),
        )

    def catching_hole(self, screw: str) -> str | None:
        """The hole that catches ``screw`` let go where it is (the seating rule), or ``None``."""
        return catching_hole(self.snapshot(), self.scene, screw)

    def expand_allowed(self, pairs) -> frozenset[frozenset[str]]:  # type: ignore[no-untyped-def]
        """Expand HAND in allowed pairs into the hand's body names (a frozenset: the
        collision checks recognise the same object again without comparing it)."""
        hand = self.hand_bodies
        return frozenset(frozenset((x, y)) for a, b in pairs
                         for x in (hand if a == HAND else (a,)) for y in (hand if b == HAND else (b,)))

    def collisions_now(self, allowed=()) -> list[Contact]:  # type: ignore[no-untyped-def]
        return self.collisions.check(allowed)

    def kinematic_copy(self) -> DartArm:
        """The kinematic copy at the arm's joints, controlling the same frame (IK, dry runs)."""
        return self.copy.at(self.arm.positions())

    def path_collision(self, qs, allowed=()) -> Contact | None:  # type: ignore[no-untyped-def]
        """Dry run on the kinematic copy: the deepest contact (not in ``allowed``) of the arm,
        and what it holds, at any of the configurations ``qs``; ``None`` if there is none."""
        held = self.held if self.held is not None and self.held not in self.seated_in else None
        if held is None:
            return self.copy.path_collision(qs, allowed)
        T_saved = self.T_world(held)
        T_tip_held = np.linalg.inv(self.arm.T_world_tip()) @ T_saved
        return self.copy.path_collision(qs, allowed, self.bodies[held].getParentJoint(), T_saved, T_tip_held)

    # ----------------------------------------------------------------- stepping
    def step(self, qdot: np.ndarray, dt: float, allowed=()) -> np.ndarray:  # type: ignore[no-untyped-def]
        """Command joint velocities for one step; return the measured joint positions.

        Raises CollisionError on a contact no allowed pair covers; the arm is then
        put back where it was, so a recovery can move away from the contact.
        """
        q = self._stepper.advance(qdot, dt)
        self.time += dt
        hits = self._stepper.contacts(allowed)
        if hits:
            self._stepper.undo()
            c = max(hits, key=lambda h: h.depth)
            raise CollisionError(c.body_a, c.body_b, c.depth)
        return q

    def _follow(self) -> None:
        """Kinematic step: the held object moves with the hand, coupled screws with their tool."""
        held = self.hand.held
        self.couplings.follow(held, self.hand.follow(held is not None and held not in self.seated_in))

    # ----------------------------------------------------------------- events
    def grasp(self, name: str) -> np.ndarray:
        """Weld ``name`` to the hand where it is and control its tip; return T_tcp_object."""
        if self.held is None and name in self.seated_in:
            raise ToolUseError(f"cannot grasp '{name}': it is screwed into {self.seated_in[name]}")
        bn, T_world_object = self.body(name), self.T_world(name)
        self.places.free(name)
        T_tip_object = self.hand.take(name, bn, T_world_object)
        self.cache.invalidate()
        self.collisions.move_to_robot_side(bn, self.hand.carrier)
        self.copy.monitor.move_to_robot_side(bn)  # the dry runs move the object itself
        self.hand.control_tip(T_tip_object)
        return T_tip_object

    def release(self) -> str:
        """Remove the hand's weld (the object stays where it is, velocity zeroed); control the TCP."""
        T_carried = self.T_world(self.held) if self.hand.carrier is not None and self.held else None
        name, carrier = self.hand.let_go(T_carried)  # type: ignore[arg-type]
        self.cache.invalidate()
        self._stop(name)
        self._hold_in_place(name)
        self.collisions.move_to_world_side(self.body(name), carrier)
        self.copy.monitor.move_to_world_side(self.body(name))
        if carrier is not None:
            self.hand.detach(name)
        self.hand.control_tcp()
        return name

    def update_controlled_frame(self) -> None:
        """Control the held object's tip where it sits in the hand now (it may have slipped),
        or the TCP when nothing is held."""
        if self.held is None:
            self.hand.control_tcp()
        else:
            self.hand.control_tip(np.linalg.inv(self.arm.T_world_tip()) @ self.T_world(self.held))

    def couple(self, tool: str, screw: str) -> None:
        """Weld the tool's tip into the screw's head where they are."""
        if self.couplings.couple(tool, screw):
            self.cache.invalidate()

    def uncouple(self, tool: str, screw: str) -> None:
        self.couplings.uncouple(tool, screw)
        self._stop(screw)
        self.cache.invalidate()

    def uncouple_all(self, name: str) -> None:
        """Undo every tool-screw coupling that involves ``name`` (the tip leaves the head)."""
        for tool, screw in self.snapshot().tool_welds:
            if name in (tool, screw):
                self.uncouple(tool, screw)

    def seat_screw(self, screw: str, hole: str) -> None:
        """Replace the free screw by a ScrewJoint body of the hole's block, in place
        (tooluse.sim.screw_joints: q = 0 is the current pose)."""
        spec, hole_spec = self.scene.screw(screw), self.scene.hole(hole)
        old, T_world_screw = self.body(screw), self.T_world(screw)
        self.places.free(screw)
        self.hand.forget_pose()
        self.cache.invalidate()
        self.world.removeSkeleton(old.getSkeleton())
        bn = self.screws.seat(screw, hole, spec, hole_spec, self.body(hole_spec.block), T_world_screw)
        self.bodies[screw] = bn
        for monitor in (self.collisions, self.copy.monitor):
            monitor.replace_world_body(old, bn)
        depth = self.screws.frame(screw).depth0
        log.info("%s seated in %s on a ScrewJoint (pitch %.4g m/rev, depth %.4g m)", screw, hole, spec.pitch, depth)

    def set_object_pose(self, name: str, T_world_object: np.ndarray) -> None:
        """Put a loose object (not held, not seated) at ``T_world_object``, at rest."""
        if name in self.seated_in:
            raise ToolUseError(f"cannot move '{name}': it is screwed into {self.seated_in[name]}")
        if name == self.held:
            raise ToolUseError(f"cannot move '{name}': the hand holds it")
        bn = self.body(name)
        if bn.getParentJoint().getNumDofs() != 6:
            raise ToolUseError(f"cannot move '{name}': it is not a loose object")
        bn.getParentJoint().setTransform(iso(T_world_object))
        self._stop(name)
        self.cache.invalidate()

    def move_block(self, name: str, offset: np.ndarray) -> None:
        """Move a block, and the screws seated in it, by ``offset`` (world frame)."""
        if not any(b.name == name for b in self.scene.blocks):
            raise UnknownName("block", name, [b.name for b in self.scene.blocks])
        for screw, hole in list(self.seated_in.items()):
            if self.scene.hole(hole).block == name:
                self.uncouple_all(screw)
        bn = self.body(name)
        T = bn.getWorldTransform().matrix()
        T[:3, 3] += np.asarray(offset, dtype=float)
        bn.getParentJoint().setTransformFromParentBodyNode(iso(T))
        self.screws.forget_zero_frame()  # the screw joints' zero frames moved
        self.cache.invalidate()

    def add_obstacle(self, name: str, size: np.ndarray, T_world_obstacle: np.ndarray) -> None:
        """A fixed box of ``size`` at ``T_world_obstacle`` that appears during the run."""
        skel, bn = build_obstacle(name, size, T_world_obstacle)
        self._parts.add(skel, name, bn)
        for monitor in (self.collisions, self.copy.monitor):
            monitor.add_world_body(bn)
        self.obstacles[name] = np.array(T_world_obstacle[:3, 3], dtype=float)

    def _hold_in_place(self, name: str) -> None:
        if self.physics and name not in self.seated_in:
            self.places.hold(name)

    def _stop(self, name: str) -> None:
        """Zero the velocities of the skeleton that carries ``name`` (not the arm's)."""
        if name in self.screw_joints:
            self.screw_joints[name].setVelocities(np.zeros(1))  # type: ignore[attr-defined]
            return
        skel = self.body(name).getSkeleton()
        skel.setVelocities(np.zeros(skel.getNumDofs()))
