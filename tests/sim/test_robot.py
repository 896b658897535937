"""The LWA-4D URDF and the DART arm adapter, checked against real dartpy."""

from __future__ import annotations

from pathlib import Path

import dartpy as dart
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tooluse.errors import InputError, UnknownName
from tooluse.sim import DartArm, RobotModelError, load_arm

URDF = Path(__file__).resolve().parents[2] / "worlds" / "robots" / "lwa4d.urdf"
HALF_PI = np.pi / 2

# The 2015 ROS description of the LWA-4D (schunk_description): origin xyz, origin rpy, +-limit,
# velocity, effort per joint, written out independently of worlds/robots/lwa4d.urdf.
TABLE = [
    ((0, 0, 0), (0, 0, 0), 3.1216, 0.43633, 216.0),
    ((0, 0, 0.240), (-HALF_PI, -HALF_PI, 0), 2.12, 0.43633, 216.0),
    ((0, 0, 0), (HALF_PI, 0, HALF_PI), 3.1216, 0.4189, 81.5),
    ((0, 0, 0.328), (-HALF_PI, -HALF_PI, 0), 2.16, 0.4189, 81.5),
    ((0, 0, 0), (HALF_PI, 0, HALF_PI), 3.1216, 0.43633, 20.7),
    ((0, 0, 0.323), (-HALF_PI, -HALF_PI, 0), 2.07, 1.2566, 15.0),
    ((0, 0, 0), (HALF_PI, 0, HALF_PI), 2.94, 1.2566, 15.0),
]
JOINTS = tuple(f"lwa4d_joint_{i}" for i in range(1, 8))
MASSES = {f"lwa4d_link_{i}": m for i, m in enumerate([3.6, 2.0, 2.0, 1.2, 1.2, 1.9, 0.05], 1)}


def transform(xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0)) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = Rotation.from_euler("xyz", rpy).as_matrix()  # URDF rpy: Rz Ry Rx
    T[:3, 3] = xyz
    return T


@pytest.fixture()
def arm() -> DartArm:
    return load_arm(URDF)


def random_q(arm: DartArm, rng: np.random.Generator) -> np.ndarray:
    return rng.uniform(0.8 * arm.lower, 0.8 * arm.upper)


def fd_jacobian(arm: DartArm, q: np.ndarray, h: float = 1e-6) -> np.ndarray:
    """Central differences of forward(): linear rows from positions, angular from rotations."""
    J = np.zeros((6, arm.n_dofs))
    for i in range(arm.n_dofs):
        dq = np.zeros(arm.n_dofs)
        dq[i] = h
        Tp, Tm = arm.forward(q + dq), arm.forward(q - dq)
        J[:3, i] = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
        J[3:, i] = Rotation.from_matrix(Tp[:3, :3] @ Tm[:3, :3].T).as_rotvec() / (2 * h)
    return J


def make_world(arm: DartArm) -> dart.simulation.World:
    world = dart.simulation.World()
    world.setGravity([0.0, 0.0, -9.81])
    world.setTimeStep(1e-3)
    world.addSkeleton(arm.skeleton)
    return world


# -- the model ---------------------------------------------------------------------


def test_loads_seven_dofs_with_table_names_and_limits(arm: DartArm) -> None:
    assert arm.n_dofs == 7 and arm.skeleton.getNumDofs() == 7
    assert arm.joint_names == JOINTS
    np.testing.assert_array_equal(arm.dof_indices, np.arange(7))
    limits = np.array([row[2] for row in TABLE])
    np.testing.assert_allclose(arm.upper, limits, atol=1e-12)
    np.testing.assert_allclose(arm.lower, -limits, atol=1e-12)
    np.testing.assert_allclose(arm.velocity_limits, [row[3] for row in TABLE], atol=1e-12)
    assert arm.frame_name == "tcp" and arm.tip_body.getName() == "tcp"


