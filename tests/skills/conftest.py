"""Prepared states for skill tests: a fresh DART world of a demo scene, with the
canonical action sequence run up to (not including) the skill under test.

Every skill test runs on both arms: the LWA-4D (worlds/screwdriver.toml) and the
Franka Panda of example-robot-data (worlds/screwdriver_panda.toml)."""

from __future__ import annotations

from pathlib import Path

import pytest

from tooluse.execution import control_params
from tooluse.scene import load_scene
from tooluse.sim import SimWorld
from tooluse.skills import SKILLS, MotionStats, SkillContext

WORLDS = Path(__file__).resolve().parents[2] / "worlds"
DEMO = WORLDS / "screwdriver.toml"
SCENES = {"lwa4d": DEMO, "panda": WORLDS / "screwdriver_panda.toml"}

SEQUENCE = [
    ("pick", "screw1", "tray1"),
    ("insert", "screw1", "hole1"),
    ("release", "screw1", "hole1"),
    ("grasp-tool", "driver1", "rack1"),
    ("engage", "driver1", "screw1", "hole1"),
    ("drive", "driver1", "screw1", "hole1"),
    ("disengage", "driver1", "screw1"),
    ("return-tool", "driver1", "rack1"),
]


def prepared(before: str, scene_file: Path = DEMO) -> SkillContext:
    """A context whose world has run every action of SEQUENCE before ``before``."""
    scene = load_scene(scene_file)
    world = SimWorld(scene)
    ctx = SkillContext(world, scene, control_params(scene))
    for action in SEQUENCE:
        if action[0] == before:
            break
        SKILLS[action[0]](ctx, *action[1:])
    ctx.stats = MotionStats()
    return ctx


@pytest.fixture(params=sorted(SCENES))
def prepare(request):
    """``prepare(before)``: a prepared context, once per arm."""
    scene_file = SCENES[request.param]
    return lambda before: prepared(before, scene_file)
