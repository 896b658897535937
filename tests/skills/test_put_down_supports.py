"""Putting down onto the support surface under a region: a stand, a shelf board, the table."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.helpers import write_scene
from tests.skills.conftest import WORLDS, prepared
from tooluse.perception import perceive
from tooluse.skills import SKILLS
from tooluse.skills.grasping import CLEARANCE

RACK_ON_STAND = WORLDS / "rack_on_stand.toml"


def test_the_tool_is_returned_onto_the_stand_at_the_stands_height() -> None:
    ctx = prepared("return-tool", RACK_ON_STAND)
    stand = ctx.scene.fixture("stand1")
    top = stand.pose.xyz[2] + stand.size[2] / 2
    SKILLS["return-tool"](ctx, "driver1", "rack1")
    tip = ctx.world.T_world("driver1")[:3, 3]
    assert tip[2] == pytest.approx(top + CLEARANCE, abs=0.2e-3)  # on the stand, not the table (z 0)
    assert tip[:2] == pytest.approx(ctx.scene.place("rack1").center[:2], abs=0.5e-3)
    facts = perceive(ctx.snapshot(), ctx.scene)
    assert ("at", "driver1", "rack1") in facts and ("handempty",) in facts
    assert ctx.world.collisions_now() == []


STAND = """
[[fixture]]
name = "stand2"
xyz = [0.30, 0.10, 0.03]
size = [0.12, 0.12, 0.06]
"""


def test_a_screw_is_placed_on_a_stand_under_a_spot(tmp_path: Path) -> None:
    spot = ("xyz = [0.30, 0.10, 0.03]\nsize = [0.10, 0.10, 0.06]", "xyz = [0.30, 0.10, 0.09]\nsize = [0.10, 0.10, 0.06]")
    path = write_scene(tmp_path, spot, append=STAND)
    ctx = prepared("insert", path)  # the screw is picked from its tray
    SKILLS["place"](ctx, "screw1", "spot1")
    tip = ctx.world.T_world("screw1")[:3, 3]
    assert tip[2] == pytest.approx(0.06 + CLEARANCE, abs=0.2e-3)  # on the stand's top (0.06)
    facts = perceive(ctx.snapshot(), ctx.scene)
    assert ("at", "screw1", "spot1") in facts and ("at", "screw1", "table") not in facts
    SKILLS["pick"](ctx, "screw1", "spot1")  # and taken from the stand again
    assert ctx.world.held == "screw1"