def test_joint_origins_efforts_damping_and_enforcement(arm: DartArm) -> None:
    skel = arm.skeleton
    for name, (xyz, rpy, _, _, effort) in zip(JOINTS, TABLE):
        joint = skel.getJoint(name)
        assert joint.getType() == "RevoluteJoint"
        np.testing.assert_allclose(
            joint.getTransformFromParentBodyNode().matrix(), transform(xyz, rpy), atol=1e-12
        )
        np.testing.assert_allclose(joint.getAxis(), [0, 0, 1])
        assert joint.getForceUpperLimit(0) == pytest.approx(effort)
        assert joint.getDampingCoefficient(0) > 0
        assert joint.areLimitsEnforced()
        assert joint.getActuatorType() == dart.dynamics.ActuatorType.VELOCITY


def test_root_is_fixed_and_holds_under_gravity(arm: DartArm) -> None:
    skel = arm.skeleton
    assert skel.getRootJoint().getType() == "WeldJoint"
    assert all(skel.getJoint(i).getType() != "FreeJoint" for i in range(skel.getNumJoints()))
    q0 = np.array([0.3, 0.8, -0.4, 1.2, 0.2, -0.7, 0.5])
    arm.set_positions(q0)
    T_base, T_tcp = skel.getRootBodyNode().getTransform().matrix(), arm.T_world_tip()
    world = make_world(arm)
    for _ in range(200):
        world.step()
    np.testing.assert_allclose(skel.getRootBodyNode().getTransform().matrix(), T_base, atol=1e-12)
    np.testing.assert_allclose(arm.T_world_tip(), T_tcp, atol=1e-12)
    np.testing.assert_allclose(arm.positions(), q0, atol=1e-12)


@pytest.mark.parametrize(
    "link, z",
    [
        ("lwa4d_link_2", 0.240),
        ("lwa4d_link_3", 0.240),
        ("lwa4d_link_4", 0.568),
        ("lwa4d_link_5", 0.568),
        ("lwa4d_link_6", 0.891),
        ("lwa4d_link_7", 0.891),
        ("lwa4d_flange", 0.9734),
        ("tcp", 1.0934),
    ],
)
def test_upright_at_zero(arm: DartArm, link: str, z: float) -> None:
    arm.set_positions(np.zeros(7))
    p = arm.skeleton.getBodyNode(link).getTransform().matrix()[:3, 3]
    np.testing.assert_allclose(p, [0, 0, z], atol=1e-12)


def test_tcp_pose_at_zero_is_identity_orientation(arm: DartArm) -> None:
    np.testing.assert_allclose(arm.forward(np.zeros(7)), transform((0, 0, 1.0934)), atol=1e-12)
    np.testing.assert_allclose(
        arm.skeleton.getBodyNode("lwa4d_flange").getTransform().matrix(),
        transform((0, 0, 0.9734)),
        atol=1e-12,
    )


def test_gripper_geometry(arm: DartArm) -> None:
    T_flange = arm.skeleton.getBodyNode("lwa4d_flange").getTransform().matrix()
    for name, x in (("gripper_finger_left", 0.022), ("gripper_finger_right", -0.022)):
        body = arm.skeleton.getBodyNode(name)
        T = np.linalg.inv(T_flange) @ body.getTransform().matrix()
        np.testing.assert_allclose(T, transform((x, 0, 0.10)), atol=1e-12)
        shape = body.getShapeNode(0).getShape()
        np.testing.assert_allclose(shape.getSize(), [0.01, 0.02, 0.06])
    palm = arm.skeleton.getBodyNode("gripper_palm").getShapeNode(0)
    assert palm.getShape().getRadius() == pytest.approx(0.04)
    assert palm.getShape().getHeight() == pytest.approx(0.06)
    np.testing.assert_allclose(palm.getRelativeTransform().matrix()[:3, 3], [0, 0, 0.03])


def test_every_link_has_visual_and_collision_shapes(arm: DartArm) -> None:
    for body in arm.bodies():
        if body.getName() in ("lwa4d_flange", "tcp"):
            continue
        nodes = [body.getShapeNode(i) for i in range(body.getNumShapeNodes())]
        assert any(n.hasVisualAspect() for n in nodes), body.getName()
        assert any(n.hasCollisionAspect() for n in nodes), body.getName()


