"""World edits that fault injection makes: things a real robot cell does to a plan.

Each function changes the world between control steps through the
:class:`~tooluse.sim.world.SimWorld` facade's events (set an object's pose,
move a block, release, grasp, seat, add an obstacle) and returns a one-line
description of what it did. ``tooluse.execution.faults`` decides when they
happen; perception then sees their result.
"""

from __future__ import annotations

import numpy as np

from tooluse.errors import ToolUseError
from tooluse.scene.supports import RESTING_TOLERANCE, region_support, support_under
from tooluse.sim.world import SimWorld

__all__ = [
    "displace_object",
    "drop_held",
    "move_block",
    "slip_grasp",
    "block_place",
    "FLOOR_Z",
    "OBSTACLE_HEIGHT",
]

FLOOR_Z = -0.75  # m: where an object that falls off the table comes to rest
OBSTACLE_HEIGHT = 0.04  # m: the box that blocks a place


def _support_z(world: SimWorld, x: float, y: float, z: float = np.inf) -> float:
    """Height of what is below (x, y): a seated screw's head, a block, the highest of the
    table and the fixtures not above ``z`` (tooluse.scene.supports), the floor."""
    for screw in world.seated_in:
        spec = world.scene.screw(screw)
        T_head = world.T_world(screw) @ spec.T_screw_head()
        if np.hypot(x - T_head[0, 3], y - T_head[1, 3]) <= spec.head_radius:
            return float(T_head[2, 3])
    for block in world.scene.blocks:
        T = world.T_world(block.name)
        local = T[:3, :3].T @ (np.array([x, y, T[2, 3]]) - T[:3, 3])
        if abs(local[0]) <= block.size[0] / 2 and abs(local[1]) <= block.size[1] / 2:
            return float(T[2, 3] + block.size[2] / 2)
    under = support_under(world.scene, x, y, z, world.T_world)
    return FLOOR_Z if under is None else under.z


def _on_support(world: SimWorld, T_world_object: np.ndarray) -> np.ndarray:
    """The object standing upright where it would come to rest below its origin."""
    x, y, z = (float(v) for v in T_world_object[:3, 3])
    out = np.eye(4)
    yaw = float(np.arctan2(T_world_object[1, 0], T_world_object[0, 0]))
    out[:2, :2] = [[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]]
    out[:3, 3] = [x, y, _support_z(world, x, y, z + RESTING_TOLERANCE) + 1e-3]
    return out


def displace_object(world: SimWorld, name: str, offset: np.ndarray) -> str:
    """Push a loose object by ``offset`` (world frame); it lands on what is below it."""
    if world.held == name:
        raise ToolUseError(f"cannot displace '{name}': the hand holds it (use a slip fault)")
    T = world.T_world(name).copy()
    T[:3, 3] += np.asarray(offset, dtype=float)
    T = _on_support(world, T)
    world.set_object_pose(name, T)
    return f"{name} displaced by {np.round(offset, 4).tolist()} m to {np.round(T[:3, 3], 4).tolist()}"


def drop_held(world: SimWorld) -> str:
    """Open the hand: the held object falls and stands where it lands (or on the floor)."""
    if world.held is None:
        return "drop: the hand held nothing"
    world.uncouple_all(world.held)
    name = world.release()
    if name in world.seated_in:
        return f"{name} released (it is screwed in and stays)"
    hole = world.catching_hole(name)
    if hole is not None:
        world.seat_screw(name, hole)
        return f"{name} released standing in {hole}"
    T = _on_support(world, world.T_world(name))
    world.set_object_pose(name, T)
    return f"{name} dropped, now at {np.round(T[:3, 3], 4).tolist()}"


def move_block(world: SimWorld, name: str, offset: np.ndarray) -> str:
    """Move a block (and any screw seated in it) by ``offset``."""
    world.move_block(name, offset)
    return f"{name} moved by {np.round(offset, 4).tolist()} m"


def slip_grasp(world: SimWorld, distance: float) -> str:
    """The held object slides ``distance`` along the hand's approach axis (out of the hand)."""
    if world.held is None:
        return "slip: the hand held nothing"
    name = world.held
    world.uncouple_all(name)
    world.release()
    T = world.T_world(name).copy()
    T[:3, 3] += distance * world.arm.T_world_tip()[:3, 2]
    world.set_object_pose(name, T)
    world.grasp(name)
    return f"{name} slipped {distance * 1000:.1f} mm along the approach axis"


def block_place(world: SimWorld, place: str) -> str:
    """Put a box obstacle in a place region (world side of the collision checks)."""
    region = world.scene.place(place)
    snap = world.snapshot()
    inside = sorted(n for n, T in snap.poses.items() if n != snap.held and region.contains(T[:3, 3]))
    if inside:
        return f"{place} holds {', '.join(inside)}: not blocked"
    name = f"obstacle_{place}"
    if name in world.obstacles:
        return f"{place} is already blocked"
    size = np.array([region.size[0] * 0.6, region.size[1] * 0.6, OBSTACLE_HEIGHT])
    T = np.eye(4)
    support = region_support(world.scene, region, world.T_world)  # (the table, or a stand under the region)
    top_z = world.scene.table.top_z if support is None else support.z
    T[:3, 3] = [region.center[0], region.center[1], top_z + OBSTACLE_HEIGHT / 2 + 1e-3]
    world.add_obstacle(name, size, T)
    return f"{place} blocked by a {size.round(3).tolist()} m box"
