"""Taking and putting down objects: shared by pick, grasp-tool, place, return-tool.

The free turn about the object's axis is chosen for clearance
(:func:`tooluse.skills.turns.clear_about_z`). Grasp: come down onto the object's grip frame along the approach axis, weld
it to the hand (the simulator makes its tip the controlled frame), lift. Put down: carry the
held object over the place, lower it upright until its tip is just above the
region's support surface (the table, a stand, a shelf board: tooluse.scene.supports),
unweld, retreat along the approach axis.
"""

from __future__ import annotations

import numpy as np

from tooluse.scene import Scene
from tooluse.scene.supports import PUT_DOWN_CLEARANCE, RESTING_TOLERANCE, region_support, support_under
from tooluse.sim import HAND
from tooluse.skills.base import SkillContext
from tooluse.skills.moves import move_line, offset_along_z
from tooluse.skills.transits import transit_to
from tooluse.skills.turns import clear_about_z

__all__ = ["grasp_object", "put_down", "object_frames", "CLEARANCE"]

CLEARANCE = PUT_DOWN_CLEARANCE  # m: a put-down object's tip stops this far above its support surface


def object_frames(scene: Scene, name: str) -> tuple[np.ndarray, np.ndarray]:
    """(T_object_grip, T_object_tip) of a screw or a tool."""
    if any(s.name == name for s in scene.screws):
        spec = scene.screw(name)
        return spec.T_screw_grip(), spec.T_screw_tip()
    tool = scene.tool(name)
    return tool.T_tool_grip(), tool.T_tool_tip()


def grasp_object(ctx: SkillContext, name: str, support: str | None = None) -> None:
    """Move the TCP onto ``name``'s grip frame, weld it, lift it clear. ``support``: what
    it may touch meanwhile (default: the support surface under it, else the table)."""
    ex = ctx.scene.execution
    if support is None:
        p = ctx.world.T_world(name)[:3, 3]
        under = support_under(ctx.scene, float(p[0]), float(p[1]), float(p[2]) + RESTING_TOLERANCE, ctx.world.T_world)
        support = "table" if under is None else under.name
    T_object_grip, _ = object_frames(ctx.scene, name)
    T_tcp = ctx.arm.forward(ctx.q())
    stroke = [(HAND, name), (name, support)]
    T_grip = clear_about_z(ctx, T_tcp, ctx.world.T_world(name) @ T_object_grip, ex.approach_distance,
                           allowed=stroke)
    transit_to(ctx, offset_along_z(T_grip, -ex.approach_distance))
    move_line(ctx, T_grip, allowed=stroke, speed_scale=0.5)
    ctx.world.grasp(name)  # the arm now controls the object's tip
    # what the object rests on or touches as it is taken (table, block, a screw head)
    touching = [(c.body_a, c.body_b) for c in ctx.world.collisions_now() if c.body_a == name]
    T_tip = ctx.arm.forward(ctx.q())
    lifted = T_tip.copy()
    lifted[2, 3] += ex.approach_distance
    move_line(ctx, lifted, allowed=[(name, support), *touching], speed_scale=0.5)


def put_down(ctx: SkillContext, name: str, place: str) -> None:
    """Stand the held object upright in the region ``place`` and let go."""
    ex = ctx.scene.execution
    region = ctx.scene.place(place)
    _, T_object_tip = object_frames(ctx.scene, name)
    T_world_object = np.eye(4)
    support = region_support(ctx.scene, region, ctx.world.T_world)  # (the scene check: there is one)
    top_z = ctx.scene.table.top_z if support is None else support.z
    T_world_object[:3, 3] = [region.center[0], region.center[1], top_z + CLEARANCE]
    T_tip_now = ctx.arm.forward(ctx.q())
    T_goal = clear_about_z(ctx, T_tip_now, T_world_object @ T_object_tip, ex.approach_distance)
    transit_to(ctx, offset_along_z(T_goal, -ex.approach_distance))
    move_line(ctx, T_goal, speed_scale=0.5)
    ctx.world.release()  # the arm now controls the TCP
    T_tcp = ctx.arm.forward(ctx.q())
    move_line(ctx, offset_along_z(T_tcp, -ex.approach_distance), allowed=[(HAND, name)], speed_scale=0.5)
