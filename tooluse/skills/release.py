"""release ?s ?h: open the hand; a screw standing aligned in the hole is seated on a ScrewJoint.

Perception decides whether the screw is aligned (same tolerances as the
``aligned`` fact); only then does the simulator turn it into a ScrewJoint body
of the block. The hand then backs off along its approach axis.
"""

from tooluse.perception import is_aligned
from tooluse.sim import HAND
from tooluse.skills.base import SkillContext
from tooluse.skills.motions import free_frame, move_line, offset_along_z


def run(ctx: SkillContext, screw: str, hole: str) -> None:
    ctx.world.release()
    if is_aligned(ctx.snapshot(), ctx.scene.screw(screw), ctx.scene.hole(hole)):
        ctx.world.seat_screw(screw, hole)
    free_frame(ctx)
    T_tcp = ctx.arm.forward(ctx.q())
    move_line(
        ctx,
        offset_along_z(T_tcp, -ctx.scene.execution.approach_distance),
        allowed=[(HAND, screw)],
        speed_scale=0.5,
    )
