"""Grasps and approaches chosen for clearance, and line dry runs with collision checks (DART).

The scenes of issue 14 where the least turn about a symmetric axis collides: the LWA-4D's
fingers hit a second screw 3 cm away along the finger axis (picking), a finger hits the block
at a 20° tilted hole (inserting), the Panda hand hits the block standing near the tray
(picking) and the screwdriver in its rack when the block stands near it (inserting).
"""

from __future__ import annotations

import logging
import math
import re

import numpy as np
import pytest

from tests.helpers import ROOT, write_scene
from tooluse.errors import LineCollision
from tooluse.execution import control_params
from tooluse.scene import load_scene
from tooluse.sim import HAND, SimWorld
from tooluse.skills import SKILLS, SkillContext
from tooluse.skills.grasping import object_frames
from tooluse.skills.moves import best_about_z, move_line, offset_along_z
from tooluse.skills.transits import transit_to
from tooluse.skills.turns import clear_about_z, turn_verdict, widest_clear

SCREW2 = """
[[screw]]
name = "screw2"
xyz = [0.43, 0.20, 0.001]     # 3 cm from screw1 along the LWA-4D's finger axis
rpy = [0.0, 0.0, 0.0]
length = 0.016
radius = 0.002
head_radius = 0.0045
head_height = 0.004
pitch = 0.005
drive = "hex4"
mass = 0.005
"""
HOLE_AXIS = "axis = [0.0, 0.0, -1.0]     # into the block, in the block's frame"
BLOCK_XYZ = "xyz = [0.45, 0.0, 0.025]      # centre of the box"


def context(path) -> SkillContext:
    scene = load_scene(path)
    return SkillContext(SimWorld(scene), scene, control_params(scene))


def panda_scene(tmp_path, block_xyz: str):
    """The Panda demo scene with the block moved (absolute domain path)."""
    text = (ROOT / "worlds" / "screwdriver_panda.toml").read_text(encoding="utf-8")
    text = text.replace('domain = "../domain/tooluse.pddl"', f'domain = "{(ROOT / "domain" / "tooluse.pddl").as_posix()}"')
    assert text.count(BLOCK_XYZ) == 1
    path = tmp_path / "panda.toml"
    path.write_text(text.replace(BLOCK_XYZ, f"xyz = {block_xyz}"), encoding="utf-8")
    return path


def grip_target(ctx: SkillContext, name: str) -> np.ndarray:
    return ctx.world.T_world(name) @ object_frames(ctx.scene, name)[0]


def turn_about_z(T_a: np.ndarray, T_b: np.ndarray) -> float:
    """The angle (rad) between two frames that share their z axis."""
    R = T_a[:3, :3].T @ T_b[:3, :3]
    assert abs(R[2, 2] - 1.0) < 1e-9
    return abs(math.atan2(R[1, 0], R[0, 0]))


def check_pick_turn(ctx: SkillContext, blocker: str) -> None:
    """The least turn collides with ``blocker``; the chosen turn is clear and the pick runs."""
    ex, stroke = ctx.scene.execution, [(HAND, "screw1"), ("screw1", "table")]
    T_tcp, target = ctx.arm.forward(ctx.q()), grip_target(ctx, "screw1")
    least = best_about_z(T_tcp, target)
    clear, why = turn_verdict(ctx, least, ex.approach_distance, 0.0, stroke)
    assert clear is False and blocker in why
    chosen = clear_about_z(ctx, T_tcp, target, ex.approach_distance, allowed=stroke)
    assert turn_about_z(least, chosen) > math.radians(10)
    assert turn_verdict(ctx, chosen, ex.approach_distance, 0.0, stroke) == (True, "")
    SKILLS["pick"](ctx, "screw1", "tray1")  # a collision would raise
    assert ctx.world.held == "screw1"


def test_the_turn_choice_picks_the_clear_turn_lwa4d(tmp_path):
    check_pick_turn(context(write_scene(tmp_path, append=SCREW2)), "screw2")


def test_the_turn_choice_picks_the_clear_turn_panda(tmp_path):
    check_pick_turn(context(panda_scene(tmp_path, "[0.45, 0.11, 0.025]")), "block1")


def test_the_turn_choice_keeps_the_least_turn_when_it_is_clear():
    ctx = context(ROOT / "worlds" / "screwdriver.toml")
    T_tcp, target = ctx.arm.forward(ctx.q()), grip_target(ctx, "screw1")
    chosen = clear_about_z(ctx, T_tcp, target, ctx.scene.execution.approach_distance,
                           allowed=[(HAND, "screw1"), ("screw1", "table")])
    assert np.array_equal(chosen, best_about_z(T_tcp, target))


