"""insert ?s ?h: bring the held screw's tip onto the hole's axis and into its entry.

The tip frame (+z out of the tip) is aligned with the hole frame (+z into
the block), first ``approach_distance`` above the entry, then moved along
the axis to ``insert_depth`` inside it, slowly.
"""

from tooluse.skills.base import SkillContext
from tooluse.skills.moves import best_about_z, move_line, offset_along_z, transit_to


def run(ctx: SkillContext, screw: str, hole: str) -> None:
    ex = ctx.scene.execution
    spec = ctx.scene.hole(hole)
    T_world_hole = ctx.world.T_world(spec.block) @ spec.T_block_hole()
    T_tip = ctx.arm.forward(ctx.q())
    target = best_about_z(T_tip, T_world_hole)
    transit_to(ctx, offset_along_z(target, -ex.approach_distance))
    move_line(ctx, offset_along_z(target, ex.insert_depth), allowed=[(screw, spec.block)], speed_scale=0.3)
