"""engage ?t ?s ?h: put the held tool's tip into the screw head and weld them.

Above the head the wrist is first wound to one end of its range (a turn
about the tool axis with no advance), so the first drive stroke is long;
then the tip goes down the axis into the head and the tool is welded to the
screw (the screw is a ScrewJoint body of the block by now).
"""

import numpy as np

from tooluse.skills.base import SkillContext
from tooluse.skills.moves import best_about_z, move_line, offset_along_z
from tooluse.skills.transits import transit_to
from tooluse.skills.wrist import unwind, wrist_range

FLIP = np.diag([1.0, -1.0, -1.0, 1.0])  # turns a frame's +z around (about its x axis)


def head_target(ctx: SkillContext, screw: str) -> np.ndarray:
    """Where the tool tip frame goes: the head's socket, +z pointing into the screw."""
    T_head = ctx.world.T_world(screw) @ ctx.scene.screw(screw).T_screw_head()
    return best_about_z(ctx.arm.forward(ctx.q()), T_head @ FLIP)


def run(ctx: SkillContext, tool: str, screw: str, hole: str) -> None:
    ex = ctx.scene.execution
    target = head_target(ctx, screw)
    above = offset_along_z(target, -ex.approach_distance)
    transit_to(ctx, above)
    axis = target[:3, 2]
    unwind(ctx, wrist_range(ctx, axis), axis)
    move_line(ctx, head_target(ctx, screw), allowed=[(tool, screw)], speed_scale=0.3)
    ctx.world.couple(tool, screw)