def check_insert_turn(ctx: SkillContext, blocker: str) -> None:
    """After the pick, the least turn at the hole collides with ``blocker``; the insert runs
    at a clear turn and the screw is seated."""
    SKILLS["pick"](ctx, "screw1", "tray1")
    ex, spec = ctx.scene.execution, ctx.scene.hole("hole1")
    T_hole = ctx.world.T_world("block1") @ spec.T_block_hole()
    least = best_about_z(ctx.arm.forward(ctx.q()), T_hole)
    clear, why = turn_verdict(ctx, least, ex.approach_distance, ex.insert_depth, [("screw1", "block1")])
    assert clear is False and blocker in why
    SKILLS["insert"](ctx, "screw1", "hole1")
    SKILLS["release"](ctx, "screw1", "hole1")
    assert ctx.world.seated_in.get("screw1") == "hole1"


def test_a_tilted_hole_is_entered_at_a_clear_turn(tmp_path):
    t = math.radians(20)
    scene = write_scene(tmp_path, (HOLE_AXIS, f"axis = [{math.sin(t):.6f}, 0.0, {-math.cos(t):.6f}]"))
    check_insert_turn(context(scene), "block1")


def test_a_hole_near_the_rack_is_entered_at_a_clear_turn_panda(tmp_path):
    check_insert_turn(context(panda_scene(tmp_path, "[0.45, -0.11, 0.025]")), "driver1")


def test_a_line_dry_run_finds_the_collision(tmp_path):
    ctx = context(write_scene(tmp_path, append=SCREW2))
    ex = ctx.scene.execution
    least = best_about_z(ctx.arm.forward(ctx.q()), grip_target(ctx, "screw1"))
    transit_to(ctx, offset_along_z(least, -ex.approach_distance))
    q_before, t_before = ctx.q(), ctx.world.time
    with pytest.raises(LineCollision) as info:
        move_line(ctx, least, allowed=[(HAND, "screw1"), ("screw1", "table")])
    assert info.value.body_b == "screw2" and "finger" in info.value.body_a
    assert "'screw2'" in str(info.value)
    assert np.array_equal(ctx.q(), q_before) and ctx.world.time == t_before  # the arm did not move
    # the same line with the contact allowed is dry-run clear and runs
    move_line(ctx, least, allowed=[(HAND, "screw1"), ("screw1", "table"), (HAND, "screw2")])


def test_widest_clear_takes_the_middle_of_the_widest_clear_arc():
    ok = [False, True, True, True, True, True, False, True, True, False, False, False]
    assert widest_clear(ok) == (3, 3)  # 1..5 clear: 3 is three samples from 0 and from 6
    # a tie between two turns as far from any blocked one: the one nearer the least turn
    assert widest_clear([False, True, True, False, True, True, False, True, True, False, True, True]) == (1, 1)
    assert widest_clear([True, False] + [False] * 10) == (0, 1)


@pytest.mark.slow
@pytest.mark.parametrize("index", [28, 30])
def test_a_clear_window_narrower_than_the_sampled_turns_is_found(index: int, caplog) -> None:
    """Panda clutter scenes 28 and 30 (``worlds/batch_clutter_panda.toml``, seed 0): boxes stand
    on both sides of screw1 in the tray, and none of the 12 turns 30° apart clears the pick's
    stroke (the hand touches a box at each). The spacing is halved: a turn midway between two
    of them (15° off the 30° grid) is clear, the pick refines, and so does the whole plan."""
    from tooluse.batch.sampling import build_scene, draw_sample
    from tooluse.batch.spec import load_spec
    from tooluse.execution import RunOptions, refine_scene

    sample = draw_sample(load_spec(ROOT / "worlds" / "batch_clutter_panda.toml"), 0, index)
    with caplog.at_level(logging.INFO, logger="tooluse.skills.turns"):
        report = refine_scene(build_scene(sample), sample.goal, RunOptions(seed=sample.run_seed))
    assert report.knowledge == [] and report.refinement["ok"]
    assert report.refinement["actions"][0]["action"] == "(pick screw1 tray1)"
    turns = [float(m) for m in re.findall(r"turned ([+-][0-9.]+) deg more", caplog.text)]
    assert turns and turns[0] % 30.0 == pytest.approx(15.0)  # the pick's: off the coarse grid
