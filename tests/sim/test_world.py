"""The scene's DART world (real dartpy): grasp welds, the screw joint, contact checks."""

from __future__ import annotations

import math
from pathlib import Path

import dartpy as dart
import numpy as np
import pytest

from tests.helpers import DEMO_SCENE, write_scene
from tooluse.errors import CollisionError, ToolUseError, UnknownName
from tooluse.motion import LinePath, ResolvedRateParams, follow_path
from tooluse.perception import perceive
from tooluse.scene import Scene, load_scene
from tooluse.sim import HAND, SimWorld
from tooluse.skills.moves import best_about_z, offset_along_z

ARM_BODIES = (
    "lwa4d_base_link",
    *(f"lwa4d_link_{i}" for i in range(1, 8)),
    "lwa4d_flange",
    "gripper_palm",
    "gripper_finger_left",
    "gripper_finger_right",
    "tcp",
)
HAND_BODIES = {"tcp", "gripper_palm", "gripper_finger_left", "gripper_finger_right", "lwa4d_flange", "lwa4d_link_7"}


@pytest.fixture(scope="module")
def scene() -> Scene:
    return load_scene(DEMO_SCENE)


@pytest.fixture(scope="module")
def home_world(scene: Scene) -> SimWorld:
    """One world left at home, for read-only tests."""
    return SimWorld(scene)


@pytest.fixture()
def world(scene: Scene) -> SimWorld:
    """A fresh world for tests that move things (a build takes a few ms)."""
    return SimWorld(scene)


def move_tcp(world: SimWorld, T_goal: np.ndarray, allowed=()) -> None:  # type: ignore[no-untyped-def]
    """Straight line that takes the TCP to T_goal (whatever frame the arm controls: a grasp
    controls the held object's tip), stepping the DART world."""
    ex = world.scene.execution
    params = ResolvedRateParams(dt=ex.dt, linear_speed=ex.linear_speed, angular_speed=ex.angular_speed)
    pairs = world.expand_allowed(allowed)
    q0 = world.arm.positions()
    T_goal_frame = T_goal @ world.arm.T_tip_frame
    path = LinePath(world.arm.forward(q0), T_goal_frame, params.linear_speed, params.angular_speed)
    follow_path(world.arm, q0, path, params, on_step=lambda qd, dt: world.step(qd, dt, pairs))


def go_to_grip(world: SimWorld, name: str = "screw1") -> np.ndarray:
    """Put the TCP on the screw's grip frame (from 4 cm above); return that frame."""
    spec = world.scene.screw(name)
    grip = best_about_z(world.arm.T_world_tip(), world.T_world(name) @ spec.T_screw_grip())
    move_tcp(world, offset_along_z(grip, -0.04))
    move_tcp(world, grip, allowed=[(HAND, name)])
    return grip


def set_free_pose(world: SimWorld, name: str, T: np.ndarray) -> None:
    world.body(name).getParentJoint().setTransform(dart.math.Isometry3(T))


def screw_at_hole_entry(world: SimWorld, depth: float) -> np.ndarray:
    """Stand the free screw upright on hole1's axis, its tip ``depth`` inside; return the pose."""
    hole = world.scene.hole("hole1")
    T_hole = world.T_world(hole.block) @ hole.T_block_hole()
    T = np.eye(4)
    T[:3, 3] = T_hole[:3, 3] + depth * T_hole[:3, 2]
    set_free_pose(world, "screw1", T)
    return T


def relative(world: SimWorld, a: np.ndarray, b: str) -> np.ndarray:
    return np.linalg.inv(a) @ world.T_world(b)


def pose_drift(T1: np.ndarray, T2: np.ndarray) -> tuple[float, float]:
    """(position m, rotation rad) difference of two transforms."""
    dR = T1[:3, :3].T @ T2[:3, :3]
    angle = math.acos(max(-1.0, min(1.0, (np.trace(dR) - 1) / 2)))
    return float(np.linalg.norm(T1[:3, 3] - T2[:3, 3])), angle


# ------------------------------------------------------------------ building


def test_world_skeletons(home_world: SimWorld) -> None:
    w = home_world.world
    names = [w.getSkeleton(i).getName() for i in range(w.getNumSkeletons())]
    assert names == [home_world.arm.skeleton.getName(), "table", "block1", "screw1", "driver1"]
    assert set(home_world.bodies) == {"table", "block1", "screw1", "driver1"}
    assert tuple(home_world.arm.body_names()) == ARM_BODIES
    assert home_world.arm.n_dofs == 7


