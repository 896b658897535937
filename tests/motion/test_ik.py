"""Goal selection (solve_ik) on the numpy LWA-4D: success, limits, preferences, inputs."""

from __future__ import annotations

import numpy as np
import pytest

from tests.motion.toy_arm import Q_READY, ToyArm
from tooluse.geometry import orientation_error, position_error
from tooluse.motion import IKParams, MotionInputError, configuration_cost, limit_clearance, solve_ik


@pytest.fixture(scope="module")
def arm() -> ToyArm:
    return ToyArm()


def test_reaches_random_reachable_poses_within_limits(arm: ToyArm) -> None:
    rng = np.random.default_rng(3)
    for _ in range(30):
        T = arm.forward(rng.uniform(arm.lower, arm.upper))
        r = solve_ik(arm, T, Q_READY, IKParams(clear_margin=0.0))
        assert r.success
        assert np.all(r.q >= arm.lower) and np.all(r.q <= arm.upper)
        Tq = arm.forward(r.q)
        assert position_error(Tq, T) <= 1e-4 and orientation_error(Tq, T) <= 1e-3
        assert r.position_error_m <= 1e-4 and r.iterations >= 1 and r.attempts >= 1


def test_a_nearby_target_is_solved_from_the_seed_close_to_it(arm: ToyArm) -> None:
    q_target = Q_READY + 0.05
    r = solve_ik(arm, arm.forward(q_target), Q_READY)
    assert r.success and r.attempts == 1
    assert np.abs(r.q - Q_READY).max() < 0.3  # stays in the seed's branch


def test_unreachable_target_fails_with_the_closest_configuration(arm: ToyArm) -> None:
    T = arm.forward(Q_READY)
    T[:3, 3] = [3.0, 0.0, 0.5]  # 3 m away: out of reach
    r = solve_ik(arm, T, Q_READY, IKParams(max_attempts=5))
    assert not r.success and r.attempts == 5 and r.cost == float("inf")
    assert r.position_error_m > 1.0
    assert np.all(r.q >= arm.lower) and np.all(r.q <= arm.upper)


def test_reproducible_with_the_same_rng_seed(arm: ToyArm) -> None:
    T = arm.forward(np.array([2.0, -1.5, 2.5, -2.0, 2.0, -1.8, 2.5]))
    a = solve_ik(arm, T, Q_READY, rng=7)
    b = solve_ik(arm, T, Q_READY, rng=7)
    np.testing.assert_array_equal(a.q, b.q)


def test_more_solutions_never_cost_more(arm: ToyArm) -> None:
    T = arm.forward(np.array([1.0, 1.0, -1.0, 1.5, 0.5, 1.0, -0.5]))
    one = solve_ik(arm, T, Q_READY, IKParams(min_solutions=1, clear_margin=0.0))
    many = solve_ik(arm, T, Q_READY, IKParams(min_solutions=5, clear_margin=0.0))
    assert one.success and many.success and many.cost <= one.cost + 1e-12


def test_cost_and_clearance() -> None:
    lo, up = np.array([-1.0, -2.0]), np.array([1.0, 2.0])
    assert limit_clearance([0.0, 0.0], lo, up) == pytest.approx(0.5)
    assert limit_clearance([0.9, 0.0], lo, up) == pytest.approx(0.05)
    mid = configuration_cost([0.0, 0.0], [0.0, 0.0], lo, up)
    near_limit = configuration_cost([0.95, 0.0], [0.95, 0.0], lo, up)
    far_from_seed = configuration_cost([0.0, 0.0], [1.0, 0.0], lo, up)
    assert mid == 0.0 and near_limit > 0.0 and far_from_seed > 0.0


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"max_step": 0.0}, "IKParams.max_step"),
        ({"max_attempts": 0}, "IKParams.max_attempts"),
        ({"near_attempts": -1}, "IKParams.near_attempts"),
        ({"damping": -1.0}, "IKParams.damping"),
    ],
)
def test_bad_params_are_refused(kwargs: dict, match: str) -> None:
    with pytest.raises(MotionInputError, match=match):
        IKParams(**kwargs)


def test_bad_seed_and_target_are_refused(arm: ToyArm) -> None:
    with pytest.raises(MotionInputError, match="seed with 7 joint values"):
        solve_ik(arm, np.eye(4), np.zeros(3))
    with pytest.raises(MotionInputError, match="4x4 target"):
        solve_ik(arm, np.eye(3), Q_READY)


def test_solutions_are_distinct_cheapest_first_and_all_solve(arm: ToyArm) -> None:
    T = arm.forward(np.array([1.0, 1.0, -1.0, 1.5, 0.5, 1.0, -0.5]))
    r = solve_ik(arm, T, Q_READY, IKParams(min_solutions=4, clear_margin=0.0))
    assert r.success and len(r.solutions) >= 2
    np.testing.assert_array_equal(r.solutions[0], r.q)
    costs = [configuration_cost(q, Q_READY, arm.lower, arm.upper) for q in r.solutions]
    assert costs == sorted(costs)
    for i, q in enumerate(r.solutions):
        assert np.linalg.norm(arm.forward(q)[:3, 3] - T[:3, 3]) < 1e-3
        for other in r.solutions[:i]:
            assert np.abs(q - other).max() > 1e-3
    assert solve_ik(arm, T, Q_READY, IKParams(max_attempts=1, max_iterations=1)).solutions == ()
