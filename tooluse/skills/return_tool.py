"""return-tool ?t ?r: put the held screwdriver back into a rack."""

from tooluse.skills.base import SkillContext
from tooluse.skills.grasping import put_down


def run(ctx: SkillContext, tool: str, rack: str) -> None:
    put_down(ctx, tool, rack)