def test_world_settings(home_world: SimWorld, scene: Scene) -> None:
    np.testing.assert_array_equal(home_world.world.getGravity(), np.zeros(3))
    assert home_world.world.getTimeStep() == scene.execution.dt
    assert home_world.held is None and home_world.seated_in == {}


def test_home_configuration(home_world: SimWorld, scene: Scene) -> None:
    np.testing.assert_allclose(
        home_world.arm.positions(), np.radians(scene.robot.home_deg), atol=1e-15
    )
    # the TCP hangs above the table, pointing down
    T = home_world.arm.T_world_tip()
    assert T[2, 3] > 0.1
    np.testing.assert_allclose(T[:3, 2], [0.0, 0.0, -1.0], atol=1e-9)


def test_bodies_at_their_scene_poses(home_world: SimWorld, scene: Scene) -> None:
    for spec in (*scene.screws, *scene.tools, *scene.blocks, scene.table):
        name = getattr(spec, "name", "table")
        np.testing.assert_allclose(home_world.T_world(name), spec.pose.matrix(), atol=1e-12)


def test_snapshot_reads_the_world(home_world: SimWorld) -> None:
    s = home_world.snapshot()
    assert set(s.poses) == {"screw1", "driver1"} and set(s.blocks) == {"block1"}
    np.testing.assert_array_equal(s.poses["screw1"], home_world.T_world("screw1"))
    np.testing.assert_array_equal(s.T_world_tcp, home_world.arm.T_world_tip())
    assert s.held is None and s.tool_welds == frozenset()


def test_no_contacts_at_home(home_world: SimWorld) -> None:
    assert home_world.collisions_now() == []


def test_unknown_body(home_world: SimWorld) -> None:
    with pytest.raises(UnknownName, match=r"unknown object 'screw9'; valid choices: .*screw1"):
        home_world.body("screw9")


def test_home_of_wrong_length(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("70.0, 0.0]", "70.0]"))
    with pytest.raises(ToolUseError, match=r"robot\.home: expected 7 joint angles .* got 6"):
        SimWorld(load_scene(path))


# ------------------------------------------------------------------ grasp welds


@pytest.fixture(scope="module")
def lifted(scene: Scene) -> dict:
    """Grasp screw1 at its grip frame and lift the hand 10 cm (once for the module)."""
    w = SimWorld(scene)
    grip = go_to_grip(w)
    T_tcp = w.arm.T_world_tip()
    at_grip = pose_drift(T_tcp, grip)
    screw_before = w.T_world("screw1")
    T_tcp_screw = w.grasp("screw1")
    held = w.held
    facts_held = perceive(w.snapshot(), scene)
    up = T_tcp.copy()
    up[2, 3] += 0.10
    move_tcp(w, up, allowed=[(HAND, "screw1")])
    return {
        "world": w,
        "T_tcp_screw_lifted": relative(w, w.arm.T_world_tip(), "screw1"),
        "screw_lifted": w.T_world("screw1"),
        "held_lifted": (w.held, w.snapshot().held),
        "at_grip": at_grip,
        "T_tcp_at_grasp": T_tcp,
        "screw_before": screw_before,
        "T_tcp_screw": T_tcp_screw,
        "held": held,
        "facts_held": facts_held,
    }


def test_tcp_reaches_the_grip_frame(lifted: dict) -> None:
    dp, dr = lifted["at_grip"]
    assert dp < 5e-4 and dr < 5e-3  # the motion layer's default tolerances


def test_grasp_returns_the_relative_pose(lifted: dict, scene: Scene) -> None:
    T = lifted["T_tcp_screw"]
    expected = np.linalg.inv(lifted["T_tcp_at_grasp"]) @ lifted["screw_before"]
    np.testing.assert_allclose(T, expected, atol=1e-12)
    # ... which is the inverse of the grip frame, up to the reaching tolerance
    grip_inv = np.linalg.inv(scene.screw("screw1").T_screw_grip())
    np.testing.assert_allclose(T[:3, 3], grip_inv[:3, 3], atol=5e-4)


