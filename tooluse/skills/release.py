"""release ?s ?h: open the hand; a screw standing aligned in the hole is seated on a ScrewJoint.

The simulator's seating rule (tooluse.sim.screw_joints, the tolerances of the
``aligned`` fact) decides whether the hole catches the screw; it then becomes a
ScrewJoint body of the block. The hand then backs off along its approach axis.
"""

from tooluse.sim import HAND
from tooluse.skills.base import SkillContext
from tooluse.skills.moves import move_line, offset_along_z


def run(ctx: SkillContext, screw: str, hole: str) -> None:
    ctx.world.release()  # the arm now controls the TCP
    caught_in = ctx.world.catching_hole(screw)
    if caught_in is not None:
        ctx.world.seat_screw(screw, caught_in)
    T_tcp = ctx.arm.forward(ctx.q())
    move_line(
        ctx,
        offset_along_z(T_tcp, -ctx.scene.execution.approach_distance),
        allowed=[(HAND, screw)],
        speed_scale=0.5,
    )