def test_masses_and_inertias(arm: DartArm) -> None:
    skel = arm.skeleton
    assert 12.0 < skel.getMass() < 25.0  # 16.45 kg: base 4, arm 11.95, gripper 0.5
    for name, mass in MASSES.items():
        assert skel.getBodyNode(name).getMass() == pytest.approx(mass)
    for body in arm.bodies():
        if body.getMass() < 1e-3:  # frame links: lwa4d_flange, tcp
            assert body.getName() in ("lwa4d_flange", "tcp")
            continue
        inertia = body.getInertia().getMoment()
        assert np.all(np.linalg.eigvalsh(inertia) > 0), body.getName()
        assert not np.allclose(inertia, np.eye(3)), body.getName()
        assert np.max(inertia) < body.getMass() * 0.1, body.getName()  # about its COM, small
    # link 1's main cylinder: r 0.06, h 0.125, along z
    m, r, h = 3.6, 0.06, 0.125
    np.testing.assert_allclose(
        np.diag(skel.getBodyNode("lwa4d_link_1").getInertia().getMoment()),
        [m * (3 * r * r + h * h) / 12, m * (3 * r * r + h * h) / 12, m * r * r / 2],
        rtol=1e-6,
    )


# -- kinematics ----------------------------------------------------------------------


def test_base_placement() -> None:
    T_world_base = transform((0.5, -0.2, 0.75), (0.1, -0.2, 0.7))
    placed = load_arm(URDF, T_world_base)
    at_origin = load_arm(URDF)
    q = np.array([0.4, -0.5, 0.3, 1.1, -0.2, 0.6, 0.9])
    np.testing.assert_allclose(placed.forward(q), T_world_base @ at_origin.forward(q), atol=1e-12)
    J0 = at_origin.jacobian(q)
    R = T_world_base[:3, :3]
    np.testing.assert_allclose(placed.jacobian(q), np.vstack((R @ J0[:3], R @ J0[3:])), atol=1e-12)


def test_jacobian_matches_finite_differences(arm: DartArm) -> None:
    rng = np.random.default_rng(7)
    for _ in range(10):
        q = random_q(arm, rng)
        J = arm.jacobian(q)
        assert J.shape == (6, 7)
        np.testing.assert_allclose(J, fd_jacobian(arm, q), atol=1e-6)


def test_jacobian_with_controlled_frame_offset(arm: DartArm) -> None:
    T_tcp_tip = transform((0.02, -0.01, 0.15), (0.3, -0.5, 1.0))
    arm.set_controlled_frame("screw_tip", T_tcp_tip)
    assert arm.frame_name == "screw_tip"
    np.testing.assert_allclose(arm.T_tip_frame, T_tcp_tip)
    rng = np.random.default_rng(11)
    for _ in range(10):
        q = random_q(arm, rng)
        np.testing.assert_allclose(arm.forward(q), arm.T_world_tip() @ T_tcp_tip, atol=1e-12)
        np.testing.assert_allclose(arm.jacobian(q), fd_jacobian(arm, q), atol=1e-6)
    arm.reset_controlled_frame()
    assert arm.frame_name == "tcp"
    q = random_q(arm, rng)
    np.testing.assert_allclose(arm.forward(q), arm.T_world_tip(), atol=1e-15)


def test_sub_chain_and_locked_joints() -> None:
    """A chain that is not the whole skeleton exercises the indexed paths."""
    arm = load_arm(URDF, base_link="lwa4d_link_2", locked_joints=["lwa4d_joint_6"])
    assert arm.joint_names == ("lwa4d_joint_3", "lwa4d_joint_4", "lwa4d_joint_5", "lwa4d_joint_7")
    np.testing.assert_array_equal(arm.dof_indices, [2, 3, 4, 6])
    locked = dart.dynamics.ActuatorType.LOCKED
    for name in ("lwa4d_joint_1", "lwa4d_joint_2", "lwa4d_joint_6"):
        assert arm.skeleton.getJoint(name).getActuatorType() == locked
    arm.skeleton.setPositions(np.array([0.3, -0.6, 0, 0, 0, 0.4, 0]))
    arm.invalidate_cache()
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = random_q(arm, rng)
        J = arm.jacobian(q)
        assert J.shape == (6, 4)
        np.testing.assert_allclose(J, fd_jacobian(arm, q), atol=1e-6)
        arm.forward(q)
        np.testing.assert_array_equal(arm.positions(), q)
    full = arm.skeleton.getPositions()
    np.testing.assert_allclose(full[[0, 1, 5]], [0.3, -0.6, 0.4])  # untouched


