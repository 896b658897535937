"""The side-hole scenes end to end in DART: a horizontal hole in a tall block's side face,
15 cm above the table (``worlds/side_hole.toml`` on the LWA-4D, ``side_hole_panda.toml`` on
the Panda). The screw goes in sideways and the screwdriver drives it about a horizontal axis."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.execution.test_end_to_end import EXPECTED_PLAN
from tests.helpers import ROOT
from tooluse.execution import control_params, run_scene
from tooluse.execution.executor import RunOptions
from tooluse.scene import load_scene
from tooluse.sim import SimWorld
from tooluse.skills import SKILLS, SkillContext
from tooluse.skills.moves import best_about_z
from tooluse.skills.turns import TURN_SAMPLES, turn_verdict, turned_about_z

NO_CONFIGURATION = "no configuration at the approach pose"  # turn_verdict: goal selection found none

SIDE_HOLE = {"lwa4d": ROOT / "worlds" / "side_hole.toml", "panda": ROOT / "worlds" / "side_hole_panda.toml"}


@pytest.mark.parametrize("arm", sorted(SIDE_HOLE))
def test_the_hole_is_horizontal_and_goal_selection_reaches_it_at_every_turn(arm: str) -> None:
    scene = load_scene(SIDE_HOLE[arm])
    ctx = SkillContext(SimWorld(scene), scene, control_params(scene))
    SKILLS["pick"](ctx, "screw1", "tray1")
    hole = scene.hole("hole1")
    T_hole = ctx.world.T_world(hole.block) @ hole.T_block_hole()
    assert abs(T_hole[2, 2]) < 1e-9 and T_hole[2, 3] == pytest.approx(0.15)  # horizontal, 15 cm up
    least = best_about_z(ctx.arm.forward(ctx.q()), T_hole)
    ex = scene.execution
    verdicts = [turn_verdict(ctx, turned_about_z(least, 2 * math.pi * k / TURN_SAMPLES), ex.approach_distance,
                             ex.insert_depth, [("screw1", hole.block)]) for k in range(TURN_SAMPLES)]
    assert all(why != NO_CONFIGURATION for _, why in verdicts), verdicts
    assert any(clear is True for clear, _ in verdicts)


@pytest.mark.slow
@pytest.mark.parametrize("physics", [False, True], ids=["kinematic", "physics"])
@pytest.mark.parametrize("arm", sorted(SIDE_HOLE))
def test_the_screw_is_driven_into_the_side_hole(tmp_path, arm: str, physics: bool) -> None:
    scene = load_scene(SIDE_HOLE[arm])
    report = run_scene(scene, out_dir=tmp_path, options=RunOptions(physics=physics))
    assert report.success, report.error
    assert report.plan == EXPECTED_PLAN and not report.replans
    assert report.metrics.collisions == 0
    hole = scene.hole("hole1")
    assert report.metrics.screw_depth_m["screw1"] == pytest.approx(hole.seated_depth, abs=0.5e-3)
    assert report.metrics.screw_axis_error_deg["screw1"] < 1.0  # along the hole's horizontal axis
    # the tip sits seated_depth inside the +y face (y 0.04), 15 cm up
    tip = np.asarray(report.objects["screw1"]["position"])
    assert tip == pytest.approx([0.40, 0.04 - hole.seated_depth, 0.15], abs=1e-3)
    assert "(screwed screw1 hole1)" in report.final_facts
