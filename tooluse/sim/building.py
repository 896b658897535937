"""Building a scene's DART World: the arm, the table, blocks, screws and tools.

Kinematic mode has no gravity, steps at the control period and leaves the
constraint solver no shapes (the collision checks are the simulator's own,
tooluse.sim.collision); physics mode has gravity, ``PHYSICS_SUBSTEPS`` DART
steps per control step, and contacts between the scene's objects (the arm is
checked, not resolved).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import dartpy as dart
import numpy as np

from tooluse.errors import ToolUseError
from tooluse.scene import Scene
from tooluse.sim.bodies import build_block, build_screw, build_table, build_tool
from tooluse.sim.robot import DartArm, load_scene_arm

__all__ = ["GRAVITY", "PHYSICS_SUBSTEPS", "WorldParts", "build_world", "home_positions"]

GRAVITY = 9.81  # m/s², physics mode
PHYSICS_SUBSTEPS = 2  # DART steps per control step in physics mode (contacts want dt ≤ 2.5 ms)


@dataclass
class WorldParts:
    """A built World: the DART world, the arm, the scene's bodies by name."""

    world: dart.simulation.World
    arm: DartArm
    bodies: dict[str, object] = field(default_factory=dict)
    keep: list[object] = field(default_factory=list)  # every skeleton/constraint stays alive (dartpy lifetimes)

    def add(self, skel, name: str, bn) -> None:  # type: ignore[no-untyped-def]
        """Add a skeleton to the World, its body under ``name``."""
        self.world.addSkeleton(skel)
        self.keep.append(skel)
        self.bodies[name] = bn


def build_world(scene: Scene, physics: bool) -> WorldParts:
    """The DART World of ``scene`` (see the module doc); the arm is not yet at home."""
    world = dart.simulation.World()
    world.setGravity(np.array([0.0, 0.0, -GRAVITY if physics else 0.0]))
    world.setTimeStep(scene.execution.dt / PHYSICS_SUBSTEPS if physics else scene.execution.dt)
    arm = load_scene_arm(scene.robot, visuals=False)  # simulated, never drawn
    world.addSkeleton(arm.skeleton)
    parts = WorldParts(world, arm)
    table_skel, table_bn = build_table(scene.table)
    parts.add(table_skel, "table", table_bn)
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


def _pair(pair, name: str):  # type: ignore[no-untyped-def]
    skel, bn = pair
    return skel, name, bn


def home_positions(scene: Scene, arm: DartArm) -> np.ndarray:
    """The scene's ``robot.home`` joint angles (rad), checked against the arm."""
    home = np.radians(np.array(scene.robot.home_deg))
    if home.shape != (arm.n_dofs,):
        raise ToolUseError(
            f"{scene.file}: robot.home: expected {arm.n_dofs} joint angles "
            f"({', '.join(arm.joint_names)}), got {len(home)}"
        )
    return home
