"""Physics mode of SimWorld: gravity, place welds, friction on seated screws, contacts."""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers import DEMO_SCENE
from tooluse.scene import load_scene
from tooluse.sim import SimWorld
from tooluse.sim.screw_joints import SCREW_FRICTION
from tooluse.sim.building import GRAVITY, PHYSICS_SUBSTEPS


@pytest.fixture
def world() -> SimWorld:
    return SimWorld(load_scene(DEMO_SCENE), physics=True)


def test_physics_world_has_gravity_and_substeps(world: SimWorld) -> None:
    np.testing.assert_allclose(world.world.getGravity(), [0.0, 0.0, -GRAVITY])
    assert world.world.getTimeStep() == pytest.approx(world.scene.execution.dt / PHYSICS_SUBSTEPS)
    assert world.physics and not SimWorld(world.scene).physics


def test_objects_in_their_places_stay_put_under_gravity(world: SimWorld) -> None:
    T0 = {n: world.T_world(n) for n in ("screw1", "driver1")}
    for _ in range(200):  # 1 s
        world.step(np.zeros(7), world.scene.execution.dt)
    for name, T in T0.items():
        np.testing.assert_allclose(world.T_world(name), T, atol=1e-6)


def test_the_arm_holds_its_pose_under_gravity(world: SimWorld) -> None:
    q0 = world.arm.positions()
    for _ in range(200):
        q = world.step(np.zeros(7), world.scene.execution.dt)
    np.testing.assert_allclose(q, q0, atol=1e-9)  # VELOCITY actuators: exact tracking


def test_a_released_object_falls_and_rests_on_the_table(world: SimWorld) -> None:
    """Out of its rack (moved 20 cm up and over), the driver falls onto the table by contact."""
    world.places.free("driver1")
    joint = world.body("driver1").getParentJoint()
    T = world.T_world("driver1")
    T[:3, 3] += [-0.15, 0.0, 0.2]
    from tooluse.sim.bodies import iso

    joint.setTransform(iso(T))
    for _ in range(600):  # 3 s
        world.step(np.zeros(7), world.scene.execution.dt)
    z = world.T_world("driver1")[2, 3]
    assert -0.02 < z < 0.2  # stopped by the table (top at z = 0), not fallen through
    v = world.body("driver1").getSkeleton().getVelocities()  # [angular, linear]
    assert abs(v[5]) < 0.05  # not falling any more (it may still roll)


def test_seated_screw_has_friction_and_does_not_back_drive(world: SimWorld) -> None:
    from tests.sim.test_world import screw_at_hole_entry

    world.places.free("screw1")
    screw_at_hole_entry(world, 0.002)
    world.seat_screw("screw1", "hole1")
    joint = world.screw_joints["screw1"]
    assert joint.getCoulombFriction(0) == pytest.approx(SCREW_FRICTION)
    q = joint.getPosition(0)
    for _ in range(200):  # gravity pulls the screw along its axis: it must not turn
        world.step(np.zeros(7), world.scene.execution.dt)
    assert abs(joint.getPosition(0) - q) < 1e-6


def test_the_arms_pose_cache_follows_the_dynamics(world: SimWorld) -> None:
    """Physics steps move the skeleton under the arm: poses are read again, not cached."""
    qd = np.array([0.2, -0.1, 0.1, 0.2, -0.2, 0.3, 0.4])
    T0 = world.arm.T_world_tip()
    for _ in range(20):
        q = world.step(qd, world.scene.execution.dt)
        np.testing.assert_array_equal(world.arm.applied_positions(), q)
        np.testing.assert_array_equal(world.arm.T_world_tip(), world.arm.tip_body.getTransform().matrix())
        np.testing.assert_array_equal(world.arm.forward(q), world.arm.T_world_tip())
    assert not np.allclose(world.arm.T_world_tip(), T0)
