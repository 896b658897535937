"""drive ?t ?s ?h: turn the screw in to its seated depth, ratcheting the wrist.

One stroke turns the tool about the hole axis at ``drive_speed`` while
advancing along it by the screw's pitch per turn (the screw follows through
the tool-screw weld, its ScrewJoint coupling turn and depth). A stroke ends
when the screw is seated or the wrist roll joint reaches the end of its
range; then the tool backs off, turns back, re-engages, and goes on.
"""

from __future__ import annotations

import math

from tooluse.errors import MotionError
from tooluse.perception import screw_depth
from tooluse.skills.base import SkillContext
from tooluse.skills.engage import head_target
from tooluse.skills.moves import move_line, move_screw, offset_along_z
from tooluse.skills.wrist import unwind, wrist_range

BACKOFF = 0.003  # m: how far the tip leaves the head between strokes
MAX_STROKES = 100


def run(ctx: SkillContext, tool: str, screw: str, hole: str) -> None:
    ex = ctx.scene.execution
    s_spec, h_spec = ctx.scene.screw(screw), ctx.scene.hole(hole)
    T_hole = ctx.world.T_world(h_spec.block) @ h_spec.T_block_hole()
    point, axis = T_hole[:3, 3], T_hole[:3, 2]
    wrist = wrist_range(ctx, axis)
    allowed = [(tool, screw), (tool, h_spec.block)]

    def depth() -> float:
        return screw_depth(ctx.snapshot(), s_spec, h_spec)

    strokes = 0
    while True:
        remaining = h_spec.seated_depth - depth()
        if remaining <= 0.0:
            break
        if strokes >= MAX_STROKES:
            raise MotionError(
                f"drive {screw} into {hole}: not seated after {strokes} strokes "
                f"(depth {depth():.4f} m of {h_spec.seated_depth:.4f} m)"
            )
        angle = remaining / s_spec.pitch * 2 * math.pi
        strokes += 1
        result = move_screw(
            ctx, point, axis, angle, s_spec.pitch, ex.drive_speed, allowed, stop_when=wrist.at_end
        )
        if not result.stopped_early:
            break
        # ratchet: back off, turn back, re-engage
        ctx.world.uncouple(tool, screw)
        move_line(ctx, offset_along_z(ctx.arm.forward(ctx.q()), -BACKOFF), allowed, speed_scale=0.3)
        unwind(ctx, wrist, axis, allowed)
        move_line(ctx, head_target(ctx, screw), allowed, speed_scale=0.3)
        ctx.world.couple(tool, screw)
    ctx.stats.ratchet_strokes += strokes
