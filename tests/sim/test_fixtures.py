"""[[fixture]] boxes in DART: fixed bodies on the world side of both collision checks."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tests.helpers import write_scene
from tooluse.errors import CollisionError, LineCollision
from tooluse.execution import control_params
from tooluse.motion import solve_ik
from tooluse.scene import load_scene
from tooluse.sim import SimWorld
from tooluse.skills import SkillContext
from tooluse.skills.moves import move_line

# a shelf board 4.4 cm below the LWA-4D's TCP at home (0.388, 0, 0.244), pointing down
BOARD = """
[[fixture]]
name = "board1"
xyz = [0.388, 0.0, 0.19]
size = [0.06, 0.06, 0.02]
color = [0.2, 0.6, 0.2]
"""


def board_world(tmp_path: Path, physics: bool = False) -> SimWorld:
    return SimWorld(load_scene(write_scene(tmp_path, append=BOARD)), physics=physics)


def lowered(world: SimWorld, dz: float) -> np.ndarray:
    T = world.arm.T_world_tip().copy()
    T[2, 3] -= dz
    return T


@pytest.mark.parametrize("physics", [False, True], ids=["kinematic", "physics"])
def test_a_fixture_is_a_fixed_body_on_the_world_side_of_both_checks(tmp_path: Path, physics: bool) -> None:
    world = board_world(tmp_path, physics)
    bn = world.bodies["board1"]
    assert bn.getParentJoint().getNumDofs() == 0  # welded to the world
    assert np.allclose(world.T_world("board1")[:3, 3], [0.388, 0.0, 0.19])
    for monitor in (world.collisions, world.copy.monitor):
        assert "board1" in [b.getName() for b in monitor.world_bodies]
    assert bn.getShapeNode(0).getVisualAspect().getColor()[:3] == pytest.approx([0.2, 0.6, 0.2])
    assert world.collisions_now() == []  # the arm at home is clear of it


def test_the_arm_moving_into_a_fixture_is_a_collision_error(tmp_path: Path) -> None:
    world = board_world(tmp_path)
    ctx = SkillContext(world, world.scene, control_params(world.scene))
    with pytest.raises(CollisionError) as err:
        for _ in range(2000):  # straight down at 5 cm/s, stepped without the skills' dry run
            J = world.kinematic_copy().jacobian(world.arm.positions())
            world.step(np.linalg.pinv(J) @ np.array([0, 0, -0.05, 0, 0, 0]), ctx.scene.execution.dt)
    assert err.value.body_b == "board1"
    assert world.collisions_now() == []  # the arm was put back where it was before the contact


def test_a_dry_run_sees_the_fixture_before_the_arm_moves(tmp_path: Path) -> None:
    world = board_world(tmp_path)
    copy = world.kinematic_copy()
    q0 = world.arm.positions()
    ik = solve_ik(copy, lowered(world, 0.10), q0)
    assert ik.success
    qs = q0 + np.linspace(0.0, 1.0, 50)[:, None] * (ik.q - q0)
    contact = world.path_collision(qs)
    assert contact is not None and contact.body_b == "board1"
    assert np.array_equal(world.arm.positions(), q0)  # the executing arm never moved
    # the same path without the board is clear: it is the fixture the dry run sees
    plain = SimWorld(load_scene(write_scene(tmp_path, name="plain.toml")))
    assert plain.path_collision(qs) is None


def test_the_skills_line_motion_is_refused_before_it_reaches_the_fixture(tmp_path: Path) -> None:
    """The line's dry run on the kinematic copy sees the fixture: the arm does not move."""
    world = board_world(tmp_path)
    ctx = SkillContext(world, world.scene, control_params(world.scene))
    q0 = world.arm.positions().copy()
    with pytest.raises(LineCollision) as err:
        move_line(ctx, lowered(world, 0.10))
    assert err.value.body_b == "board1"
    assert np.array_equal(world.arm.positions(), q0) and world.time == 0.0