def test_grasp_marks_held(lifted: dict) -> None:
    assert lifted["held"] == "screw1"
    assert ("holding", "screw1") in lifted["facts_held"]
    assert ("handempty",) not in lifted["facts_held"]
    assert ("at", "screw1", "tray1") not in lifted["facts_held"]


def test_held_screw_follows_the_hand(lifted: dict) -> None:
    dp, dr = pose_drift(lifted["T_tcp_screw"], lifted["T_tcp_screw_lifted"])
    assert dp < 1e-4 and dr < 1e-3
    lift = lifted["screw_lifted"][:3, 3] - lifted["screw_before"][:3, 3]
    np.testing.assert_allclose(lift, [0.0, 0.0, 0.10], atol=1e-3)
    assert lifted["held_lifted"] == ("screw1", "screw1")


def test_grasp_twice_is_refused(lifted: dict) -> None:
    with pytest.raises(ToolUseError, match="the hand already holds 'screw1'"):
        lifted["world"].grasp("driver1")


def test_release_leaves_the_object_in_place(world: SimWorld, scene: Scene) -> None:
    go_to_grip(world)
    T_tcp = world.arm.T_world_tip()
    world.grasp("screw1")
    up = T_tcp.copy()
    up[2, 3] += 0.05
    move_tcp(world, up, allowed=[(HAND, "screw1")])
    assert world.release() == "screw1"
    assert world.held is None and world.snapshot().held is None
    screw_skel = world.body("screw1").getSkeleton()
    np.testing.assert_array_equal(screw_skel.getVelocities(), np.zeros(6))
    T_released = world.T_world("screw1")
    assert T_released[2, 3] == pytest.approx(0.051, abs=1e-3)  # carried up, not reset
    for _ in range(100):
        world.step(np.zeros(7), scene.execution.dt)
    np.testing.assert_allclose(world.T_world("screw1"), T_released, atol=1e-12)
    # the hand moves away; the screw stays behind
    up2 = world.arm.T_world_tip().copy()
    up2[2, 3] += 0.05
    move_tcp(world, up2)
    np.testing.assert_allclose(world.T_world("screw1"), T_released, atol=1e-12)
    assert ("handempty",) in perceive(world.snapshot(), scene)


def test_object_poses_are_the_dart_poses_while_holding_and_after_release(world: SimWorld) -> None:
    go_to_grip(world)
    world.grasp("screw1")
    up = world.arm.T_world_tip().copy()
    up[2, 3] += 0.03
    move_tcp(world, up, allowed=[(HAND, "screw1")])
    names = ["screw1", "driver1"]
    held, other = world.object_poses(names)
    np.testing.assert_allclose(held, world.T_world("screw1"), atol=1e-12)  # the pose the step set
    np.testing.assert_array_equal(other, world.T_world("driver1"))
    # the hand moved without a world step: the held pose is read from DART again
    q = world.arm.positions()
    world.arm.set_positions(q + 0.01)
    np.testing.assert_array_equal(world.object_poses(names)[0], world.T_world("screw1"))
    world.arm.set_positions(q)
    world.step(np.zeros(7), world.scene.execution.dt)
    T_before_release = world.object_poses(names)[0]
    world.release()
    set_free_pose(world, "screw1", np.eye(4))  # moved by someone else while the hand is still
    np.testing.assert_array_equal(world.object_poses(names)[0], world.T_world("screw1"))
    assert not np.allclose(world.object_poses(names)[0], T_before_release)


def test_release_with_empty_hand_is_refused(world: SimWorld) -> None:
    with pytest.raises(ToolUseError, match="the hand holds nothing"):
        world.release()


# ------------------------------------------------------------------ the screw joint


@pytest.fixture()
def seated(world: SimWorld) -> tuple[SimWorld, np.ndarray]:
    T = screw_at_hole_entry(world, 0.002)
    world.seat_screw("screw1", "hole1")
    return world, T


