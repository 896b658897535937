"""Each skill run in DART on its own, from a prepared state, asserting its geometric result."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tooluse.perception import (
    ENGAGE_ANGLE_TOL,
    ENGAGE_DIST_TOL,
    SEATED_TOL,
    is_aligned,
    perceive,
    screw_alignment,
    tool_engagement,
)
from tooluse.planning import parse_domain
from tooluse.skills import SKILLS
from tooluse.skills.grasping import CLEARANCE

from .conftest import SEQUENCE


def _facts(ctx):
    return perceive(ctx.snapshot(), ctx.scene)


def _within_limits(ctx) -> bool:
    q = ctx.q()
    return bool(np.all(q >= ctx.arm.lower - 1e-9) and np.all(q <= ctx.arm.upper + 1e-9))


def test_registry_matches_domain_actions() -> None:
    from tests.skills.conftest import DEMO
    from tooluse.scene import load_scene

    scene = load_scene(DEMO)
    domain = parse_domain(scene.domain.read_text(), str(scene.domain))
    assert set(SKILLS) == {a.name for a in domain.actions}


def test_pick_welds_screw_and_lifts_it(prepare) -> None:
    ctx = prepare("pick")
    z0 = ctx.world.T_world("screw1")[2, 3]
    SKILLS["pick"](ctx, "screw1", "tray1")
    assert ctx.world.held == "screw1"
    T_tcp, T_screw = ctx.arm.T_world_tip(), ctx.world.T_world("screw1")
    grip = T_screw @ ctx.scene.screw("screw1").T_screw_grip()
    assert np.linalg.norm(grip[:3, 3] - T_tcp[:3, 3]) < 1e-3  # held at its grip frame
    assert T_screw[2, 3] - z0 == pytest.approx(ctx.scene.execution.approach_distance, abs=1e-3)
    assert ("holding", "screw1") in _facts(ctx)
    assert _within_limits(ctx)


def test_insert_puts_tip_on_hole_axis_at_insert_depth(prepare) -> None:
    ctx = prepare("insert")
    SKILLS["insert"](ctx, "screw1", "hole1")
    angle, radial, depth = screw_alignment(ctx.snapshot(), ctx.scene.screw("screw1"), ctx.scene.hole("hole1"))
    assert angle < math.radians(0.2)
    assert radial < 2e-4
    assert depth == pytest.approx(ctx.scene.execution.insert_depth, abs=3e-4)
    assert ctx.world.held == "screw1"


def test_release_seats_screw_on_a_screw_joint(prepare) -> None:
    ctx = prepare("release")
    T_before = ctx.world.T_world("screw1")
    SKILLS["release"](ctx, "screw1", "hole1")
    assert ctx.world.held is None
    assert ctx.world.seated_in == {"screw1": "hole1"}
    assert ctx.world.screw_joints["screw1"].getType() == "ScrewJoint"
    assert np.allclose(ctx.world.T_world("screw1"), T_before, atol=1e-6)  # left where it was
    tcp = ctx.arm.T_world_tip()[:3, 3]
    assert tcp[2] - T_before[2, 3] > ctx.scene.execution.approach_distance  # the hand backed off
    assert is_aligned(ctx.snapshot(), ctx.scene.screw("screw1"), ctx.scene.hole("hole1"))


def test_grasp_tool_makes_tool_tip_the_controlled_frame(prepare) -> None:
    ctx = prepare("grasp-tool")
    SKILLS["grasp-tool"](ctx, "driver1", "rack1")
    assert ctx.world.held == "driver1"
    T_tip = ctx.world.T_world("driver1") @ ctx.scene.tool("driver1").T_tool_tip()
    assert np.allclose(ctx.arm.forward(ctx.q())[:3, 3], T_tip[:3, 3], atol=1e-4)
    assert ("at", "driver1", "rack1") not in _facts(ctx)


def test_engage_puts_tool_tip_in_screw_head(prepare) -> None:
    ctx = prepare("engage")
    SKILLS["engage"](ctx, "driver1", "screw1", "hole1")
    dist, angle = tool_engagement(ctx.snapshot(), ctx.scene.tool("driver1"), ctx.scene.screw("screw1"))
    assert dist < ENGAGE_DIST_TOL / 2
    assert angle < ENGAGE_ANGLE_TOL / 2
    assert ("driver1", "screw1") in ctx.snapshot().tool_welds
    # the wrist was wound to the start of its range for a long first stroke
    idx = ctx.arm.n_dofs - 1
    margin = ctx.scene.execution.ratchet_margin
    q7 = ctx.q()[idx]
    assert min(abs(q7 - (ctx.arm.lower[idx] + margin)), abs(q7 - (ctx.arm.upper[idx] - margin))) < 0.05


def test_drive_seats_screw_with_ratchet_strokes(prepare) -> None:
    ctx = prepare("drive")
    hole = ctx.scene.hole("hole1")
    SKILLS["drive"](ctx, "driver1", "screw1", "hole1")
    angle, radial, depth = screw_alignment(ctx.snapshot(), ctx.scene.screw("screw1"), hole)
    assert abs(depth - hole.seated_depth) < SEATED_TOL
    assert angle < math.radians(1.0)
    assert ctx.stats.ratchet_strokes >= 2
    assert ("screwed", "screw1", "hole1") in _facts(ctx)
    assert _within_limits(ctx)
    # the screw turned as much as it advanced: rotation = depth change / pitch turns
    joint = ctx.world.screw_joints["screw1"]
    turns = joint.getPosition(0) / (2 * math.pi)
    start_depth = ctx.scene.execution.insert_depth
    assert turns * ctx.scene.screw("screw1").pitch == pytest.approx(depth - start_depth, abs=2e-4)


def test_disengage_lifts_tool_out_of_head(prepare) -> None:
    ctx = prepare("disengage")
    SKILLS["disengage"](ctx, "driver1", "screw1")
    dist, _ = tool_engagement(ctx.snapshot(), ctx.scene.tool("driver1"), ctx.scene.screw("screw1"))
    assert dist == pytest.approx(ctx.scene.execution.approach_distance, abs=1e-3)
    assert not ctx.snapshot().tool_welds
    assert ("engaged", "driver1", "screw1") not in _facts(ctx)


def test_return_tool_stands_tool_in_rack(prepare) -> None:
    ctx = prepare("return-tool")
    SKILLS["return-tool"](ctx, "driver1", "rack1")
    rack = ctx.scene.place("rack1")
    T = ctx.world.T_world("driver1")
    assert np.hypot(T[0, 3] - rack.center[0], T[1, 3] - rack.center[1]) < 5e-3
    assert T[2, 3] == pytest.approx(ctx.scene.table.top_z + CLEARANCE, abs=1e-3)
    assert T[2, 2] > math.cos(math.radians(1.0))  # upright
    assert ctx.world.held is None
    assert {("at", "driver1", "rack1"), ("handempty",)} <= _facts(ctx)


def test_place_puts_screw_upright_in_a_spot(prepare) -> None:
    ctx = prepare("insert")  # holding screw1
    SKILLS["place"](ctx, "screw1", "spot1")
    spot = ctx.scene.place("spot1")
    T = ctx.world.T_world("screw1")
    assert np.hypot(T[0, 3] - spot.center[0], T[1, 3] - spot.center[1]) < 5e-3
    assert T[2, 2] > math.cos(math.radians(1.0))
    assert ("at", "screw1", "spot1") in _facts(ctx)
    assert ctx.world.held is None


def test_sequence_names_are_registered() -> None:
    assert {a[0] for a in SEQUENCE} <= set(SKILLS)
