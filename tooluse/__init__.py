"""tooluse: a robot arm uses a tool from a symbolic goal.

The Python API (``docs/python-api.md``)::

    import tooluse

    scene = tooluse.load_scene("worlds/screwdriver.toml")
    planned = tooluse.plan(scene)                  # the plan and the perceived facts
    report = tooluse.run(scene, out="runs/demo")   # a frozen tooluse.Report

Layers (imports go one way, enforced by tests/test_layering.py):

- :mod:`tooluse.planning`  standard library only: PDDL, grounding, search
- :mod:`tooluse.geometry`  numpy/scipy: rotations, transforms, pose errors
- :mod:`tooluse.motion`    numpy + geometry: resolved-rate control
- :mod:`tooluse.sim`       the only dartpy importer: the scene as a DART world
- :mod:`tooluse.skills`, :mod:`tooluse.execution`, :mod:`tooluse.cli`

``import tooluse`` is cheap: every name below is imported on first use (PEP 562), so
``tooluse plan --domain D --problem P`` never loads numpy or dartpy.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

#: Public name -> the module that defines it.
_EXPORTS = {
    "load_scene": "tooluse.api",
    "plan": "tooluse.api",
    "run": "tooluse.api",
    "Skill": "tooluse.api",
    "load_report": "tooluse.outputs",
    "Report": "tooluse.outputs",
    "StepRecord": "tooluse.outputs",
    "RunMetrics": "tooluse.outputs",
    "ReplanRecord": "tooluse.outputs",
    "FaultRecord": "tooluse.outputs",
    "ObjectPose": "tooluse.outputs",
    "Scene": "tooluse.scene",
    "PlannedTask": "tooluse.execution",
    "RunOptions": "tooluse.execution",
    "SKILLS": "tooluse.skills",
    "SkillContext": "tooluse.skills",
    "ToolUseError": "tooluse.errors",
    "InputError": "tooluse.errors",
    "SceneError": "tooluse.errors",
    "PDDLError": "tooluse.errors",
    "UnknownName": "tooluse.errors",
    "NoPlanFound": "tooluse.errors",
    "LimitReached": "tooluse.errors",
    "MotionError": "tooluse.errors",
    "UnreachablePose": "tooluse.errors",
    "CollisionError": "tooluse.errors",
    "ExecutionError": "tooluse.errors",
}

__all__ = ["__version__", *_EXPORTS]

if TYPE_CHECKING:
    from tooluse.api import Skill, load_scene, plan, run
    from tooluse.errors import (
        CollisionError,
        ExecutionError,
        InputError,
        LimitReached,
        MotionError,
        NoPlanFound,
        PDDLError,
        SceneError,
        ToolUseError,
        UnknownName,
        UnreachablePose,
    )
    from tooluse.execution import PlannedTask, RunOptions
    from tooluse.outputs import (
        FaultRecord,
        ObjectPose,
        ReplanRecord,
        Report,
        RunMetrics,
        StepRecord,
        load_report,
    )
    from tooluse.scene import Scene
    from tooluse.skills import SKILLS, SkillContext


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'tooluse' has no attribute '{name}'")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_EXPORTS))