def test_seat_screw_preserves_the_pose(world: SimWorld) -> None:
    T = screw_at_hole_entry(world, 0.002)
    old_body = world.body("screw1")
    world.seat_screw("screw1", "hole1")
    new_body = world.body("screw1")
    assert new_body is not old_body
    assert isinstance(new_body.getParentJoint(), dart.dynamics.ScrewJoint)
    assert new_body.getSkeleton().getName() == "block1"
    assert new_body.getName() == "screw1"
    np.testing.assert_allclose(world.T_world("screw1"), T, atol=1e-9)
    assert world.seated_in == {"screw1": "hole1"}
    names = [world.world.getSkeleton(i).getName() for i in range(world.world.getNumSkeletons())]
    assert "screw1" not in names  # the free skeleton is gone
    joint = world.screw_joints["screw1"]
    assert joint.getPosition(0) == 0.0
    assert joint.getPitch() == world.scene.screw("screw1").pitch


def test_seat_screw_preserves_a_tilted_offset_pose(world: SimWorld) -> None:
    # the swap is exact for any pose, not just one on the axis
    T = screw_at_hole_entry(world, 0.003)
    c, s = math.cos(0.3), math.sin(0.3)
    T[:3, :3] = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]) @ np.array(
        [[1.0, 0.0, 0.0], [0.0, math.cos(0.01), -math.sin(0.01)], [0.0, math.sin(0.01), math.cos(0.01)]]
    )
    T[0, 3] += 2e-4
    set_free_pose(world, "screw1", T)
    world.seat_screw("screw1", "hole1")
    np.testing.assert_allclose(world.T_world("screw1"), T, atol=1e-9)


@pytest.mark.parametrize("turns", [1.0, 0.5, 2.0, -0.25])
def test_screw_joint_advances_by_the_pitch(seated, turns: float) -> None:  # type: ignore[no-untyped-def]
    world, T0 = seated
    pitch = world.scene.screw("screw1").pitch
    hole = world.scene.hole("hole1")
    axis = (world.T_world("block1") @ hole.T_block_hole())[:3, 2]
    world.screw_joints["screw1"].setPosition(0, turns * 2 * math.pi)
    T = world.T_world("screw1")
    np.testing.assert_allclose(T[:3, 3], T0[:3, 3] + turns * pitch * axis, atol=1e-12)
    # and it turned about the hole axis by the same angle (right-handed about the axis)
    R_rel = T0[:3, :3].T @ T[:3, :3]
    angle = turns * 2 * math.pi
    a = T0[:3, :3].T @ axis
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    expected = np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K
    np.testing.assert_allclose(R_rel, expected, atol=1e-12)
    # perception sees the depth change
    assert (T[:3, 3] - T0[:3, 3]) @ axis == pytest.approx(turns * pitch, abs=1e-12)


def test_screw_depth_from_the_joint_equals_the_geometric_depth(seated) -> None:  # type: ignore[no-untyped-def]
    world, _ = seated
    hole = world.scene.hole("hole1")
    T_hole = world.T_world("block1") @ hole.T_block_hole()
    assert world.screw_depth("driver1") is None  # not a seated screw
    for turns in (0.0, 1.0, 3.7, 10.0, -0.5):
        world.screw_joints["screw1"].setPosition(0, turns * 2 * math.pi)
        geometric = float((world.T_world("screw1")[:3, 3] - T_hole[:3, 3]) @ T_hole[:3, 2])
        assert world.screw_depth("screw1") == pytest.approx(geometric, abs=1e-12)


def test_screw_joint_limits_span_entry_to_bottom(seated) -> None:  # type: ignore[no-untyped-def]
    world, T0 = seated
    hole, screw = world.scene.hole("hole1"), world.scene.screw("screw1")
    joint = world.screw_joints["screw1"]
    assert joint.areLimitsEnforced()
    T_hole = world.T_world("block1") @ hole.T_block_hole()

    def depth() -> float:
        return float((world.T_world("screw1")[:3, 3] - T_hole[:3, 3]) @ T_hole[:3, 2])

    joint.setPosition(0, joint.getPositionUpperLimit(0))
    assert depth() == pytest.approx(hole.depth, abs=1e-12)
    joint.setPosition(0, joint.getPositionLowerLimit(0))
    assert depth() == pytest.approx(0.0, abs=1e-12)
    assert joint.getPositionUpperLimit(0) == pytest.approx(
        (hole.depth - 0.002) * 2 * math.pi / screw.pitch
    )


