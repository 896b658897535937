"""Prepared states for skill tests: a fresh DART world of the demo scene, with the
canonical action sequence run up to (not including) the skill under test."""

from __future__ import annotations

from pathlib import Path

import pytest

from tooluse.execution import control_params
from tooluse.scene import load_scene
from tooluse.sim import SimWorld
from tooluse.skills import SKILLS, MotionStats, SkillContext

DEMO = Path(__file__).resolve().parents[2] / "worlds" / "screwdriver.toml"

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


def prepared(before: str) -> SkillContext:
    """A context whose world has run every action of SEQUENCE before ``before``."""
    scene = load_scene(DEMO)
    world = SimWorld(scene)
    ctx = SkillContext(world, scene, control_params(scene))
    for action in SEQUENCE:
        if action[0] == before:
            break
        SKILLS[action[0]](ctx, *action[1:])
    ctx.stats = MotionStats()
    return ctx


@pytest.fixture
def prepare():
    return prepared