def test_cache_follows_the_simulation(arm: DartArm) -> None:
    q0 = np.zeros(7)
    T0 = arm.forward(q0)
    world = make_world(arm)
    arm.set_velocity_commands(np.full(7, 0.2))
    for _ in range(50):
        world.step()
    q = arm.positions()
    assert not np.allclose(q, q0)
    np.testing.assert_allclose(arm.forward(q), arm.T_world_tip())
    np.testing.assert_allclose(arm.forward(q0), T0, atol=1e-15)  # set again, not cached


# -- simulation ----------------------------------------------------------------------


def test_velocity_commands_are_exact(arm: DartArm) -> None:
    q0 = np.array([0.2, 0.5, -0.3, 1.0, 0.1, -0.4, 0.3])
    qdot = np.array([0.4, -0.3, 0.35, -0.41, 0.2, 1.2, -1.25])
    assert np.all(np.abs(qdot) <= arm.velocity_limits)
    arm.set_positions(q0)
    world = make_world(arm)
    arm.set_velocity_commands(qdot)
    for _ in range(100):
        world.step(False)  # resetCommand=False: keep the command for the next step
    np.testing.assert_allclose(arm.positions() - q0, qdot * 0.1, rtol=0, atol=1e-12)
    np.testing.assert_allclose(arm.velocities(), qdot, rtol=0, atol=1e-12)


def test_velocity_commands_recommanded_every_step(arm: DartArm) -> None:
    q0 = np.array([-0.2, 0.4, 0.3, -1.0, 0.5, 0.4, -0.3])
    qdot = np.array([-0.43, 0.43, -0.41, 0.41, -0.43, -1.25, 1.25])
    arm.set_positions(q0)
    world = make_world(arm)
    for _ in range(100):
        arm.set_velocity_commands(qdot)
        world.step()
    np.testing.assert_allclose(arm.positions() - q0, qdot * 0.1, rtol=0, atol=1e-12)


