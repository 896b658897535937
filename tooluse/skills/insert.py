"""insert ?s ?h: bring the held screw's tip onto the hole's axis and into its entry.

The tip frame (+z out of the tip) is aligned with the hole frame (+z into
the block), first ``approach_distance`` above the entry, then moved along
the axis to ``insert_depth`` inside it, slowly. The turn about the axis is
chosen for clearance (:func:`tooluse.skills.turns.clear_about_z`).
"""

from tooluse.skills.base import SkillContext
from tooluse.skills.moves import move_line, offset_along_z
from tooluse.skills.transits import transit_to
from tooluse.skills.turns import clear_about_z


def run(ctx: SkillContext, screw: str, hole: str) -> None:
    ex = ctx.scene.execution
    spec = ctx.scene.hole(hole)
    T_world_hole = ctx.world.T_world(spec.block) @ spec.T_block_hole()
    T_tip = ctx.arm.forward(ctx.q())
    stroke = [(screw, spec.block)]
    target = clear_about_z(ctx, T_tip, T_world_hole, ex.approach_distance, ex.insert_depth, stroke)
    transit_to(ctx, offset_along_z(target, -ex.approach_distance))
    move_line(ctx, offset_along_z(target, ex.insert_depth), allowed=stroke, speed_scale=0.3)
