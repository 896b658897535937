"""Building a scene's DART World: the arm, the table, fixtures, blocks, screws and tools.

Kinematic mode has no gravity, steps at the control period and leaves the
constraint solver no shapes (the collision checks are the simulator's own,
tooluse.sim.collision); physics mode has gravity, ``PHYSICS_SUBSTEPS`` DART
steps per control step, and contacts between the scene's objects (the arm is
checked, not resolved).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import dartpy as dart
import numpy as np

from tooluse.errors import SceneError
from tooluse.scene import Scene
from tooluse.sim.arm_parts import base_body_names
from tooluse.sim.bodies import build_block, build_fixture, build_screw, build_table, build_tool
from tooluse.sim.collision import CollisionMonitor, Contact
from tooluse.sim.kinematic_copy import KinematicCopy
from tooluse.sim.arm_loading import load_scene_arm
from tooluse.sim.robot import DartArm

__all__ = ["GRAVITY", "PHYSICS_SUBSTEPS", "WorldParts", "build_world", "build_checks", "home_positions"]

GRAVITY = 9.81  # m/s², physics mode
PHYSICS_SUBSTEPS = 2  # DART steps per control step in physics mode (contacts want dt ≤ 2.5 ms)


@dataclass
class WorldParts:
    """A built World: the DART world, the arm, the scene's bodies by name."""

    world: dart.simulation.World
    arm: DartArm
    bodies: dict[str, Any] = field(default_factory=dict)  # name -> BodyNode
    keep: list[object] = field(default_factory=list)  # every skeleton/constraint stays alive (dartpy lifetimes)

    def add(self, skel: Any, name: str, bn: Any) -> None:
        """Add a skeleton to the World, its body under ``name``."""
        self.world.addSkeleton(skel)
        self.keep.append(skel)
        self.bodies[name] = bn


def build_world(scene: Scene, physics: bool, arm: DartArm | None = None) -> WorldParts:
    """The DART World of ``scene`` (see the module doc); the arm is not yet at home. ``arm``:
    the scene's arm, loaded already and in no World (a fork's: a clone), instead of loading it."""
    world = dart.simulation.World()
    world.setGravity(np.array([0.0, 0.0, -GRAVITY if physics else 0.0]))
    world.setTimeStep(scene.execution.dt / PHYSICS_SUBSTEPS if physics else scene.execution.dt)
    if arm is None:
        arm = load_scene_arm(scene.robot, visuals=False, file=str(scene.file))  # simulated, never drawn
    world.addSkeleton(arm.skeleton)
    parts = WorldParts(world, arm)
    table_skel, table_bn = build_table(scene.table)
    parts.add(table_skel, "table", table_bn)
    for fixture in scene.fixtures:
        parts.add(*_pair(build_fixture(fixture), fixture.name))
    for block in scene.blocks:
        parts.add(*_pair(build_block(block), block.name))
    for screw in scene.screws:
        parts.add(*_pair(build_screw(screw), screw.name))
    for tool in scene.tools:
        parts.add(*_pair(build_tool(tool), tool.name))
    for skel in [arm.skeleton, *[s for s in parts.keep if isinstance(s, dart.dynamics.Skeleton)]]:
        for i in range(skel.getNumBodyNodes()):
            # physics: only the scene's objects touch each other (the arm is checked, not resolved)
            skel.getBodyNode(i).setCollidable(physics and skel is not arm.skeleton)
    if not physics:
        world.getConstraintSolver().getCollisionGroup().removeAllShapeFrames()
    return parts


def build_checks(parts: WorldParts, physics: bool, fixtures: tuple[str, ...] = ()) -> tuple[CollisionMonitor, KinematicCopy]:
    """The collision check of the arm and the kinematic copy with its own, against the
    scene's bodies; the arm's base may always touch the table, and those of the ``fixtures``
    it touches (none of them moves, so their contact is the mount: a pedestal)."""
    filtered = not physics  # kinematic: no solver sees the shapes, the checks may filter
    arm, bodies = parts.arm, parts.bodies
    collisions = CollisionMonitor(arm.bodies(), bodies.values(), filtered)
    copy = KinematicCopy(arm, bodies.values(), filtered)
    if filtered:  # most steps then need no check (tooluse.sim.clearance)
        collisions.enable_clearance(arm)
    for name in base_body_names(arm):
        base = arm.skeleton.getBodyNode(name)
        mounts = [f for f in fixtures if _touching(collisions.detector, base, bodies[f])]
        for static in ("table", *mounts):
            collisions.allow_always(base, bodies[static])
            copy.monitor.allow_always(copy.arm.skeleton.getBodyNode(name), bodies[static])
    return collisions, copy


def _touching(detector: Any, bn_a: Any, bn_b: Any) -> bool:
    """Whether two bodies' shapes touch now (a base link and a fixture never move: ever)."""
    a, b = detector.createCollisionGroup(), detector.createCollisionGroup()
    a.addShapeFramesOf(bn_a)
    b.addShapeFramesOf(bn_b)
    return bool(a.collide(b))


def _pair(pair: tuple[Any, Any], name: str) -> tuple[Any, str, Any]:
    skel, bn = pair
    return skel, name, bn


def home_positions(scene: Scene, arm: DartArm) -> np.ndarray:
    """The scene's ``robot.home`` joint angles (rad); ``load_scene_arm`` checked them against
    the arm, and the drive stroke ``execution.ratchet_margin`` leaves is checked here."""
    check_ratchet_margin(scene, arm)
    return np.radians(np.array(scene.robot.home_deg))


MIN_STROKE = 0.1  # rad: the shortest drive stroke execution.ratchet_margin may leave


def check_ratchet_margin(scene: Scene, arm: DartArm) -> None:
    """A drive stroke turns the last joint over its range less twice the margin: that must
    leave at least MIN_STROKE (bad input: a SceneError naming ``execution.ratchet_margin``)."""
    margin = scene.execution.ratchet_margin
    lo, hi = float(arm.lower[-1]), float(arm.upper[-1])
    if hi - lo - 2 * margin < MIN_STROKE:
        raise SceneError(
            str(scene.file), "execution.ratchet_margin",
            f"{margin:g} rad leaves no drive stroke: the last joint '{arm.joint_names[-1]}' "
            f"spans {hi - lo:.4g} rad; use at most {max((hi - lo - MIN_STROKE) / 2, 0):.4g} rad",
        )


def check_home_clear(scene: Scene, contacts: list[Contact]) -> None:
    """At home the arm touches nothing (bad input: a SceneError naming ``robot.home``)."""
    if contacts:
        c = max(contacts, key=lambda c: c.depth)
        raise SceneError(
            str(scene.file), "robot.home",
            f"at home the arm's '{c.body_a}' touches '{c.body_b}' (depth {c.depth * 1000:.1f} mm)",
        )
