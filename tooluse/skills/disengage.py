"""disengage ?t ?s: unweld the tool from the screw and lift its tip out of the head."""

from tooluse.skills.base import SkillContext
from tooluse.skills.moves import move_line, offset_along_z


def run(ctx: SkillContext, tool: str, screw: str) -> None:
    ctx.world.uncouple(tool, screw)
    T_tip = ctx.arm.forward(ctx.q())
    move_line(
        ctx,
        offset_along_z(T_tip, -ctx.scene.execution.approach_distance),
        allowed=[(tool, screw)],
        speed_scale=0.5,
    )
