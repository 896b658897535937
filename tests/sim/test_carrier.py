"""Kinematic grasps carry the object's shapes on a body of the arm (tooluse.sim.carrier)."""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers import DEMO_SCENE
from tests.sim.test_world import go_to_grip, move_tcp
from tooluse.scene import load_scene
from tooluse.sim import HAND, SimWorld
from tooluse.sim.carrier import Carriers


def shape_poses(bn) -> list[tuple[str, np.ndarray]]:  # type: ignore[no-untyped-def]
    out = []
    for i in range(bn.getNumShapeNodes()):
        sn = bn.getShapeNode(i)
        if sn.hasCollisionAspect():
            out.append((type(sn.getShape()).__name__, sn.getWorldTransform().matrix()))
        del sn
    return out


@pytest.fixture()
def world() -> SimWorld:
    return SimWorld(load_scene(DEMO_SCENE))


def test_the_carrier_holds_the_object_shapes_where_the_object_is(world: SimWorld) -> None:
    go_to_grip(world)
    T_before = world.T_world("screw1")
    object_shapes = shape_poses(world.body("screw1"))
    world.grasp("screw1")
    carrier = world.hand.carrier
    assert carrier.getName() == "screw1" and carrier.getSkeleton() is world.arm.skeleton
    carried = shape_poses(carrier)
    assert [k for k, _ in carried] == [k for k, _ in object_shapes] and carried
    for (_, T_c), (_, T_o) in zip(carried, object_shapes):
        np.testing.assert_allclose(T_c, T_o, atol=1e-12)
    np.testing.assert_allclose(world.T_world("screw1"), T_before, atol=1e-12)
    # the arm moves it: the carried pose is the hand's times the grasp, and the object's
    # own body is not moved until the release puts it where the hand left it
    up = world.arm.T_world_tip().copy()
    up[2, 3] += 0.04
    move_tcp(world, up, allowed=[(HAND, "screw1")])
    T_carried = world.T_world("screw1")
    assert T_carried[2, 3] == pytest.approx(T_before[2, 3] + 0.04, abs=1e-3)
    np.testing.assert_allclose(world.body("screw1").getTransform().matrix(), T_before, atol=1e-12)
    world.release()
    np.testing.assert_allclose(world.body("screw1").getTransform().matrix(), T_carried, atol=1e-12)
    assert shape_poses(carrier) == []  # the carrier gave its shapes up
    # the released screw is a world body again, its carrier is off the robot side
    monitor = world.collisions
    assert "screw1" in {b.getName() for b in monitor.world_bodies}
    assert "screw1" not in {b.getName() for b in monitor.robot_bodies}
    assert monitor.robot_group.getNumShapeFrames() == len(shape_poses_of_robot(world))


def shape_poses_of_robot(world: SimWorld) -> list:  # type: ignore[type-arg]
    return [p for bn in world.arm.bodies() for p in shape_poses(bn)]


def test_a_second_grasp_reuses_the_carrier(world: SimWorld) -> None:
    n_bodies = world.arm.skeleton.getNumBodyNodes()
    n_shapes = len(shape_poses(world.body("screw1")))
    for _ in range(3):
        go_to_grip(world)
        world.grasp("screw1")
        assert len(shape_poses(world.hand.carrier)) == n_shapes
        world.release()
    assert world.arm.skeleton.getNumBodyNodes() == n_bodies + 1


def test_no_carrier_for_a_name_the_arm_already_has(world: SimWorld) -> None:
    carriers = Carriers(world.arm)
    link = world.arm.skeleton.getBodyNode(1).getName()
    assert carriers.attach(link, world.body("screw1"), np.eye(4)) is None
    assert carriers.attach("screw1", world.body("screw1"), np.eye(4)) is not None
