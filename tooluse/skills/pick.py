"""pick ?s ?p: take a loose screw standing in a place."""

from tooluse.skills.base import SkillContext
from tooluse.skills.grasping import grasp_object


def run(ctx: SkillContext, screw: str, place: str) -> None:
    grasp_object(ctx, screw)