def test_screw_joint_is_clamped_to_its_range_when_turned_by_the_tool(seated) -> None:  # type: ignore[no-untyped-def]
    """Kinematic mode: a screw turned through its weld stops at the hole's bottom."""
    world, _ = seated
    hole = world.scene.hole("hole1")
    joint = world.screw_joints["screw1"]
    T_hole = world.T_world("block1") @ hole.T_block_hole()
    for _ in range(400):  # 40 rad: far more than the hole's depth allows
        # the screw's +z points out of the hole: turning it about -z drives it in
        world.couplings.turn("screw1", world.T_world("screw1") @ _rot_z(-0.1))
    depth = float((world.T_world("screw1")[:3, 3] - T_hole[:3, 3]) @ T_hole[:3, 2])
    assert depth == pytest.approx(hole.depth, abs=1e-9)
    assert joint.getPosition(0) == pytest.approx(joint.getPositionUpperLimit(0))


def test_kinematic_world_moves_nothing_by_itself(seated) -> None:  # type: ignore[no-untyped-def]
    world, _ = seated
    joint = world.screw_joints["screw1"]
    q = joint.getPosition(0)
    joint.setVelocity(0, 20.0)
    for _ in range(100):
        world.step(np.zeros(7), world.scene.execution.dt)
    assert joint.getPosition(0) == q