def test_a_held_tool_hits_a_fixture(tmp_path: Path) -> None:
    """The held object is on the robot side: carried into a fixture, it is the body named."""
    from tooluse.skills import SKILLS

    wall = """
[[fixture]]
name = "wall1"
xyz = [0.46, -0.20, 0.05]
size = [0.01, 0.12, 0.10]
"""
    world = SimWorld(load_scene(write_scene(tmp_path, append=wall)))
    ctx = SkillContext(world, world.scene, control_params(world.scene))
    SKILLS["grasp-tool"](ctx, "driver1", "rack1")
    assert world.held == "driver1"
    assert world.T_world("driver1")[2, 3] < 0.05  # the tool's shaft reaches below the wall's top, the hand not
    T = world.arm.forward(world.arm.positions())
    T[0, 3] += 0.10  # sideways through the wall
    with pytest.raises(LineCollision) as err:  # found by the line's dry run, before it moves
        move_line(ctx, T)
    assert (err.value.body_a, err.value.body_b) == ("driver1", "wall1")


def test_a_robot_on_a_pedestal_fixture_may_always_touch_it(tmp_path: Path) -> None:
    """The arm's base stands on a fixture (both static: their contact is the mount)."""
    pedestal = """
[[fixture]]
name = "pedestal"
xyz = [-0.05, 0.0, 0.05]
size = [0.30, 0.30, 0.10]
"""
    path = write_scene(tmp_path, ("xyz = [0.0, 0.0, 0.0]\nrpy", "xyz = [0.0, 0.0, 0.10]\nrpy"), append=pedestal)
    world = SimWorld(load_scene(path))
    assert world.collisions_now() == []
    assert world.copy.monitor.check() == []
    mounted = {n for pair in world.collisions.always_allowed for n in pair}
    assert "pedestal" in mounted and "table" in mounted


def test_a_fixture_the_base_does_not_touch_is_checked_against_it(tmp_path: Path) -> None:
    """Only a fixture the base touches is its mount; another one is checked like any body."""
    world = board_world(tmp_path)
    for monitor in (world.collisions, world.copy.monitor):
        assert not any("board1" in pair for pair in monitor.always_allowed)


def test_physics_objects_rest_on_a_fixture(tmp_path: Path) -> None:
    """Physics mode: a fixture is collidable for the scene's objects (a screw stays on a stand)."""
    stand = """
[[fixture]]
name = "stand1"
xyz = [0.25, 0.30, 0.04]
size = [0.10, 0.10, 0.08]
"""
    lying = ("xyz = [0.40, 0.20, 0.001]     # the tip; the screw stands head up\nrpy = [0.0, 0.0, 0.0]",
             "xyz = [0.24, 0.30, 0.0845]\nrpy = [0.0, 90.0, 0.0]")  # lying on its side on the stand
    world = SimWorld(load_scene(write_scene(tmp_path, lying, append=stand)), physics=True)
    dt = world.scene.execution.dt
    for _ in range(200):  # 1 s
        world.step(np.zeros(world.arm.n_dofs), dt)
    z = world.T_world("screw1")[2, 3]
    assert 0.08 < z < 0.09  # on the stand's top (0.08), not fallen to the table (0)


def test_fault_edits_land_on_the_stand_not_in_it() -> None:
    """A displaced object lands on the stand's top; an obstacle that blocks the rack stands on it."""
    from tests.helpers import ROOT
    from tooluse.sim.edits import OBSTACLE_HEIGHT, block_place, displace_object

    world = SimWorld(load_scene(ROOT / "worlds" / "rack_on_stand.toml"))
    displace_object(world, "screw1", np.array([0.0, -0.42, 0.10]))  # from the tray (0.40, 0.20) onto the stand
    assert world.T_world("screw1")[:3, 3] == pytest.approx([0.40, -0.22, 0.081], abs=1e-9)
    displace_object(world, "screw1", np.array([0.0, 0.42, 0.0]))  # back over the table: down to its top
    assert world.T_world("screw1")[2, 3] == pytest.approx(0.001)
    displace_object(world, "driver1", np.array([-0.10, 0.30, 0.0]))  # the rack is empty now
    block_place(world, "rack1")
    assert world.obstacles["obstacle_rack1"][2] == pytest.approx(0.08 + OBSTACLE_HEIGHT / 2 + 1e-3)
