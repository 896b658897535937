"""The grasp owns the controlled frame: set on the arm and on its kinematic copy."""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers import DEMO_SCENE
from tests.sim.test_world import go_to_grip
from tooluse.errors import ToolUseError
from tooluse.scene import load_scene
from tooluse.sim import SimWorld


@pytest.fixture()
def world() -> SimWorld:
    return SimWorld(load_scene(DEMO_SCENE))


def test_a_grasp_controls_the_held_tip_on_the_arm_and_its_copy(world: SimWorld) -> None:
    go_to_grip(world)
    tcp = world.arm.frame_name
    T_tcp_screw = world.grasp("screw1")
    T_tip_expected = world.arm.T_world_tip() @ T_tcp_screw @ world.scene.screw("screw1").T_screw_tip()
    copy = world.kinematic_copy()
    for arm in (world.arm, copy):
        assert arm.frame_name == "screw1 tip"
        np.testing.assert_allclose(arm.forward(world.arm.positions()), T_tip_expected, atol=1e-12)
    world.release()
    for arm in (world.arm, world.kinematic_copy()):
        assert arm.frame_name == tcp
        np.testing.assert_array_equal(arm.T_tip_frame, np.eye(4))


def test_update_controlled_frame_follows_a_slip(world: SimWorld) -> None:
    """After the object moved in the hand, the controlled tip is where it sits now."""
    go_to_grip(world)
    world.grasp("screw1")
    world.release()
    T = world.T_world("screw1").copy()
    T[:3, 3] += 0.004 * world.arm.T_world_tip()[:3, 2]  # 4 mm along the approach axis
    world.set_object_pose("screw1", T)
    world.grasp("screw1")
    world.update_controlled_frame()
    T_tip = T @ world.scene.screw("screw1").T_screw_tip()
    np.testing.assert_allclose(world.arm.forward(world.arm.positions()), T_tip, atol=1e-12)
    np.testing.assert_allclose(world.kinematic_copy().forward(world.arm.positions()), T_tip, atol=1e-12)


def test_a_second_grasp_and_an_empty_release_are_refused(world: SimWorld) -> None:
    with pytest.raises(ToolUseError, match="the hand holds nothing"):
        world.release()
    go_to_grip(world)
    world.grasp("screw1")
    with pytest.raises(ToolUseError, match="already holds 'screw1'"):
        world.grasp("driver1")
    assert world.held == "screw1" and world.arm.frame_name == "screw1 tip"
