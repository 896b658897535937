"""Support surfaces (pure geometry) and what perception makes of objects resting on a fixture."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from tests.helpers import ROOT
from tooluse.geometry import transform_from_xyz_rpy_deg
from tooluse.perception import RESTING_TOL, Snapshot, perceive
from tooluse.scene import TABLE_REGION_HEIGHT, FixtureSpec, PlaceSpec, Pose, Scene, load_scene
from tooluse.scene.supports import region_support, support_under, vertical_span

ROS = ROOT / "worlds" / "rack_on_stand.toml"


@pytest.fixture(scope="module")
def scene() -> Scene:
    return load_scene(ROS)


def test_vertical_span_of_an_upright_and_a_tilted_box() -> None:
    T = transform_from_xyz_rpy_deg((0.0, 0.0, 0.5), (0.0, 0.0, 30.0))
    assert vertical_span(T, (0.2, 0.2, 0.1), 0.05, 0.05) == pytest.approx((0.45, 0.55))
    assert vertical_span(T, (0.2, 0.2, 0.1), 0.2, 0.0) is None  # beyond its (turned) side
    # turned 45° about x: at the centre the line crosses the square's diagonal
    T = transform_from_xyz_rpy_deg((0.0, 0.0, 0.5), (45.0, 0.0, 0.0))
    low, high = vertical_span(T, (0.1, 0.1, 0.1), 0.0, 0.0)
    assert (low, high) == pytest.approx((0.5 - 0.05 * 2**0.5, 0.5 + 0.05 * 2**0.5))
    low, high = vertical_span(T, (0.1, 0.1, 0.1), 0.0, 0.05)  # off centre: the sloping faces
    assert high - low == pytest.approx(0.1 * 2**0.5 - 2 * 0.05)


def test_the_highest_top_not_above_the_limit_carries(scene: Scene) -> None:
    x, y = 0.40, -0.20  # over the stand (top 0.08) on the table (top 0)
    assert support_under(scene, x, y) == ("stand1", pytest.approx(0.08))
    assert support_under(scene, x, y, 0.05) == ("table", pytest.approx(0.0))
    assert support_under(scene, 0.0, 0.0) == ("table", pytest.approx(0.0))
    assert support_under(scene, 3.0, 0.0) is None  # off the table
    assert region_support(scene, scene.place("rack1")) == ("stand1", pytest.approx(0.08))
    assert region_support(scene, scene.place("tray1")) == ("table", pytest.approx(0.0))


def test_a_region_between_two_shelf_boards_stands_on_the_lower_one(scene: Scene) -> None:
    boards = (FixtureSpec("lower", Pose((1.0, 1.0, 0.05)), (0.2, 0.2, 0.02)),
              FixtureSpec("upper", Pose((1.0, 1.0, 0.35)), (0.2, 0.2, 0.02)))
    shelf = dataclasses.replace(scene, fixtures=boards)
    between = PlaceSpec("shelf_spot", "spot", (1.0, 1.0, 0.15), (0.1, 0.1, 0.18))
    assert region_support(shelf, between) == ("lower", pytest.approx(0.06))
    above = PlaceSpec("top_spot", "spot", (1.0, 1.0, 0.42), (0.1, 0.1, 0.10))
    assert region_support(shelf, above) == ("upper", pytest.approx(0.36))


def snapshot(scene: Scene, tool_at: tuple[float, float, float]) -> Snapshot:
    poses = {"screw1": np.eye(4), "driver1": np.eye(4)}
    poses["screw1"][:3, 3] = scene.screw("screw1").pose.xyz
    poses["driver1"][:3, 3] = tool_at
    blocks = {b.name: b.pose.matrix() for b in scene.blocks}
    return Snapshot(0.0, poses, blocks, np.eye(4), None)


def test_an_object_in_the_rack_on_the_stand_is_at_the_rack(scene: Scene) -> None:
    facts = perceive(snapshot(scene, (0.40, -0.20, 0.081)), scene)
    assert ("at", "driver1", "rack1") in facts
    assert ("at", "driver1", "table") not in facts


def test_a_loose_object_on_a_stand_outside_every_place_is_at_table(scene: Scene) -> None:
    """Knocked onto the stand's corner (out of the rack region): still on a surface, so it
    can be picked up, like an object on the table top outside every place."""
    stand = dataclasses.replace(scene.fixture("stand1"), pose=Pose((0.40, -0.20, 0.15)), size=(0.2, 0.2, 0.3))
    tall = dataclasses.replace(scene, fixtures=(stand,), places=tuple(p for p in scene.places if p.name != "rack1"))
    on_top = (0.47, -0.27, 0.301)  # 30 cm up: above the table region (10 cm)
    assert on_top[2] > TABLE_REGION_HEIGHT
    assert ("at", "driver1", "table") in perceive(snapshot(tall, on_top), tall)
    floating = (0.47, -0.27, 0.30 + TABLE_REGION_HEIGHT + 0.01)
    assert not any(f[0] == "at" and f[1] == "driver1" for f in perceive(snapshot(tall, floating), tall))
    below = (0.47, -0.27, 0.30 - RESTING_TOL - 0.01)  # inside the stand: resting on nothing
    assert not any(f[0] == "at" and f[1] == "driver1" for f in perceive(snapshot(tall, below), tall))


def test_a_loose_screw_standing_on_a_blocks_top_is_at_table(scene: Scene) -> None:
    """A screw left standing beside a hole on the block's top (0.05 m, 40 cm above nothing
    named) is loose on a surface, so it can be picked up; perception takes the block's top
    where the block is now, not where the scene put it."""
    block = scene.block("block1")
    top = block.pose.xyz[2] + block.size[2] / 2
    snap = snapshot(scene, (0.40, -0.20, 0.001))
    snap.poses["screw1"][:3, 3] = (block.pose.xyz[0] + 0.008, block.pose.xyz[1], top + 0.001)
    facts = perceive(snap, scene)
    assert ("at", "screw1", "table") in facts
    moved = {"block1": snap.blocks["block1"].copy()}
    moved["block1"][:3, 3] += (0.0, 0.0, -0.02)  # the block now 2 cm lower: the screw floats above it
    lifted = Snapshot(0.0, snap.poses, moved, np.eye(4), None)
    assert ("at", "screw1", "table") in perceive(lifted, scene)  # still within the table region (10 cm)
    high = dataclasses.replace(block, pose=Pose((block.pose.xyz[0], block.pose.xyz[1], 0.20)), size=(0.08, 0.08, 0.04))
    tall = dataclasses.replace(scene, blocks=(high,))
    on_top = snapshot(tall, (0.40, -0.20, 0.001))
    on_top.poses["screw1"][:3, 3] = (block.pose.xyz[0] + 0.02, block.pose.xyz[1], 0.221)  # 22 cm up, on its top
    assert on_top.poses["screw1"][2, 3] > TABLE_REGION_HEIGHT
    assert ("at", "screw1", "table") in perceive(on_top, tall)
    away = {"block1": on_top.blocks["block1"].copy()}
    away["block1"][:3, 3] += (0.3, 0.0, 0.0)  # the block moved away: the screw rests on nothing
    assert not any(f[0] == "at" and f[1] == "screw1"
                   for f in perceive(Snapshot(0.0, on_top.poses, away, np.eye(4), None), tall))
