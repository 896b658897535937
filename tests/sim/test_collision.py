"""The two ways of leaving allowed contact pairs out give the same contacts."""

from __future__ import annotations

import dartpy as dart
import numpy as np
import pytest

from tests.helpers import DEMO_SCENE
from tooluse.scene import load_scene
from tooluse.sim import HAND, CollisionMonitor, SimWorld
from tooluse.sim.arm_parts import base_body_names
from tooluse.sim.collision import MAX_CONTACTS


@pytest.fixture()
def world() -> SimWorld:
    return SimWorld(load_scene(DEMO_SCENE))  # kinematic: its monitors use a collision filter


def unfiltered_twin(world: SimWorld) -> CollisionMonitor:
    """A monitor of the same bodies that drops allowed contacts after FCL reports them."""
    twin = CollisionMonitor(world.arm.bodies(), world.bodies.values(), filtered=False)
    for name in base_body_names(world.arm):
        twin.allow_always(world.arm.skeleton.getBodyNode(name), world.bodies["table"])
    return twin


def pairs(contacts) -> set[tuple[str, str]]:  # type: ignore[no-untyped-def]
    return {(c.body_a, c.body_b) for c in contacts}


def deepest(contacts) -> dict[tuple[str, str], float]:  # type: ignore[no-untyped-def]
    out: dict[tuple[str, str], float] = {}
    for c in contacts:
        out[(c.body_a, c.body_b)] = max(c.depth, out.get((c.body_a, c.body_b), 0.0))
    return out


def test_filtered_and_unfiltered_checks_agree_along_a_motion_into_the_table(world: SimWorld) -> None:
    assert world.collisions.filtered
    twin = unfiltered_twin(world)
    hand = world.expand_allowed([(HAND, "table")])
    q = world.arm.positions()
    seen_contact = seen_hand_only = False
    for _ in range(400):  # joint 2 tips the arm forward, down onto the table and the block
        q = q + np.array([0.0, 0.004, 0.0, 0.0, 0.0, 0.0, 0.0])
        world.arm.set_positions(q)
        for allowed in ((), hand):
            got, expected = world.collisions.check(allowed), twin.check(allowed)
            assert pairs(got) == pairs(expected)
            if len(expected) < MAX_CONTACTS:  # (FCL's cap on reported contacts not reached)
                assert deepest(got) == pytest.approx(deepest(expected), abs=1e-12)
        everything = pairs(world.collisions.check(()))
        seen_contact |= bool(everything)
        seen_hand_only |= bool(everything) and not world.collisions.check(hand)
        if len(everything) > 3:
            break
    assert seen_contact and seen_hand_only  # both kinds of state were compared


def test_the_filter_follows_grasps(world: SimWorld) -> None:
    """An object moved to the robot side is checked as the robot; the blacklist follows."""
    link = world.arm.skeleton.getBodyNode("lwa4d_link_3")
    tool = world.body("driver1")
    tool.getParentJoint().setTransform(dart.math.Isometry3(link.getTransform().matrix()))
    touching = pairs(world.collisions.check(()))
    assert ("lwa4d_link_3", "driver1") in touching
    allowed = world.expand_allowed([("lwa4d_link_3", "driver1")])
    assert ("lwa4d_link_3", "driver1") not in pairs(world.collisions.check(allowed))
    twin = unfiltered_twin(world)
    assert pairs(twin.check(allowed)) == pairs(world.collisions.check(allowed))
    for monitor in (world.collisions, twin):  # as a grasp does
        monitor.move_to_robot_side(tool)
    assert not any("driver1" in pair for pair in pairs(world.collisions.check(())))
    assert pairs(world.collisions.check(())) == pairs(twin.check(()))
    for monitor in (world.collisions, twin):  # and a release
        monitor.move_to_world_side(tool)
    assert ("lwa4d_link_3", "driver1") in pairs(world.collisions.check(()))
    assert pairs(world.collisions.check(())) == pairs(twin.check(()))
