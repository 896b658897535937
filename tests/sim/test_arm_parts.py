"""The base and the hand of both arms, from their skeletons' structure."""

from __future__ import annotations

import dartpy as dart
import numpy as np
import pytest

from tests.helpers import DEMO_SCENE, ROOT
from tooluse.scene import load_scene
from tooluse.sim.arm_parts import base_body_names, hand_body_names
from tooluse.sim.arm_loading import load_scene_arm

SCENES = {"lwa4d": DEMO_SCENE, "panda": ROOT / "worlds" / "screwdriver_panda.toml"}
EXPECTED = {
    # root + the link the vertical first joint turns; tip + fixed/locked attachments
    "lwa4d": (["lwa4d_base_link", "lwa4d_link_1"],
              {"tcp", "gripper_palm", "gripper_finger_left", "gripper_finger_right", "lwa4d_flange", "lwa4d_link_7"}),
    "panda": (["panda_link0", "panda_link1"],
              {"panda_hand_tcp", "panda_hand", "panda_leftfinger", "panda_rightfinger", "panda_link8", "panda_link7"}),
}


@pytest.mark.parametrize("arm_name", sorted(SCENES))
def test_base_and_hand_bodies(arm_name: str) -> None:
    arm = load_scene_arm(load_scene(SCENES[arm_name]).robot, visuals=False)
    base, hand = EXPECTED[arm_name]
    assert base_body_names(arm) == base
    assert hand_body_names(arm) == hand
    # the hand holds no body a moving arm joint turns relative to the tip
    for name in hand:
        assert name not in {arm.skeleton.getJoint(j).getChildBodyNode().getName() for j in arm.joint_names[:-1]}


def test_a_tilted_first_joint_keeps_only_the_root_on_the_table() -> None:
    arm = load_scene_arm(load_scene(DEMO_SCENE).robot, visuals=False)
    root_joint = arm.skeleton.getRootJoint()
    T = dart.math.Isometry3()
    T.set_rotation(dart.math.eulerXYZToMatrix(np.array([0.3, 0.0, 0.0])))
    root_joint.setTransformFromParentBodyNode(T)
    assert base_body_names(arm) == ["lwa4d_base_link"]
