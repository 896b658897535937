"""The scene as a dartpy World: the facade that skills, the executor and the edits use.

Two modes, one API: kinematic (the default) and physics (DART dynamics), one stepper each
(tooluse.sim.stepping). The parts: see tooluse.sim; what changes the world is an event here.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np

from tooluse.errors import CollisionError, ToolUseError, UnknownName
from tooluse.scene import Scene
from tooluse.sim.arm_parts import hand_body_names
from tooluse.sim.bodies import build_obstacle, iso, stop_skeleton, translate_fixed
from tooluse.sim.building import build_checks, build_world, check_home_clear, home_positions
from tooluse.sim.collision import HAND, Contact, expand_hand
from tooluse.sim.command_log import CommandLog, Segment
from tooluse.sim.coupling import Couplings
from tooluse.sim.fork import copy_state, fresh_arm
from tooluse.sim.grasp import Grasp
from tooluse.sim.place_holds import PlaceHolds
from tooluse.sim.pose_cache import PoseCache
from tooluse.sim.replay import replay
from tooluse.sim.robot import DartArm
from tooluse.sim.screw_joints import ScrewJoints, catching_hole
from tooluse.sim.stepping import KinematicStepper, PhysicsStepper
from tooluse.snapshot import Snapshot

__all__ = ["SimWorld", "HAND"]


class SimWorld:
    """Builds and steps the DART world of a scene; every change to it goes through here."""

    def __init__(self, scene: Scene, physics: bool = False, arm: DartArm | None = None) -> None:
        """``arm``: the scene's arm, in no World yet (a fork's), instead of loading its URDF."""
        self.scene, self.physics = scene, bool(physics)
        self._parts = parts = build_world(scene, self.physics, arm)
        self.world, self.arm, self.bodies = parts.world, parts.arm, parts.bodies
        self.hand_bodies = hand_body_names(self.arm)
        self.collisions, self.copy = build_checks(parts, self.physics, tuple(f.name for f in scene.fixtures))
        solver, keep = self.world.getConstraintSolver(), parts.keep
        self.cache = PoseCache(self.T_world, self.collisions.invalidate_clearance, enabled=not self.physics)
        self.hand = Grasp(scene, self.arm, self.copy, self.collisions, solver, keep, self.physics)
        self.screws = ScrewJoints(self.world, self.physics)  # seated screws (see seat_screw)
        self.seated_in, self.screw_joints = self.screws.seated_in, self.screws.joints
        self.couplings = Couplings(self.screws, self.cache, self.T_world, self.bodies, solver, keep, self.physics)
        self.couplings.clearance = self.collisions.clearance
        self.places = PlaceHolds(scene, self.T_world, self.bodies, self.seated_in, solver, keep, self.physics)
        self.time, self.obstacles = 0.0, dict[str, np.ndarray]()  # obstacles: name -> centre (edits)
        self.obstacle_boxes: dict[str, tuple[np.ndarray, np.ndarray]] = {}  # name -> (size, T_world_obstacle)
        self._log: CommandLog | None = None  # see logging()
        self.arm.set_positions(home_positions(scene, self.arm))
        check_home_clear(scene, self.collisions.check())
        self._stepper = (PhysicsStepper(self.world, self.arm, self.collisions) if self.physics
                         else KinematicStepper(self.world, self.arm, self.collisions, self.hand, self.couplings))
        for name in [s.name for s in scene.screws] + [t.name for t in scene.tools]:
            self.places.hold(name)  # (physics)

    @property
    def held(self) -> str | None:
        return self.hand.held

    def body(self, name: str) -> Any:
        try:
            return self.bodies[name]
        except KeyError:
            raise UnknownName("object", name, self.bodies, where=str(self.scene.file)) from None

    def T_world(self, name: str) -> np.ndarray:
        carrier = self.hand.carrier
        if carrier is not None and self.hand.held == name:  # held: its carrier has the pose
            return carrier.getTransform().matrix()
        return self.body(name).getTransform().matrix()  # (getWorldTransform() is slower)

    def object_poses(self, names: list[str]) -> list[np.ndarray]:
        """``T_world`` of each named object for a recorder (read-only: tooluse.sim.pose_cache)."""
        held, T_held, pose = self.hand.held, self.hand.pose(), self.cache.pose
        return [(T_held if T_held is not None else self.T_world(n)) if n == held else pose(n) for n in names]

    def screw_depths(self, names: list[str]) -> tuple[float, ...]:
        """The depth of each named seated screw (tooluse.sim.screw_joints), NaN for the others."""
        return self.cache.depths(names, self.screws.depth, self.seated_in)

    def snapshot(self) -> Snapshot:
        objects = [s.name for s in self.scene.screws] + [t.name for t in self.scene.tools]
        return Snapshot(self.time, {n: self.T_world(n) for n in objects},
                        {b.name: self.T_world(b.name) for b in self.scene.blocks}, self.arm.T_world_tip(),
                        self.held, self.couplings.pairs, dict(self.obstacles))

    def catching_hole(self, screw: str) -> str | None:
        """The hole that catches ``screw`` let go where it is (the seating rule), or ``None``."""
        return catching_hole(self.snapshot(), self.scene, screw)

    def expand_allowed(self, pairs: Iterable[tuple[str, str]]) -> frozenset[frozenset[str]]:
        """Allowed pairs with HAND expanded into the hand's body names (tooluse.sim.collision)."""
        return expand_hand(pairs, self.hand_bodies)

    def collisions_now(self, allowed: Iterable[frozenset[str]] = ()) -> list[Contact]:
        return self.collisions.check(allowed)

    def kinematic_copy(self) -> DartArm:
        """The kinematic copy at the arm's joints, controlling the same frame (IK, dry runs)."""
        return self.copy.at(self.arm.positions())

    def path_collision(self, qs: Iterable[np.ndarray], allowed: Iterable[frozenset[str]] = (),
                       padding: float = 0.0, unpadded: frozenset[frozenset[str]] = frozenset()) -> Contact | None:
        """Dry run on the kinematic copy: the deepest contact (not in ``allowed``) of the arm,
        and what it holds, at any of the configurations ``qs``; ``None`` if there is none.
        ``padding`` (m): also refuse the arm's and hand's shapes grown by that much touching
        anything (kinematic worlds; ignored where :attr:`can_pad` is false), except the
        pairs in ``unpadded``."""
        held = self.held if self.held not in self.seated_in else None  # (a seated screw stays)
        load = None if held is None else (self.bodies[held].getParentJoint(), self.T_world(held))
        return self.copy.path_collision(qs, allowed, load, padding if self.can_pad else 0.0, unpadded)

    @property
    def can_pad(self) -> bool:
        """Whether :meth:`path_collision` applies a padding (kinematic worlds)."""
        return self.copy.can_pad()

    def step(self, qdot: np.ndarray, dt: float, allowed: Iterable[frozenset[str]] = ()) -> np.ndarray:
        """Command joint velocities for one step; return the measured joint positions. Raises
        CollisionError on a contact no allowed pair covers, the arm put back where it was."""
        q, hits = self._stepper.step(qdot, dt, allowed)
        self.time += dt
        if hits:
            self._stepper.undo()
            c = max(hits, key=lambda h: h.depth)
            if self._log is not None:
                self._log.collided(self.arm.applied_positions_bytes(), dt, c.body_a, c.body_b, c.depth)
            raise CollisionError(c.body_a, c.body_b, c.depth)
        if self._log is not None:
            self._log.step(self.arm.applied_positions_bytes(), dt, self.arm.T_world_tip(copy=False))
        return q

    def unchecked_step(self, key: bytes, dt: float, T_world_tip: np.ndarray | None = None) -> None:
        """A replayed step (tooluse.sim.replay; kinematic mode): the arm at the joint positions
        ``key`` (the float64 bytes a logged step set; ``T_world_tip``: the tip's pose there,
        as the logged world read it), what it carries with it, no check."""
        self._stepper.place(key, T_world_tip)
        self.time += dt
        if self._log is not None:
            self._log.step(key, dt, self.arm.T_world_tip(copy=False))

    # ------------------------------------------------------------ forks and command logs
    def fork(self) -> SimWorld:
        """A new kinematic world of the same scene in this world's state (tooluse.sim.fork);
        stepping it never changes this one."""
        world = SimWorld(self.scene, arm=fresh_arm(self.copy.arm, self.arm.source))
        copy_state(self, world)
        return world

    @contextmanager
    def logging(self, name: str = "") -> Iterator[CommandLog]:
        """Log every state change of this world's facade while the block runs
        (tooluse.sim.command_log); ``log.mark(action)`` at each action boundary. Kinematic
        worlds only: in a physics world the dynamics move things no command says."""
        if self.physics:
            raise ToolUseError("cannot log a physics world's commands: its dynamics move objects that no "
                               "command records, so no replay could repeat them; log a fork (world.fork())")
        if self._log is not None:
            raise ToolUseError("this world already logs its commands (one log at a time)")
        log = self._log = CommandLog(self, name)
        try:
            yield log
        finally:
            self._log = None
            log.close()

    def replay(self, log: CommandLog | Segment | Iterable[Segment], on_step: Callable[[], None] = lambda: None,
               on_mark: Callable[[str], None] | None = None) -> None:
        """Apply a command log made on a world in this world's state (tooluse.sim.replay);
        StaleMotion at a segment whose start state this world is not in."""
        replay(self, log, on_step, on_mark)

    def _note(self, method: str, *args: Any, **kwargs: Any) -> None:
        if self._log is not None:
            self._log.event(method, *args, **kwargs)

    def grasp(self, name: str, T_tip_object: np.ndarray | None = None) -> np.ndarray:
        """Weld ``name`` to the hand where it is and control its tip; return T_tcp_object.
        ``T_tip_object``: its pose in the hand, bit for bit (a fork or replay; kinematic)."""
        if self.held is None and name in self.seated_in:
            raise ToolUseError(f"cannot grasp '{name}': it is screwed into {self.seated_in[name]}")
        T_tip_object = self.hand.take(name, self.body(name), self.T_world(name), T_tip_object)
        self.places.free(name)  # (physics: the hand holds it now)
        self.cache.invalidate()
        self._note("grasp", name, T_tip_object=T_tip_object.copy())
        return T_tip_object

    def release(self) -> str:
        """Remove the hand's weld (the object stays where it is, velocity zeroed); control the TCP."""
        name = self.hand.let_go(self.T_world, self.bodies)
        self.cache.invalidate()
        self._stop(name)
        self.places.hold(name)  # (physics)
        self._note("release")
        return name

    def update_controlled_frame(self) -> None:
        """Control the held object's tip where it sits in the hand now (it may have slipped)."""
        self._note("update_controlled_frame")
        if self.held is None:
            return self.hand.control_tcp()
        self.hand.control_tip(np.linalg.inv(self.arm.T_world_tip()) @ self.T_world(self.held))

    def couple(self, tool: str, screw: str, T_tool_screw: np.ndarray | None = None) -> None:
        """The tool's tip welded into the screw's head where they are (``T_tool_screw``: the
        kinematic weld, bit for bit: a fork or replay)."""
        if self.couplings.couple(tool, screw, T_tool_screw):
            self.cache.invalidate()
            self._note("couple", tool, screw, T_tool_screw=self.couplings.kinematic_welds[(tool, screw)].copy())

    def uncouple(self, tool: str, screw: str) -> None:
        self.couplings.uncouple(tool, screw)
        self._stop(screw)
        self.cache.invalidate()
        self._note("uncouple", tool, screw)

    def uncouple_all(self, name: str) -> None:
        """Undo every tool-screw coupling that involves ``name`` (the tip leaves the head)."""
        for tool, screw in self.snapshot().tool_welds:
            if name in (tool, screw):
                self.uncouple(tool, screw)

    def seat_screw(self, screw: str, hole: str, T_block_screw: np.ndarray | None = None) -> None:
        """Replace the free screw by a ScrewJoint body of the hole's block, in place (q = 0;
        ``T_block_screw``: that place in the block's frame, bit for bit: a fork)."""
        old, T_world_screw = self.body(screw), self.T_world(screw)
        self.places.free(screw)
        self.hand.forget_pose()
        self.cache.invalidate()
        self.bodies[screw] = bn = self.screws.seat(screw, hole, self.scene, self.bodies, T_world_screw, T_block_screw)
        for monitor in (self.collisions, self.copy.monitor):
            monitor.replace_world_body(old, bn)
        self._note("seat_screw", screw, hole, T_block_screw=self.screws.zero_frame(screw))

    def set_object_pose(self, name: str, T_world_object: np.ndarray) -> None:
        """Put a loose object (not held, not seated) at ``T_world_object``, at rest."""
        bn = self.body(name)
        why = (f"it is screwed into {self.seated_in[name]}" if name in self.seated_in else "the hand holds it"
               if name == self.held else "it is not a loose object" if bn.getParentJoint().getNumDofs() != 6 else "")
        if why:
            raise ToolUseError(f"cannot move '{name}': {why}")
        bn.getParentJoint().setTransform(iso(T_world_object))
        self._stop(name)
        self.cache.invalidate()
        self._note("set_object_pose", name, np.array(T_world_object, dtype=float))

    def move_block(self, name: str, offset: np.ndarray) -> None:
        """Move a block, and the screws seated in it, by ``offset`` (world frame)."""
        self.scene.block(name)  # (UnknownName if it is none)
        for screw, hole in list(self.seated_in.items()):
            if self.scene.hole(hole).block == name:
                self.uncouple_all(screw)
        translate_fixed(self.body(name), offset)
        self.screws.forget_zero_frame()  # the screw joints' zero frames moved
        self.cache.invalidate()
        self._note("move_block", name, np.array(offset, dtype=float))

    def add_obstacle(self, name: str, size: np.ndarray, T_world_obstacle: np.ndarray) -> None:
        """A fixed box of ``size`` at ``T_world_obstacle`` that appears during the run."""
        skel, bn = build_obstacle(name, size, T_world_obstacle)
        self._parts.add(skel, name, bn)
        for monitor in (self.collisions, self.copy.monitor):
            monitor.add_world_body(bn)
        self.obstacles[name] = np.array(T_world_obstacle[:3, 3], dtype=float)
        self.obstacle_boxes[name] = (np.array(size, dtype=float), np.array(T_world_obstacle, dtype=float))
        self._note("add_obstacle", name, *self.obstacle_boxes[name])

    def _stop(self, name: str) -> None:  # zero the velocities of what carries name (not the arm's)
        if not self.screws.stop(name):
            stop_skeleton(self.body(name))
