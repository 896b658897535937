"""The scene as a dartpy World: the arm, the table, blocks, screws and tools.

Two modes, the same API (``SimWorld(scene, physics=False)``):

- **kinematic** (the default): each step sets the arm's joints to
  ``q + q̇·dt`` (what DART's VELOCITY actuator does) and moves what the arm
  carries along *kinematic welds*: a held object keeps its pose in the hand, a
  screw welded to a held tool turns on its ScrewJoint by the tool's turn about
  the screw axis (depth coupled by the pitch, clamped to the joint's range).
  There is no dynamics step (it cost more than the rest of a control step);
  nothing moves unless the arm moves it.
- **physics** (``physics=True``): DART dynamics every step: gravity, the arm's
  joints VELOCITY-actuated (their ranges enforced by the motion layer: DART's
  VELOCITY actuator ignores them), grasps and tool-screw couplings are
  WeldJointConstraints, the screw's ScrewJoint has Coulomb friction so it does
  not back-drive, and loose objects rest on the table through contact.

In both modes the contacts between the robot side and the world side are
*checked* every step (tooluse.sim.collision): only the pairs a skill allows
are not collisions. Kinematic mode leaves out the checks a certified
clearance rules out (tooluse.sim.clearance), with the same answers. Seated
screws are ScrewJoint bodies of their blocks (tooluse.sim.screw_joints).
"""

from __future__ import annotations

import logging
import math

import dartpy as dart
import numpy as np

from tooluse.errors import CollisionError, SceneError, ToolUseError, UnknownName
from tooluse.perception import Snapshot
from tooluse.scene import Scene
from tooluse.sim.arm_parts import base_body_names, hand_body_names
from tooluse.sim.bodies import build_block, build_screw, build_table, build_tool, iso
from tooluse.sim.carrier import Carriers
from tooluse.sim.collision import CollisionMonitor, Contact
from tooluse.sim.robot import DartArm, load_scene_arm
from tooluse.sim.screw_joints import ScrewJoints

__all__ = ["SimWorld", "HAND"]

log = logging.getLogger(__name__)

HAND = "<hand>"  # in allowed contact pairs: any body rigidly attached to the arm's tip

GRAVITY = 9.81  # m/s², physics mode
PHYSICS_SUBSTEPS = 2  # DART steps per control step in physics mode (contacts want dt ≤ 2.5 ms)


MIN_STROKE = 0.1  # rad: the shortest drive stroke execution.ratchet_margin may leave

