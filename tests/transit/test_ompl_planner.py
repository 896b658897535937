"""Real OMPL planning in joint spaces with known obstacles (validity callables)."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from tooluse.errors import NoTransitPath
from tooluse.transit import path_length, plan_transit

N = 7
LO, HI = -np.full(N, 3.0), np.full(N, 3.0)


def wall(q: np.ndarray, margin: float = 0.0) -> bool:
    """A slab |q0| < 0.5 that only a detour through |q1| > 2.5 gets around."""
    return not (abs(q[0]) < 0.5 + margin and abs(q[1]) < 2.5 + margin)


RESOLUTION = 0.02


def padded_wall(q: np.ndarray) -> bool:
    """The wall grown by the edge resolution: a path whose checked states (at most
    RESOLUTION apart per joint) avoid it cannot touch the wall between them."""
    return wall(q, RESOLUTION)


def segments_valid(w: np.ndarray, is_valid, step: float = 0.005) -> bool:
    for a, b in zip(w[:-1], w[1:]):
        k = max(1, int(np.ceil(np.max(np.abs(b - a)) / step)))
        if not all(is_valid(a + (b - a) * i / k) for i in range(k + 1)):
            return False
    return True


def test_goes_around_a_wall_and_ends_on_the_goal() -> None:
    start, goal = np.full(N, -1.5), np.full(N, 1.5)
    start[1] = goal[1] = 0.0
    assert not segments_valid(np.vstack([start, goal]), wall)  # the straight way is blocked
    plan = plan_transit(start, [goal], LO, HI, padded_wall, time_limit=5.0, resolution=RESOLUTION)
    assert plan.planner == "OMPL RRTConnect"
    assert np.array_equal(plan.waypoints[0], start) and np.array_equal(plan.waypoints[-1], goal)
    assert segments_valid(plan.waypoints, wall, step=0.001)
    assert np.all(np.abs(plan.waypoints[1:-1, 1]).max() > 2.5)  # it really went around
    assert plan.length <= plan.raw_length + 1e-9
    assert plan.length == pytest.approx(path_length(plan.waypoints))


def test_free_straight_segment_needs_no_sampling() -> None:
    plan = plan_transit(np.zeros(N), [np.full(N, 0.3)], LO, HI, lambda q: True)
    assert plan.planner == "straight joint segment" and len(plan.waypoints) == 2


def test_picks_the_goal_that_is_valid() -> None:
    start = np.full(N, -1.5)
    inside = np.zeros(N)  # in the wall
    outside = np.full(N, 1.5)
    plan = plan_transit(start, [inside, outside], LO, HI, wall, time_limit=5.0)
    assert plan.goal_index == 1 and np.array_equal(plan.waypoints[-1], outside)


def test_invalid_start_and_goals_say_why() -> None:
    with pytest.raises(NoTransitPath, match="start configuration is in collision"):
        plan_transit(np.zeros(N), [np.full(N, 1.5)], LO, HI, wall)
    with pytest.raises(NoTransitPath, match="all 1 goal configurations are in collision"):
        plan_transit(np.full(N, 1.5), [np.zeros(N)], LO, HI, wall)


def test_enclosed_goal_fails_within_the_budget() -> None:
    def cage(q: np.ndarray) -> bool:  # the goal sits inside a closed shell
        r = float(np.max(np.abs(q - 2.0)))
        return not (0.3 < r < 0.5)

    goal = np.full(N, 2.0)
    with pytest.raises(NoTransitPath, match="no collision-free path found") as err:
        plan_transit(np.zeros(N), [goal], LO, HI, cage, time_limit=0.3)
    assert err.value.time_limit == 0.3


def test_bad_inputs_name_the_value() -> None:
    with pytest.raises(ValueError, match="goal 0 configuration must have 7 joints, got 3"):
        plan_transit(np.zeros(N), [np.zeros(3)], LO, HI, wall)
    with pytest.raises(ValueError, match="start configuration: joint 2 at 4.0000 is outside"):
        q = np.zeros(N)
        q[2] = 4.0
        plan_transit(q, [np.zeros(N)], LO, HI, wall)
    with pytest.raises(ValueError, match="lower < upper"):
        plan_transit(np.zeros(N), [np.zeros(N)], HI, LO, wall)


def test_a_process_that_planned_exits_with_clean_stdout_and_stderr() -> None:
    code = (
        "import numpy as np\n"
        "from tooluse.transit import plan_transit\n"
        "from tests.transit.test_ompl_planner import wall, LO, HI, N\n"
        "s = np.full(N, -1.5); g = np.full(N, 1.5); s[1] = g[1] = 0\n"
        "p = plan_transit(s, [g], LO, HI, wall, time_limit=5.0)\n"
        "assert p.planner == 'OMPL RRTConnect'\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout == "" and out.stderr == ""


def test_max_step_bounds_each_edge_and_more_attempts_keep_a_valid_path() -> None:
    """RRTConnect's range (``max_step``) bounds every edge it adds; the kept path is valid."""
    start, goal = np.full(N, -1.5), np.full(N, 1.5)
    start[1] = goal[1] = 0.0
    raw = plan_transit(start, [goal], LO, HI, padded_wall, time_limit=5.0, resolution=RESOLUTION,
                       simplify=False, max_step=0.3)
    steps = np.linalg.norm(np.diff(raw.waypoints, axis=0), axis=1)
    assert len(raw.waypoints) > 10 and np.all(steps <= 0.3 + 1e-9)
    best = plan_transit(start, [goal], LO, HI, padded_wall, time_limit=5.0, resolution=RESOLUTION,
                        attempts=3, max_step=0.3)
    assert segments_valid(best.waypoints, wall, step=0.001)
    assert best.length == pytest.approx(path_length(best.waypoints))
    for bad in ({"attempts": 0}, {"attempts": 1.5}, {"max_step": 0.0}, {"max_step": float("nan")}):
        with pytest.raises(ValueError):
            plan_transit(start, [goal], LO, HI, padded_wall, **bad)  # type: ignore[arg-type]


def test_the_seed_makes_a_call_repeatable_and_other_seeds_give_other_paths() -> None:
    """A caller that refuses a path (a contact between its checked states) asks again with
    another seed and gets another path; the same seed gives the same path again."""
    start, goal = np.full(N, -1.5), np.full(N, 1.5)
    start[1] = goal[1] = 0.0

    def plan(seed: int) -> np.ndarray:
        return plan_transit(start, [goal], LO, HI, padded_wall, time_limit=5.0, resolution=RESOLUTION,
                            simplify=False, seed=seed).waypoints

    first = plan(1)
    assert np.array_equal(plan(1), first)
    other = plan(2)
    assert other.shape != first.shape or not np.allclose(other, first)
    assert segments_valid(other, wall, step=0.001)
