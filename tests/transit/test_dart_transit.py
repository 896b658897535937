"""An OMPL transit in DART: the arm goes around a box that blocks the straight joint path."""

from __future__ import annotations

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


@pytest.fixture(scope="module")
def world_and_ends() -> tuple[SimWorld, np.ndarray, np.ndarray]:
    world = SimWorld(load_scene(DEMO_SCENE))
    model = world.kinematic_copy()
    q_a = model.positions().copy()
    q_b = q_a.copy()
    q_b[0] += 1.6  # swing the base joint: the TCP sweeps an arc above the table
    model.set_positions(0.5 * (q_a + q_b))
    centre = model.T_world_tip()[:3, 3].copy()
    model.set_positions(q_a)
    add_box(world, "box_in_the_way", centre, 0.12)
    return world, q_a, q_b


def free(world: SimWorld):
    return lambda q: world.path_collision([q]) is None


def test_the_straight_joint_path_hits_the_box(world_and_ends) -> None:
    world, q_a, q_b = world_and_ends
    line = [q_a + (q_b - q_a) * s for s in np.linspace(0, 1, 200)]
    hit = world.path_collision(line)
    assert hit is not None and "box_in_the_way" in (hit.body_a, hit.body_b)
    assert free(world)(q_a) and free(world)(q_b)


def test_rrtconnect_goes_around_the_box_and_the_timing_keeps_the_limits(world_and_ends) -> None:
    world, q_a, q_b = world_and_ends
    model = world.kinematic_copy()
    plan = plan_transit(q_a, [q_b], model.lower, model.upper, free(world), time_limit=10.0, resolution=0.02)
    assert plan.planner == "OMPL RRTConnect" and len(plan.waypoints) >= 3
    # every state 0.01 rad apart on the result is free (twice as fine as the planner checked)
    for a, b in zip(plan.waypoints[:-1], plan.waypoints[1:]):
        k = max(1, int(np.ceil(np.max(np.abs(b - a)) / 0.01)))
        assert world.path_collision([a + (b - a) * i / k for i in range(k + 1)]) is None
    timed = time_parametrize(plan.waypoints, model.velocity_limits, 2.0 * model.velocity_limits)
    speeds = np.array([timed.sample(t)[1] for t in np.linspace(0, timed.duration, 500)])
    assert np.all(np.abs(speeds) <= 0.9 * model.velocity_limits + 1e-9)
    assert np.array_equal(timed.sample(timed.duration)[0], q_b)
