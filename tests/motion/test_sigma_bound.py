"""The carried singular-value bound: same answers as the per-step check, fewer solves."""

from __future__ import annotations

import numpy as np

from tests.motion.toy_arm import Q_READY, ToyArm
from tooluse.motion.pseudo_inverse import undamped_pinv_solve
from tooluse.motion.sigma_bound import SigmaBound


def walk(arm: ToyArm, q0: np.ndarray, q1: np.ndarray, steps: int) -> list[np.ndarray]:
    """Jacobians along a joint-space line, as a control loop sees them."""
    return [arm.jacobian(q0 + s * (q1 - q0)) for s in np.linspace(0.0, 1.0, steps)]


def test_same_results_as_the_per_step_check_along_random_walks() -> None:
    arm, rng = ToyArm(), np.random.default_rng(3)
    sigma_min = 0.05
    for _ in range(20):
        q0 = rng.uniform(arm.lower, arm.upper)
        q1 = rng.uniform(arm.lower, arm.upper)
        guard = SigmaBound(sigma_min)
        for J in walk(arm, q0, q1, 300):
            r = rng.normal(size=6)
            expected = undamped_pinv_solve(J, r, sigma_min)
            got = guard.solve(J, r)
            if expected is None:
                assert got is None
            else:
                assert got is not None
                np.testing.assert_array_equal(got, expected)  # the same arithmetic


def test_the_bound_is_a_lower_bound_and_saves_most_solves() -> None:
    arm = ToyArm()
    guard = SigmaBound(0.05)
    q1 = Q_READY + 0.4
    for J in walk(arm, Q_READY, q1, 400):
        assert guard.solve(J, np.ones(6)) is not None
        assert guard.bound <= np.linalg.svd(J, compute_uv=False)[-1] + 1e-12
    assert guard.calls == 400
    assert guard.solves < 40  # small steps: the bound rarely needs renewing


def test_near_a_singularity_it_answers_none_and_checks_again() -> None:
    arm = ToyArm()
    q = Q_READY.copy()
    guard = SigmaBound(0.05)
    assert guard.solve(arm.jacobian(q), np.ones(6)) is not None
    J = arm.jacobian(q).copy()
    J[:, :] = J[:, :1]  # rank 1: far below the threshold
    assert guard.solve(J, np.ones(6)) is None
    solves = guard.solves
    assert guard.solve(arm.jacobian(q), np.ones(6)) is not None
    assert guard.solves == solves + 1  # no bound is carried across a refusal
    nan = arm.jacobian(q).copy()
    nan[0, 0] = np.nan
    with np.errstate(invalid="ignore"):  # numpy's eigenvalue solve warns on NaN
        assert guard.solve(nan, np.ones(6)) is None
