"""An OMPL transit in DART: the arm goes around a box that blocks the straight joint path."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.helpers import DEMO_SCENE
from tooluse.scene import load_scene
from tooluse.sim import SimWorld
from tooluse.transit import plan_transit, time_parametrize


def add_box(world: SimWorld, name: str, centre: np.ndarray, size: float) -> None:
    T = np.eye(4)
    T[:3, 3] = centre
    world.add_obstacle(name, np.full(3, size), T)


BOX = 0.12  # m, the box's side
RESOLUTION = 0.02  # rad: the planner's edge resolution
REACH = 1.2  # m: farther than any point of the LWA-4D (with what it holds) is from a joint axis
# between checked states (at most RESOLUTION apart in L2) no point of the arm is farther than
# RESOLUTION/2 · ‖r‖₂ ≤ RESOLUTION/2 · REACH · √7 from where it is at the nearest checked state
PAD = 0.5 * RESOLUTION * REACH * math.sqrt(7)


@pytest.fixture(scope="module")
def world_and_ends() -> tuple[SimWorld, SimWorld, np.ndarray, np.ndarray]:
    """The true world, a world with the box grown by PAD on every side for planning, and the ends."""
    scene = load_scene(DEMO_SCENE)
    world, padded = SimWorld(scene), SimWorld(scene)
    model = world.kinematic_copy()
    q_a = model.positions().copy()
    q_b = q_a.copy()
    q_b[0] += 1.6  # swing the base joint: the TCP sweeps an arc above the table
    model.set_positions(0.5 * (q_a + q_b))
    centre = model.T_world_tip()[:3, 3].copy()
    model.set_positions(q_a)
    add_box(world, "box_in_the_way", centre, BOX)
    add_box(padded, "box_in_the_way", centre, BOX + 2 * PAD)
    return world, padded, q_a, q_b


def free(world: SimWorld):
    return lambda q: world.path_collision([q]) is None


def test_the_straight_joint_path_hits_the_box(world_and_ends) -> None:
    world, padded, q_a, q_b = world_and_ends
    line = [q_a + (q_b - q_a) * s for s in np.linspace(0, 1, 200)]
    hit = world.path_collision(line)
    assert hit is not None and "box_in_the_way" in (hit.body_a, hit.body_b)
    assert free(padded)(q_a) and free(padded)(q_b)


def test_rrtconnect_goes_around_the_box_and_the_timing_keeps_the_limits(world_and_ends) -> None:
    world, padded, q_a, q_b = world_and_ends
    model = world.kinematic_copy()
    plan = plan_transit(q_a, [q_b], model.lower, model.upper, free(padded), time_limit=10.0, resolution=RESOLUTION)
    assert plan.planner == "OMPL RRTConnect" and len(plan.waypoints) >= 3
    # in the true world every state 0.004 rad apart on the result is free
    for a, b in zip(plan.waypoints[:-1], plan.waypoints[1:]):
        k = max(1, int(np.ceil(np.max(np.abs(b - a)) / 0.004)))
        assert world.path_collision([a + (b - a) * i / k for i in range(k + 1)]) is None
    timed = time_parametrize(plan.waypoints, model.velocity_limits, 2.0 * model.velocity_limits)
    speeds = np.array([timed.sample(t)[1] for t in np.linspace(0, timed.duration, 500)])
    assert np.all(np.abs(speeds) <= 0.9 * model.velocity_limits + 1e-9)
    assert np.array_equal(timed.sample(timed.duration)[0], q_b)