class SimWorld:
    """Builds and steps the DART world of a scene; owns grasps and screw joints."""

    def __init__(self, scene: Scene, physics: bool = False) -> None:
        self.scene = scene
        self.physics = bool(physics)
        self.world = dart.simulation.World()
        self.world.setGravity(np.array([0.0, 0.0, -GRAVITY if self.physics else 0.0]))
        self.world.setTimeStep(scene.execution.dt / PHYSICS_SUBSTEPS if self.physics else scene.execution.dt)
        self._time_step = self.world.getTimeStep()
        spec = scene.robot
        self.arm: DartArm = load_scene_arm(spec, visuals=False, file=str(scene.file))  # simulated, never drawn
        self.world.addSkeleton(self.arm.skeleton)
        self._keep: list[object] = []  # every skeleton/constraint stays alive (dartpy lifetimes)
        self.bodies: dict[str, object] = {}
        table_skel, table_bn = build_table(scene.table)
        self._add(table_skel, "table", table_bn)
        for block in scene.blocks:
            self._add_pair(build_block(block), block.name)
        for screw in scene.screws:
            self._add_pair(build_screw(screw), screw.name)
        for tool in scene.tools:
            self._add_pair(build_tool(tool), tool.name)
        for skel in [self.arm.skeleton, *[s for s in self._keep if isinstance(s, dart.dynamics.Skeleton)]]:
            for i in range(skel.getNumBodyNodes()):
                # physics: only the scene's objects touch each other (the arm is checked, not resolved)
                skel.getBodyNode(i).setCollidable(self.physics and skel is not self.arm.skeleton)
        if not self.physics:
            self.world.getConstraintSolver().getCollisionGroup().removeAllShapeFrames()
        self.hand_bodies = hand_body_names(self.arm)
        # kinematic: no solver sees the shapes, so the checks may use a collision filter
        filtered = not self.physics
        self.collisions = CollisionMonitor(self.arm.bodies(), self.bodies.values(), filtered)
        # the kinematic copy for goal selection and dry runs, with its own collision check
        self.model: DartArm = self.arm.kinematic_copy()
        self._dry_collisions = CollisionMonitor(self.model.bodies(), self.bodies.values(), filtered)
        if filtered:  # most steps then need no check (tooluse.sim.clearance)
            self.collisions.enable_clearance(self.arm)
        for name in base_body_names(self.arm):
            self.collisions.allow_always(self.arm.skeleton.getBodyNode(name), self.bodies["table"])
            self._dry_collisions.allow_always(self.model.skeleton.getBodyNode(name), self.bodies["table"])
        self.held: str | None = None
        self._held_joint = None  # the held object's FreeJoint (kinematic weld), set by grasp
        self._hand_weld = None
        self._tool_welds: dict[tuple[str, str], object] = {}
        self._T_tip_held: np.ndarray | None = None  # kinematic weld of the held object
        # kinematic: the held object's shapes ride on a body of the arm (tooluse.sim.carrier)
        self._carriers = Carriers(self.arm)
        self._carried: tuple[str, object] | None = None  # (name, carrier body) while held
        # kinematic mode: (held, T_world_tip, T_tip_held, T_world_held) of the last weld update
        self._held_pose: tuple | None = None  # type: ignore[type-arg]
        # kinematic mode: object poses read from DART, kept until this class moves the
        # object (a step's screw turn, grasp, release, seating, welds) or a fault does
        # (forget_object_poses); the held object's pose is _held_pose
        self._still: dict[str, np.ndarray] = {}
        self._depths: tuple[list[str], tuple[float, ...]] | None = None  # see screw_depths
        # physics: an object standing in a place (tray, rack) is held there (a weld to the
        # world) until grasped: the tray and the rack keep slender objects upright
        self._place_welds: dict[str, object] = {}
        self._T_tool_screw: dict[tuple[str, str], np.ndarray] = {}  # kinematic tool-screw welds
        self.screws = ScrewJoints(self.physics)  # seated screws (see seat_screw)
        self.seated_in = self.screws.seated_in  # screw -> hole
        self.screw_joints = self.screws.joints  # screw -> its ScrewJoint
        self.time = 0.0
        self.obstacles: dict[str, np.ndarray] = {}  # name -> centre, added by faults
        home = np.radians(np.array(spec.home_deg))  # checked by load_scene_arm
        self._check_ratchet_margin()
        self.arm.set_positions(home)
        self._check_home_clear()
        if self.physics:
            for name in [s.name for s in scene.screws] + [t.name for t in scene.tools]:
                self._hold_in_place(name)

    def _check_ratchet_margin(self) -> None:
        """A drive stroke turns the last joint over its range less twice the margin: that must
        leave at least MIN_STROKE (bad input: a SceneError naming ``execution.ratchet_margin``)."""
        margin = self.scene.execution.ratchet_margin
        lo, hi = float(self.arm.lower[-1]), float(self.arm.upper[-1])
        if hi - lo - 2 * margin < MIN_STROKE:
            raise SceneError(
                str(self.scene.file), "execution.ratchet_margin",
                f"{margin:g} rad leaves no drive stroke: the last joint '{self.arm.joint_names[-1]}' "
                f"spans {hi - lo:.4g} rad; use at most {max((hi - lo - MIN_STROKE) / 2, 0):.4g} rad",
            )

    def _check_home_clear(self) -> None:
        """At home the arm touches nothing (bad input: a SceneError naming ``robot.home``)."""
        contacts = self.collisions_now()
        if contacts:
            c = max(contacts, key=lambda c: c.depth)
            raise SceneError(
                str(self.scene.file), "robot.home",
                f"at home the arm's '{c.body_a}' touches '{c.body_b}' (depth {c.depth * 1000:.1f} mm)",
            )

    # ----------------------------------------------------------------- building
    def _add_pair(self, pair, name: str) -> None:  # type: ignore[no-untyped-def]
        skel, bn = pair
        self._add(skel, name, bn)

    def _add(self, skel, name: str, bn) -> None:  # type: ignore[no-untyped-def]
        self.world.addSkeleton(skel)
        self._keep.append(skel)
        self.bodies[name] = bn

    def expand_allowed(self, pairs) -> frozenset[frozenset[str]]:  # type: ignore[no-untyped-def]
        """Expand HAND in allowed pairs into the hand's body names (a frozenset: the
        collision checks recognise the same object again without comparing it)."""
        out: set[frozenset[str]] = set()
        for a, b in pairs:
            for x in (self.hand_bodies if a == HAND else (a,)):
                for y in (self.hand_bodies if b == HAND else (b,)):
                    out.add(frozenset((x, y)))
        return frozenset(out)

    # ----------------------------------------------------------------- queries
    def body(self, name: str):  # type: ignore[no-untyped-def]
        try:
            return self.bodies[name]
        except KeyError:
            raise UnknownName("object", name, self.bodies, where=str(self.scene.file)) from None

    def T_world(self, name: str) -> np.ndarray:
        carried = self._carried
        if carried is not None and carried[0] == name:  # held: its carrier has the pose
            return carried[1].getTransform().matrix()  # type: ignore[attr-defined]
        # getTransform() is the world pose, about twice as fast as getWorldTransform()
        return self.body(name).getTransform().matrix()

    def object_poses(self, names: list[str]) -> list[np.ndarray]:
        """``T_world`` of each named object, e.g. for a recorder (arrays not to be changed).

        Kinematic mode reads DART only for what moved: the held object's pose is the
        one the last step set (the hand's pose times the grasp), while the hand and the
        grasp are still those; any other object moves only through this class (a
        step's screw turn, a tool following its screw, grasp, release, seating, welds)
        or a fault (:meth:`forget_object_poses`), so its pose is read once after each
        such change.
        """
        if self.physics:
            return [self.T_world(n) for n in names]
        held, still = self.held, self._still
        cached = self._held_pose
        T_held = None
        if cached is not None:
            name, T_tip, T_tip_held, T_pose = cached
            if name == held and T_tip_held is self._T_tip_held and T_tip is self.arm.T_world_tip(copy=False):
                T_held = T_pose
        out = []
        for n in names:
            if n == held:
                out.append(T_held if T_held is not None else self.T_world(n))
            else:
                T = still.get(n)
                if T is None:
                    T = still[n] = self.T_world(n)
                    T.flags.writeable = False
                out.append(T)
        return out

    def forget_object_poses(self) -> None:
        """Something moved objects outside a step (a fault): read their poses again."""
        self._forget_poses()

    def _forget_poses(self) -> None:
        self._still.clear()
        self._depths = None
        self.collisions.invalidate_clearance()  # (what moved, it does not know)

    def snapshot(self) -> Snapshot:
        objects = [s.name for s in self.scene.screws] + [t.name for t in self.scene.tools]
        return Snapshot(
            time=self.time,
            poses={n: self.T_world(n) for n in objects},
            blocks={b.name: self.T_world(b.name) for b in self.scene.blocks},
            T_world_tcp=self.arm.T_world_tip(),
            held=self.held,
            tool_welds=frozenset(self._tool_welds),
            obstacles=dict(self.obstacles),
        )

    # ----------------------------------------------------------------- stepping
    def step(self, qdot: np.ndarray, dt: float, allowed=()) -> np.ndarray:  # type: ignore[no-untyped-def]
        """Command joint velocities for one step; return the measured joint positions.

        Raises CollisionError on a contact no allowed pair covers; the arm is
        then put back where it was before the step, so it is not left in
        contact and a recovery can move away from it.
        """
        sub = dt / PHYSICS_SUBSTEPS if self.physics else dt
        if abs(sub - self._time_step) > 1e-12:
            self.world.setTimeStep(sub)
            self._time_step = self.world.getTimeStep()
        q_new = None
        if self.physics:
            q_before = self.arm.positions()
            for _ in range(PHYSICS_SUBSTEPS):
                self.arm.set_velocity_commands(qdot)  # World.step() clears the commands
                self.world.step()
            self.arm.invalidate_cache()  # the skeleton moved under the arm's pose cache
        else:  # nothing but this arm moves the skeleton: its last q is the measured one
            key_before = self.arm.applied_positions_bytes()
            q_before = np.frombuffer(key_before)
            q_new = q_before + qdot * dt  # what a VELOCITY actuator integrates
            self.arm.set_positions(q_new)
            self._follow_welds()
        self.time += dt
        if self.physics:
            hits = self.collisions.check(allowed)
        else:  # (most steps: no check needed, tooluse.sim.clearance)
            key_after = self.arm.applied_positions_bytes()
            hits = self.collisions.check_step(allowed, key_before, key_after, qdot, dt)
        if hits:
            self.arm.set_positions(q_before)
            self.arm.set_velocity_commands(np.zeros(self.arm.n_dofs))
            if not self.physics:
                self._follow_welds()
            c = max(hits, key=lambda h: h.depth)
            raise CollisionError(c.body_a, c.body_b, c.depth)
        return self.arm.positions() if q_new is None else q_new

    def kinematic_model(self) -> DartArm:
        """The kinematic copy, at the arm's joints and controlled frame (for IK and dry runs)."""
        self.model.set_positions(self.arm.positions())
        self.model.copy_frame_from(self.arm)
        return self.model

    def path_collision(self, qs, allowed=()) -> Contact | None:  # type: ignore[no-untyped-def]
        """Dry run: the deepest contact (not in ``allowed``) of the arm, and what it holds,
        at any of the joint configurations ``qs``; ``None`` if there is none.

        Runs on the kinematic copy; the held object is moved with it for the check
        and put back afterwards, so the executing world is left as it was.
        """
        held = self.held if self.held is not None and self.held not in self.seated_in else None
        T_tip_held = None
        if held is not None:
            joint = self.bodies[held].getParentJoint()
            T_saved = self.T_world(held)
            T_tip_held = np.linalg.inv(self.arm.T_world_tip()) @ T_saved
        worst: Contact | None = None
        try:
            for q in qs:
                self.model.set_positions(q)
                if held is not None:
                    joint.setTransform(iso(self.model.T_world_tip() @ T_tip_held))
                hits = self._dry_collisions.check(allowed)
                if hits:
                    worst = max(hits, key=lambda h: h.depth)
                    break
        finally:
            if held is not None:
                joint.setTransform(iso(T_saved))
        return worst

    def collisions_now(self, allowed=()) -> list[Contact]:  # type: ignore[no-untyped-def]
        return self.collisions.check(allowed)

    def forget_block_poses(self) -> None:
        """A block moved: the screw joints' zero frames and the object poses are read again."""
        self.screws.forget_zero_frame()
        self._forget_poses()

    def screw_depths(self, names: list[str]) -> tuple[float, ...]:
        """:meth:`screw_depth` of each named screw, NaN for one not seated (e.g. for a recorder).

        Kinematic mode keeps the tuple for the same ``names`` list until a step turns a
        screw or a screw is seated (the joints move only then).
        """
        cached = self._depths
        if cached is not None and cached[0] is names:
            return cached[1]
        seated, depth = self.seated_in, self.screw_depth
        out = tuple([depth(n) if n in seated else math.nan for n in names])  # type: ignore[misc]
        if not self.physics:
            self._depths = (names, out)
        return out

    def screw_depth(self, screw: str) -> float | None:
        """Tip depth (m) below its hole's entry of a seated screw, from its joint; ``None`` if not seated.

        The ScrewJoint advances ``pitch · q / 2π`` along the hole axis from the depth
        it was seated at (q = 0), so this needs no pose (cheap enough for every step).
        """
        return self.screws.depth(screw)

    # ----------------------------------------------------------------- grasps
    def grasp(self, name: str) -> np.ndarray:
        """Weld ``name`` to the hand at the current relative pose; return T_tcp_object."""
        if self.held is not None:
            raise ToolUseError(f"cannot grasp '{name}': the hand already holds '{self.held}'")
        if name in self.seated_in:
            raise ToolUseError(f"cannot grasp '{name}': it is screwed into {self.seated_in[name]}")
        bn = self.body(name)
        T_tip_object = np.linalg.inv(self.arm.T_world_tip()) @ self.T_world(name)
        weld: object = "kinematic"
        if self.physics:
            self._free_from_place(name)
            weld = dart.constraint.WeldJointConstraint(self.arm.tip_body, bn)
            self.world.getConstraintSolver().addConstraint(weld)
            self._keep.append(weld)
        self._hand_weld, self.held, self._held_pose = weld, name, None
        self._forget_poses()
        self._T_tip_held = T_tip_object
        self._held_joint = bn.getParentJoint()
        carrier = None if self.physics else self._carriers.attach(name, bn, T_tip_object)
        self.collisions.move_to_robot_side(bn, carrier)
        self._dry_collisions.move_to_robot_side(bn)  # the dry runs move the object itself
        if carrier is not None:
            self._carried = (name, carrier)
        return T_tip_object

    def release(self) -> str:
        """Remove the hand's weld; the object stays where it is (velocity zeroed)."""
        if self.held is None or self._hand_weld is None:
            raise ToolUseError("cannot release: the hand holds nothing")
        name = self.held
        if self.physics:
            self.world.getConstraintSolver().removeConstraint(self._hand_weld)
        carrier = None
        if self._carried is not None:  # the object's own body goes where the hand left it
            carrier = self._carried[1]
            self._held_joint.setTransform(iso(self.T_world(name)))  # type: ignore[attr-defined]
            self._carried = None
        self._hand_weld, self.held, self._T_tip_held, self._held_joint = None, None, None, None
        self._held_pose = None
        self._forget_poses()
        self._stop(name)
        if self.physics:
            self._hold_in_place(name)
        self.collisions.move_to_world_side(self.body(name), carrier)
        self._dry_collisions.move_to_world_side(self.body(name))
        if carrier is not None:
            self._carriers.detach(name)
        return name

    def weld_tool_to_screw(self, tool: str, screw: str) -> None:
        key = (tool, screw)
        if key in self._tool_welds:
            return
        weld: object = "kinematic"
        if self.physics:
            weld = dart.constraint.WeldJointConstraint(self.body(tool), self.body(screw))
            self.world.getConstraintSolver().addConstraint(weld)
            self._keep.append(weld)
        self._tool_welds[key] = weld
        self._T_tool_screw[key] = np.linalg.inv(self.T_world(tool)) @ self.T_world(screw)
        self._forget_poses()

    def unweld_tool(self, tool: str, screw: str) -> None:
        weld = self._tool_welds.pop((tool, screw), None)
        self._T_tool_screw.pop((tool, screw), None)
        self.screws.forget_zero_frame(screw)
        if weld is not None and self.physics:
            self.world.getConstraintSolver().removeConstraint(weld)
        self._stop(screw)
        self._forget_poses()

    def _in_place(self, name: str) -> bool:
        p = self.T_world(name)[:3, 3]
        for place in self.scene.places:
            half = 0.5 * np.asarray(place.size)
            if np.all(np.abs(p - np.asarray(place.center)) <= half):
                return True
        return False

    def _hold_in_place(self, name: str) -> None:
        """Physics: weld ``name`` to the world if it stands in a place region."""
        if name in self._place_welds or name in self.seated_in or not self._in_place(name):
            return
        weld = dart.constraint.WeldJointConstraint(self.body(name))
        self.world.getConstraintSolver().addConstraint(weld)
        self._keep.append(weld)
        self._place_welds[name] = weld

    def _free_from_place(self, name: str) -> None:
        weld = self._place_welds.pop(name, None)
        if weld is not None:
            self.world.getConstraintSolver().removeConstraint(weld)

    def _follow_welds(self) -> None:
        """Kinematic mode: move the held object with the hand, turn welded screws with their tool."""
        T_world_held = None
        held = self.held
        if self._T_tip_held is not None and held is not None and held not in self.seated_in:
            T_tip = self.arm.T_world_tip(copy=False)
            T_world_held = T_tip.dot(self._T_tip_held)
            if self._carried is None:  # (a carried object moves with the arm by itself)
                self._held_joint.setTransform(dart.math.Isometry3(T_world_held))
            T_world_held.flags.writeable = False
            self._held_pose = (held, T_tip, self._T_tip_held, T_world_held)
        for (tool, screw), T_tool_screw in self._T_tool_screw.items():
            if screw not in self.screw_joints:
                continue
            if tool == held:
                T_tool = T_world_held if T_world_held is not None else self.T_world(tool)
                self._turn_screw(screw, T_tool.dot(T_tool_screw))
            elif tool not in self.seated_in:  # a tool left in the head follows the screw
                self.bodies[tool].getParentJoint().setTransform(
                    iso(self.T_world(screw) @ np.linalg.inv(T_tool_screw))
                )
                self._still.pop(tool, None)
                self.collisions.invalidate_clearance()

    def _turn_screw(self, screw: str, T_world_wanted: np.ndarray) -> None:
        """Turn the screw's joint to the turn about its axis closest to ``T_world_wanted``."""
        angle = self.screws.turn(screw, T_world_wanted)
        if angle:
            self._still.pop(screw, None)
            self._depths = None
            clearance = self.collisions.clearance
            if clearance is not None:  # the screw's points moved this far at most
                clearance.world_moved(self.screws.frame(screw).turn_distance(angle))

    def _stop(self, name: str) -> None:
        """Zero the velocities of the skeleton that carries ``name`` (not the arm's)."""
        if name in self.screw_joints:
            self.screw_joints[name].setVelocities(np.zeros(1))
            return
        skel = self.body(name).getSkeleton()
        skel.setVelocities(np.zeros(skel.getNumDofs()))

    def add_obstacle(self, name: str, skel, bn, centre: np.ndarray) -> None:  # type: ignore[no-untyped-def]
        """A fixed body that appears during the run (see tooluse.sim.faults)."""
        self._add(skel, name, bn)
        for monitor in (self.collisions, self._dry_collisions):
            monitor.add_world_body(bn)
        self.obstacles[name] = np.asarray(centre, dtype=float)

    # ----------------------------------------------------------------- screw joints
    def seat_screw(self, screw: str, hole: str) -> None:
        """Replace the free screw by a ScrewJoint body of the hole's block, in place.

        q = 0 is the current pose; rotation and advance along the hole axis are
        coupled by the screw's pitch; the joint's range stops the tip at the
        hole's bottom and at the entry.
        """
        spec, hole_spec = self.scene.screw(screw), self.scene.hole(hole)
        old = self.body(screw)
        T_world_screw = self.T_world(screw)
        self._free_from_place(screw)
        self._held_pose = None
        self._forget_poses()
        self.world.removeSkeleton(old.getSkeleton())
        bn = self.screws.seat(screw, hole, spec, hole_spec, self.body(hole_spec.block), T_world_screw)
        self.bodies[screw] = bn
        for monitor in (self.collisions, self._dry_collisions):
            monitor.replace_world_body(old, bn)
        depth = self.screws.frame(screw).depth0
        log.info("%s seated in %s on a ScrewJoint (pitch %.4g m/rev, depth %.4g m)", screw, hole, spec.pitch, depth)
