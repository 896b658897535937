"""place ?m ?p: stand the held object upright in a place and let go."""

from tooluse.skills.base import SkillContext
from tooluse.skills.grasping import put_down


def run(ctx: SkillContext, obj: str, place: str) -> None:
    put_down(ctx, obj, place)