def test_plain_world_step_clears_commands(arm: DartArm) -> None:
    """DART trap: World.step() resets the commands after integrating (resetCommand=True)."""
    q0 = np.array([0.2, 0.5, -0.3, 1.0, 0.1, -0.4, 0.3])
    qdot = np.full(7, 0.4)
    arm.set_positions(q0)
    world = make_world(arm)
    arm.set_velocity_commands(qdot)
    for _ in range(100):
        world.step()
    np.testing.assert_allclose(arm.positions() - q0, qdot * 1e-3, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(arm.skeleton.getCommands(), np.zeros(7))


# -- bad input -----------------------------------------------------------------------


def test_missing_file(tmp_path: Path) -> None:
    missing = tmp_path / "nope.urdf"
    with pytest.raises(RobotModelError, match=r"nope\.urdf: robot model file not found"):
        load_arm(missing)
    assert issubclass(RobotModelError, InputError)


def test_unparsable_file(tmp_path: Path) -> None:
    bad = tmp_path / "broken.urdf"
    bad.write_text("<robot name='x'><link name='a'></robot>")
    with pytest.raises(RobotModelError, match=r"broken\.urdf: DART could not load") as info:
        load_arm(bad)
    assert "\n" not in str(info.value)


def test_unknown_links_and_joints() -> None:
    expected = r"lwa4d\.urdf: unknown link 'hand'; valid choices: .*lwa4d_link_1"
    with pytest.raises(UnknownName, match=expected) as info:
        load_arm(URDF, tip_link="hand")
    assert "tcp" in info.value.available and info.value.name == "hand"
    with pytest.raises(UnknownName, match=r"unknown link 'root'"):
        load_arm(URDF, base_link="root")
    with pytest.raises(UnknownName, match=r"unknown joint 'lwa4d_joint_9'"):
        load_arm(URDF, locked_joints=["lwa4d_joint_9"])
    with pytest.raises(RobotModelError, match=r"not below base link"):
        load_arm(URDF, base_link="gripper_palm", tip_link="lwa4d_link_3")


def test_wrong_sizes_and_values(arm: DartArm) -> None:
    with pytest.raises(ValueError, match=r"expected shape \(7,\).*got shape \(6,\)"):
        arm.set_positions(np.zeros(6))
    with pytest.raises(ValueError, match=r"non-finite"):
        arm.set_positions(np.full(7, np.nan))
    with pytest.raises(ValueError, match=r"expected shape \(7,\).*got shape \(8,\)"):
        arm.set_velocity_commands(np.zeros(8))
    with pytest.raises(ValueError, match=r"expected shape \(7,\)"):
        arm.forward(np.zeros(6))
    with pytest.raises(ValueError, match=r"expected shape \(7,\)"):
        arm.jacobian(np.zeros((1, 7)))
    with pytest.raises(ValueError, match=r"T_world_base"):
        load_arm(URDF, np.eye(3))
    with pytest.raises(ValueError, match=r"not a rigid transform"):
        arm.set_controlled_frame("tip", np.diag([2.0, 1.0, 1.0, 1.0]))


# -- caches and the fast paths of a control step ---------------------------------------


def test_tip_pose_is_read_once_per_configuration_and_never_aliased(arm: DartArm) -> None:
    rng = np.random.default_rng(7)
    q = random_q(arm, rng)
    T = arm.forward(q)
    view = arm.T_world_tip(copy=False)
    assert not view.flags.writeable
    np.testing.assert_array_equal(view, T)
    np.testing.assert_array_equal(view, arm.tip_body.getTransform().matrix())
    old = view.copy()
    T[:3, 3] += 1.0  # the caller's copy: the arm's pose is not changed
    np.testing.assert_array_equal(arm.forward(q), old)
    q2 = random_q(arm, rng)
    T2 = arm.forward(q2)  # a new configuration: read again
    np.testing.assert_array_equal(T2, arm.tip_body.getTransform().matrix())
    np.testing.assert_array_equal(view, old)  # the old view still holds the old pose
    assert not np.allclose(T2, view)


def test_applied_positions_are_the_last_set_or_read(arm: DartArm) -> None:
    q = np.array([0.2, 0.5, -0.3, 1.0, 0.1, -0.4, 0.3])
    arm.set_positions(q)
    a = arm.applied_positions()
    np.testing.assert_array_equal(a, q)
    assert not a.flags.writeable
    world = make_world(arm)
    arm.set_velocity_commands(np.full(7, 0.2))
    for _ in range(10):
        world.step(False)
    arm.invalidate_cache()  # the World moved the skeleton: the cache is dropped ...
    moved = arm.applied_positions()  # ... so this reads DART
    np.testing.assert_allclose(moved - q, np.full(7, 0.2) * 10 * 1e-3, atol=1e-12)
    np.testing.assert_array_equal(arm.T_world_tip(), arm.tip_body.getTransform().matrix())


def test_a_model_loaded_without_visuals_is_the_same_arm() -> None:
    full, bare = load_arm(URDF), load_arm(URDF, visuals=False)
    assert bare.joint_names == full.joint_names and bare.body_names() == full.body_names()
    for a in ("lower", "upper", "velocity_limits"):
        np.testing.assert_array_equal(getattr(bare, a), getattr(full, a))

    def shapes(arm: DartArm, aspect: str) -> list[tuple[str, str]]:
        return [
            (b.getName(), type(b.getShapeNode(i).getShape()).__name__)
            for b in arm.bodies()
            for i in range(b.getNumShapeNodes())
            if getattr(b.getShapeNode(i), aspect)()
        ]

    assert shapes(bare, "hasVisualAspect") == []
    assert shapes(full, "hasVisualAspect")
    assert shapes(bare, "hasCollisionAspect") == shapes(full, "hasCollisionAspect")
    for b_full, b_bare in zip(full.bodies(), bare.bodies()):
        assert b_bare.getMass() == b_full.getMass()
    rng = np.random.default_rng(8)
    for _ in range(3):
        q = random_q(full, rng)
        np.testing.assert_array_equal(bare.forward(q), full.forward(q))
        np.testing.assert_array_equal(bare.jacobian(q), full.jacobian(q))
