"""The scene as a dartpy World: the arm, the table, blocks, screws and tools.

Execution mode (this module): the arm's joints are VELOCITY-actuated and
the world is stepped by DART, so grasps are real WeldJointConstraints (the
held object follows the hand through the constraint solver) and a screw in a
hole is a real ScrewJoint body of its block. Gravity is off and the solver
sees no contacts: nothing moves unless the arm moves it, and contacts are
*checked* (tooluse.sim.collision) instead of resolved. Joint ranges are
enforced by the motion layer (DART's VELOCITY actuator ignores them).
"""

from __future__ import annotations

import logging
import math
import dartpy as dart
import numpy as np

from tooluse.errors import CollisionError, ToolUseError, UnknownName
from tooluse.perception import Snapshot
from tooluse.scene import Scene
from tooluse.sim.bodies import add_screw_shapes, build_block, build_screw, build_table, build_tool, iso
from tooluse.sim.collision import CollisionMonitor, Contact
from tooluse.sim.robot import DartArm, load_arm

__all__ = ["SimWorld", "HAND"]

log = logging.getLogger(__name__)

HAND = "<hand>"  # in allowed contact pairs: any body rigidly attached to the arm's tip


class SimWorld:
    """Builds and steps the DART world of a scene; owns grasps and screw joints."""

    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        self.world = dart.simulation.World()
        self.world.setGravity(np.zeros(3))
        self.world.setTimeStep(scene.execution.dt)
        spec = scene.robot
        self.arm: DartArm = load_arm(
            spec.urdf,
            spec.pose.matrix(),
            base_link=spec.base_link,
            tip_link=spec.tip_link,
            package_dirs=dict(spec.package_dirs),
            locked_joints=spec.locked_joints,
        )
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
                skel.getBodyNode(i).setCollidable(False)
        self.hand_bodies = self._hand_body_names()
        self.collisions = CollisionMonitor(self.arm.bodies(), self.bodies.values())
        for name in self._base_body_names():
            self.collisions.always_allowed.add(frozenset((name, "table")))
        self.held: str | None = None
        self._hand_weld = None
        self._tool_welds: dict[tuple[str, str], object] = {}
        self.seated_in: dict[str, str] = {}
        self.screw_joints: dict[str, object] = {}
        self.time = 0.0
        self.obstacles: dict[str, np.ndarray] = {}  # name -> centre, added by faults
        home = np.radians(np.array(spec.home_deg))
        if home.shape != (self.arm.n_dofs,):
            raise ToolUseError(
                f"{scene.file}: robot.home: expected {self.arm.n_dofs} joint angles "
                f"({', '.join(self.arm.joint_names)}), got {len(home)}"
            )
        self.arm.set_positions(home)

    # ----------------------------------------------------------------- building
    def _add_pair(self, pair, name: str) -> None:  # type: ignore[no-untyped-def]
        skel, bn = pair
        self._add(skel, name, bn)

    def _add(self, skel, name: str, bn) -> None:  # type: ignore[no-untyped-def]
        self.world.addSkeleton(skel)
        self._keep.append(skel)
        self.bodies[name] = bn

    def _base_body_names(self) -> list[str]:
        """Bodies that stand on the table: the root and, when the first joint turns about
        the vertical (a base yaw joint, as on most arms), the link it turns: neither can
        be moved into the table, so their contact with it is not a collision."""
        root = self.arm.skeleton.getRootBodyNode()
        names = [root.getName()]
        chain = [self.arm.skeleton.getJoint(n) for n in self.arm.joint_names]
        first = chain[0]
        axis = first.getChildBodyNode().getWorldTransform().rotation() @ np.asarray(first.getAxis())
        if first.getParentBodyNode() is not None and first.getParentBodyNode().getName() == root.getName() and abs(axis[2]) > 0.999:
            names.append(first.getChildBodyNode().getName())
        return names

    def _hand_body_names(self) -> frozenset[str]:
        """The tip body and every body attached to it by fixed or locked joints (fingers)."""
        tip = self.arm.tip_body
        names = {tip.getName()}
        bn = tip
        arm_joints = set(self.arm.joint_names)

        def rigid(joint) -> bool:  # type: ignore[no-untyped-def]
            return joint.getNumDofs() == 0 or joint.getName() not in arm_joints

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

    def expand_allowed(self, pairs) -> set[frozenset[str]]:  # type: ignore[no-untyped-def]
        """Expand HAND in allowed pairs into the hand's body names."""
        out: set[frozenset[str]] = set()
        for a, b in pairs:
            for x in (self.hand_bodies if a == HAND else (a,)):
                for y in (self.hand_bodies if b == HAND else (b,)):
                    out.add(frozenset((x, y)))
        return out

    # ----------------------------------------------------------------- queries
    def body(self, name: str):  # type: ignore[no-untyped-def]
        try:
            return self.bodies[name]
        except KeyError:
            raise UnknownName("object", name, self.bodies, where=str(self.scene.file)) from None

    def T_world(self, name: str) -> np.ndarray:
        return self.body(name).getWorldTransform().matrix()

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
        if abs(dt - self.world.getTimeStep()) > 1e-12:
            self.world.setTimeStep(dt)
        q_before = self.arm.positions()
        self.arm.set_velocity_commands(qdot)
        self.world.step()
        self.time += dt
        hits = self.collisions.check(allowed)
        if hits:
            self.arm.set_positions(q_before)
            self.arm.set_velocity_commands(np.zeros(self.arm.n_dofs))
            c = max(hits, key=lambda h: h.depth)
            raise CollisionError(c.body_a, c.body_b, c.depth)
        return self.arm.positions()

    def collisions_now(self, allowed=()) -> list[Contact]:  # type: ignore[no-untyped-def]
        return self.collisions.check(allowed)

    # ----------------------------------------------------------------- grasps
    def grasp(self, name: str) -> np.ndarray:
        """Weld ``name`` to the hand at the current relative pose; return T_tcp_object."""
        if self.held is not None:
            raise ToolUseError(f"cannot grasp '{name}': the hand already holds '{self.held}'")
        if name in self.seated_in:
            raise ToolUseError(f"cannot grasp '{name}': it is screwed into {self.seated_in[name]}")
        bn = self.body(name)
        weld = dart.constraint.WeldJointConstraint(self.arm.tip_body, bn)
        self.world.getConstraintSolver().addConstraint(weld)
        self._keep.append(weld)
        self._hand_weld, self.held = weld, name
        self.collisions.move_to_robot_side(bn)
        return np.linalg.inv(self.arm.T_world_tip()) @ self.T_world(name)

    def release(self) -> str:
        """Remove the hand's weld; the object stays where it is (velocity zeroed)."""
        if self.held is None or self._hand_weld is None:
            raise ToolUseError("cannot release: the hand holds nothing")
        name = self.held
        self.world.getConstraintSolver().removeConstraint(self._hand_weld)
        self._hand_weld, self.held = None, None
        self._stop(name)
        self.collisions.move_to_world_side(self.body(name))
        return name

    def weld_tool_to_screw(self, tool: str, screw: str) -> None:
        key = (tool, screw)
        if key in self._tool_welds:
            return
        weld = dart.constraint.WeldJointConstraint(self.body(tool), self.body(screw))
        self.world.getConstraintSolver().addConstraint(weld)
        self._keep.append(weld)
        self._tool_welds[key] = weld

    def unweld_tool(self, tool: str, screw: str) -> None:
        weld = self._tool_welds.pop((tool, screw), None)
        if weld is not None:
            self.world.getConstraintSolver().removeConstraint(weld)
        self._stop(screw)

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
        self.collisions.add_world_body(bn)
        self.obstacles[name] = np.asarray(centre, dtype=float)

    # ----------------------------------------------------------------- screw joints
    def seat_screw(self, screw: str, hole: str) -> None:
        """Replace the free screw by a ScrewJoint body of the hole's block, in place.

        q = 0 is the current pose; rotation and advance along the hole axis are
        coupled by the screw's pitch; the joint's range stops the tip at the
        hole's bottom and at the entry.
        """
        spec, hole_spec = self.scene.screw(screw), self.scene.hole(hole)
        block_bn = self.body(hole_spec.block)
        old = self.body(screw)
        T_world_screw = self.T_world(screw)
        T_block_screw = np.linalg.inv(block_bn.getWorldTransform().matrix()) @ T_world_screw
        T_block_hole = hole_spec.T_block_hole()
        axis_block = T_block_hole[:3, 2]
        axis_screw = T_block_screw[:3, :3].T @ axis_block
        depth = float((T_block_screw[:3, 3] - T_block_hole[:3, 3]) @ axis_block)
        self.world.removeSkeleton(old.getSkeleton())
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
        bn.setCollidable(False)
        joint.setActuatorType(dart.dynamics.ActuatorType.FORCE)
        self.bodies[screw] = bn
        self.collisions.replace_world_body(old, bn)
        self.seated_in[screw] = hole
        self.screw_joints[screw] = joint
        log.info("%s seated in %s on a ScrewJoint (pitch %.4g m/rev, depth %.4g m)", screw, hole, spec.pitch, depth)
