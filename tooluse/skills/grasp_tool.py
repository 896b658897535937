"""grasp-tool ?t ?p: take a screwdriver from its place (usually the rack)."""

from tooluse.skills.base import SkillContext
from tooluse.skills.grasping import grasp_object


def run(ctx: SkillContext, tool: str, place: str) -> None:
    grasp_object(ctx, tool)
