"""The reference bound on two scenes whose answer is known: the open demo, and a roof over the screw."""

from __future__ import annotations

import dataclasses
from pathlib import Path

from tooluse.batch.reach_bound import BoundParams, reference_bound
from tooluse.scene import FixtureSpec, Pose, load_scene
from tooluse.scene.checks import check_scene

ROOT = Path(__file__).resolve().parents[2]


def test_the_demo_scene_is_under_the_bound_with_every_key_pose_reached() -> None:
    verdict = reference_bound(load_scene(ROOT / "worlds" / "screwdriver.toml"))
    assert verdict.feasible, verdict.reason
    assert [a.action for a in verdict.actions] == list(verdict.plan)
    goes = [a for a in verdict.actions if a.connected is not None]
    assert {a.action.split()[0] for a in goes} == {"(pick", "(insert", "(grasp-tool", "(engage", "(return-tool"}
    assert all(a.connected and a.reachable_turns for a in goes)


def test_a_box_over_the_screw_blocks_every_grasp_so_the_scene_is_outside_the_bound() -> None:
    scene = load_scene(ROOT / "worlds" / "screwdriver.toml")
    x, y, _ = scene.screw("screw1").pose.xyz
    head_top = 0.001 + 0.016 + 0.004
    # a board 3 mm above the screw's head, 12 cm square: no hand reaches the head from any turn
    roof = FixtureSpec("roof", Pose((x, y, head_top + 0.003 + 0.005), (0.0, 0.0, 0.0)), (0.12, 0.12, 0.01))
    scene = dataclasses.replace(scene, fixtures=(roof,))
    check_scene(scene, "roof")  # a valid scene: nothing overlaps at the start
    verdict = reference_bound(scene, params=BoundParams(turns=12))
    assert not verdict.feasible
    assert verdict.reason.startswith("(pick screw1 tray1): no collision-free configuration at any of 12 turns")
    assert verdict.actions == ()  # it stops at the first action
