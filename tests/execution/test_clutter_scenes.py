"""The clutter scenes of issue 14 end to end in DART, kinematic and physics, on both arms.

``worlds/clutter.toml`` (LWA-4D) and ``worlds/clutter_panda.toml`` (Panda): a second screw in
the tray 3 cm from screw1 along the finger axis, a box (fixture) between the tray and the block,
the rack on a stand, and a loose screw (screw3) standing on the block's top 8 mm from hole1,
which no turn of the insert's approach clears: refinement learns ``(obstructs screw3 hole1)``
before the arm moves and the replan moves screw3 away first.
"""

from __future__ import annotations

import math

import pytest

from tests.helpers import ROOT
from tooluse.execution import control_params, run_scene
from tooluse.execution.executor import RunOptions
from tooluse.scene import load_scene
from tooluse.sim import SimWorld
from tooluse.skills import SKILLS, SkillContext
from tooluse.skills.moves import best_about_z
from tooluse.skills.turns import TURN_SAMPLES, turn_verdict, turned_about_z

CLUTTER = {"lwa4d": ROOT / "worlds" / "clutter.toml", "panda": ROOT / "worlds" / "clutter_panda.toml"}
MOVED_FIRST = ["(pick screw3 table)", "(place screw3 spot1)"]


def without_screw3(path, tmp_path):
    """The scene with the obstructing screw left out (absolute domain and URDF paths)."""
    text = path.read_text(encoding="utf-8")
    start = text.index('[[screw]]\nname = "screw3"')
    end = text.index("[[", start + 2)
    text = text[:start] + text[end:]
    text = text.replace('domain = "../domain/tooluse.pddl"', f'domain = "{(ROOT / "domain" / "tooluse.pddl").as_posix()}"')
    text = text.replace('urdf = "robots/', f'urdf = "{(ROOT / "worlds" / "robots").as_posix()}/')
    out = tmp_path / path.name
    out.write_text(text, encoding="utf-8")
    return out


def insert_verdicts(path) -> list[tuple[bool | None, str]]:
    """Dry runs of the insert's approach and stroke at every sampled turn about hole1's axis,
    with screw1 picked from the tray."""
    scene = load_scene(path)
    ctx = SkillContext(SimWorld(scene), scene, control_params(scene))
    SKILLS["pick"](ctx, "screw1", "tray1")
    hole = scene.hole("hole1")
    T_hole = ctx.world.T_world(hole.block) @ hole.T_block_hole()
    least = best_about_z(ctx.arm.forward(ctx.q()), T_hole)
    ex = scene.execution
    return [turn_verdict(ctx, turned_about_z(least, 2 * math.pi * k / TURN_SAMPLES), ex.approach_distance,
                         ex.insert_depth, [("screw1", hole.block)]) for k in range(TURN_SAMPLES)]


@pytest.mark.parametrize("arm", sorted(CLUTTER))
def test_no_turn_of_the_insert_clears_the_loose_screw(tmp_path, arm: str) -> None:
    """screw3 really has to be moved: every sampled turn of the approach touches something
    (screw3; on the Panda some turns put the hand on box1 instead), and without screw3 a
    turn is clear."""
    verdicts = insert_verdicts(CLUTTER[arm])
    assert all(clear is False for clear, _ in verdicts), verdicts
    assert sum("screw3" in why for _, why in verdicts) >= TURN_SAMPLES // 2, verdicts
    assert any(clear is True for clear, _ in insert_verdicts(without_screw3(CLUTTER[arm], tmp_path)))


@pytest.mark.slow
@pytest.mark.parametrize("physics", [False, True], ids=["kinematic", "physics"])
@pytest.mark.parametrize("arm", sorted(CLUTTER))
def test_the_clutter_task_moves_the_loose_screw_away_first_and_succeeds(tmp_path, arm: str,
                                                                        physics: bool) -> None:
    scene = load_scene(CLUTTER[arm])
    report = run_scene(scene, out_dir=tmp_path, options=RunOptions(physics=physics))
    assert report.success, report.error
    assert report.metrics.collisions == 0
    executed = [s.action for s in report.steps]
    assert executed[:2] == MOVED_FIRST and executed[2] == "(pick screw1 tray1)"
    assert executed.count("(insert screw1 hole1)") == 1  # found before the arm moved, never tried
    # every transit is in joint space (planned around the box in physics mode too)
    assert all(t.planner != "lift / cross / lower" for s in report.steps for t in s.transits)
    (learnt,) = report.knowledge
    assert learnt["kind"] == "obstructs" and learnt["fact"] == "(obstructs screw3 hole1)"
    assert learnt["phase"] == "refinement" and "screw3" in learnt["bodies"]
    assert report.refinement["ok"] and report.refinement["rounds"] == 2
    final = set(report.final_facts)
    assert {"(screwed screw1 hole1)", "(at driver1 rack1)", "(at screw3 spot1)", "(at screw2 tray1)"} <= final
    stand = scene.fixture("stand1")
    top = stand.pose.xyz[2] + stand.size[2] / 2
    assert report.objects["driver1"]["position"][2] == pytest.approx(top + 1e-3, abs=1e-3)  # on the stand