def _rot_z(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    T = np.eye(4)
    T[:2, :2] = [[c, -s], [s, c]]
    return T


def test_seated_screw_cannot_be_grasped(seated) -> None:  # type: ignore[no-untyped-def]
    world, _ = seated
    with pytest.raises(ToolUseError, match="it is screwed into hole1"):
        world.grasp("screw1")


def test_seated_screw_is_aligned_and_screwed_after_turning(seated) -> None:  # type: ignore[no-untyped-def]
    world, _ = seated
    scene = world.scene
    facts = perceive(world.snapshot(), scene)
    assert ("aligned", "screw1", "hole1") in facts and ("screwed", "screw1", "hole1") not in facts
    hole, screw = scene.hole("hole1"), scene.screw("screw1")
    turns = (hole.seated_depth - 0.002) / screw.pitch
    world.screw_joints["screw1"].setPosition(0, turns * 2 * math.pi)
    assert ("screwed", "screw1", "hole1") in perceive(world.snapshot(), scene)


# ------------------------------------------------------------------ tool-to-screw welds


def put_tool_on_head(world: SimWorld) -> None:
    head = world.T_world("screw1") @ world.scene.screw("screw1").T_screw_head()
    set_free_pose(world, "driver1", head)


def test_couple_and_uncouple(seated) -> None:  # type: ignore[no-untyped-def]
    world, _ = seated
    dt = world.scene.execution.dt
    joint = world.screw_joints["screw1"]
    put_tool_on_head(world)
    assert ("engaged", "driver1", "screw1") in perceive(world.snapshot(), world.scene)
    world.couple("driver1", "screw1")
    world.couple("driver1", "screw1")  # twice: a no-op
    assert world.snapshot().tool_welds == frozenset({("driver1", "screw1")})
    rel0 = relative(world, world.T_world("screw1"), "driver1")
    tool0 = world.T_world("driver1")
    joint.setPosition(0, joint.getPosition(0) + 1.0)  # the screw turns ...
    world.step(np.zeros(7), dt)
    dp, dr = pose_drift(rel0, relative(world, world.T_world("screw1"), "driver1"))
    assert dp < 1e-9 and dr < 1e-9  # ... and carries the (not held) tool with it
    assert pose_drift(tool0, world.T_world("driver1"))[1] > 0.5

    world.uncouple("driver1", "screw1")
    assert world.snapshot().tool_welds == frozenset()
    assert joint.getVelocity(0) == 0.0
    # no weld any more: turning the screw leaves the tool where it is
    tool1 = world.T_world("driver1")
    joint.setPosition(0, joint.getPosition(0) + 1.0)
    for _ in range(5):
        world.step(np.zeros(7), dt)
    np.testing.assert_allclose(world.T_world("driver1"), tool1, atol=1e-12)
    world.uncouple("driver1", "screw1")  # not welded: a no-op


# ------------------------------------------------------------------ collisions


def drive_into_table(world: SimWorld, allowed=()) -> CollisionError:  # type: ignore[no-untyped-def]
    """Bend joint 2 forward (the arm tips down toward the table) until a contact."""
    qd = np.zeros(7)
    qd[1] = 0.4
    dt = world.scene.execution.dt
    with pytest.raises(CollisionError) as info:
        for _ in range(2000):  # 10 s at 0.4 rad/s: far past the table
            world.step(qd, dt, allowed)
    return info.value


def test_driving_the_arm_into_the_table_raises(world: SimWorld) -> None:
    err = drive_into_table(world)
    assert err.body_a in ARM_BODIES
    assert err.body_b == "table"
    assert err.depth > 0.0
    assert f"'{err.body_a}'" in str(err) and "'table'" in str(err)
    assert err.exit_code == 1
    # the arm is put back where it was before the step: not left in contact
    assert world.collisions_now() == []


def test_allowed_pairs_suppress_the_collision(world: SimWorld) -> None:
    err = drive_into_table(world)
    allowed = {frozenset((err.body_a, "table"))}
    qd = np.zeros(7)
    qd[1] = 0.4
    # the same step again: no error with the pair allowed (the contact is made) ...
    q = world.step(qd, world.scene.execution.dt, allowed)
    assert q.shape == (7,)
    touching = world.collisions_now()
    assert frozenset((err.body_a, "table")) in {frozenset((c.body_a, c.body_b)) for c in touching}
    assert world.collisions_now(allowed) == []
    # ... and an error without it
    with pytest.raises(CollisionError):
        world.step(np.zeros(7), world.scene.execution.dt)


def test_hand_pairs_allow_a_hand_contact_but_not_others(world: SimWorld) -> None:
    err = drive_into_table(world)
    assert err.body_a in HAND_BODIES  # the fingers hit first in this pose
    hand = world.expand_allowed([(HAND, "table")])
    assert world.collisions_now(hand) == []
    # keep going with the hand allowed: the next contact is not the hand's
    # (link 6 reaches the block), and every hand-table contact stays allowed
    err2 = drive_into_table(world, hand)
    pair = {err2.body_a, err2.body_b}
    assert pair & set(ARM_BODIES) and not pair & HAND_BODIES
    # the hand still rests on the table; those contacts stay allowed
    assert any(c.body_b == "table" for c in world.collisions_now())
    assert world.collisions_now(hand) == []


def test_contacts_name_the_robot_side_first(world: SimWorld) -> None:
    """Contact.body_a / CollisionError.body_a is the robot side (collision.py's contract)."""
    hand = world.expand_allowed([(HAND, "table")])
    err = drive_into_table(world, hand)  # link 6 meets block1
    assert err.body_a in ARM_BODIES, err
    assert err.body_b in {"table", "block1", "screw1", "driver1"}, err
    contacts = world.collisions_now()  # the hand-table contacts: robot side first too
    assert contacts
    for c in contacts:
        assert c.body_a in ARM_BODIES, c


def test_expand_allowed_with_hand(home_world: SimWorld) -> None:
    assert home_world.hand_bodies == HAND_BODIES
    assert home_world.expand_allowed([(HAND, "screw1")]) == {
        frozenset((b, "screw1")) for b in HAND_BODIES
    }
    assert home_world.expand_allowed([("screw1", HAND)]) == {
        frozenset((b, "screw1")) for b in HAND_BODIES
    }
    assert home_world.expand_allowed([("screw1", "table")]) == {frozenset(("screw1", "table"))}
    assert home_world.expand_allowed([]) == set()


def test_held_object_collides_as_the_robot(lifted: dict) -> None:
    """A held screw is on the robot side: pushed into the block it is a collision."""
    w = lifted["world"]
    spec = w.scene.block("block1")
    # move the screw's tip over the block, then down into the block's top face
    T = w.arm.T_world_tip().copy()
    T[0, 3], T[1, 3] = spec.pose.xyz[0] + 0.02, spec.pose.xyz[1] + 0.02
    move_tcp(w, T, allowed=[(HAND, "screw1")])
    assert w.collisions_now() == []
    down = T.copy()
    top = spec.pose.xyz[2] + spec.size[2] / 2
    down[2, 3] = top + lifted["T_tcp_screw"][2, 3] - 0.003  # tip 3 mm inside the block
    with pytest.raises(CollisionError) as info:
        move_tcp(w, down, allowed=[(HAND, "screw1")])
    assert (info.value.body_a, info.value.body_b) == ("screw1", "block1")
