"""Motion skills, one module per action schema of domain/tooluse.pddl.

``SKILLS`` is the explicit registry the executor uses to bind a grounded
action ``(schema arg ...)`` to the function that performs it; its keys are
exactly the domain's action names (a test checks this).
"""

from collections.abc import Callable

from tooluse.skills import (
    disengage,
    drive,
    engage,
    grasp_tool,
    insert,
    pick,
    place,
    release,
    return_tool,
)
from tooluse.skills.base import MotionStats, SkillContext

__all__ = ["SKILLS", "SkillContext", "MotionStats"]

#: Action schema -> skill: ``skill(ctx, *args)`` with the action's object names.
SKILLS: dict[str, Callable[..., None]] = {
    "pick": pick.run,
    "place": place.run,
    "insert": insert.run,
    "release": release.run,
    "grasp-tool": grasp_tool.run,
    "engage": engage.run,
    "drive": drive.run,
    "disengage": disengage.run,
    "return-tool": return_tool.run,
}
