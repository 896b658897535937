"""Goal selection: a joint configuration that puts the controlled frame at a target pose.

Numerical inverse kinematics on any :class:`~tooluse.motion.model.KinematicModel`
(numpy only). One *attempt* iterates damped least-squares steps from a seed::

    e   = pose_error(forward(q), T_goal)            # linear first, world frame
    λ²  = λ₀² + μ ‖e‖²                              # more damping far from the goal
    dq  = Jᵀ (J Jᵀ + λ² I)⁻¹ e                      # joints at a limit pushing outward
                                                    # are removed from J and re-solved
    dq *= min(1, max_step / ‖dq‖∞)                  # capped steps (full Newton steps
    q   = clip(q + dq, lower, upper)                #  overshoot and do worse)

An attempt ends when both residuals are within tolerance, when the error has not
halved in ``stall_iterations`` iterations, or after ``max_iterations``. Restarts
are seeded near the given configuration first (the seed itself, then Gaussian
perturbations of it), then uniformly over the joint ranges. Every solution gets a
cost (:func:`configuration_cost`: distance to the joint limits and to the seed);
the search stops at the first solution that is clear of the limits by
``clear_margin`` once ``min_solutions`` are found, and returns the cheapest one.

Two choices are deliberate: joints at a limit that push outward are removed
from ``J`` and the step is solved again, rather than handled by a null-space
projector (one built from the damped inverse leaks task motion, see
:mod:`tooluse.motion.pseudo_inverse`); and steps are capped, because full Newton
steps jump across the joint ranges, get clipped and land in poor basins.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tooluse.geometry._kernels import pose_error_floats
from tooluse.motion._kernels import fast_solve
from tooluse.motion.exceptions import MotionInputError
from tooluse.motion.model import KinematicModel
from tooluse.motion.param_checks import check_fields

__all__ = ["IKParams", "IKResult", "configuration_cost", "limit_clearance", "solve_ik"]

logger = logging.getLogger(__name__)

#: Two solutions closer than this (rad, max norm) count as one in ``IKResult.solutions``.
_SAME_SOLUTION = 1e-3


@dataclass(frozen=True)
class IKParams:
    """Tolerances, step and restart budget of :func:`solve_ik` (validated at construction)."""

    position_tolerance: float = 1e-4
    """Position residual (m) that counts as solved."""
    orientation_tolerance: float = 1e-3
    """Orientation residual (rad) that counts as solved."""
    max_iterations: int = 80
    """Iterations per attempt."""
    max_attempts: int = 200
    """Attempts (the seed, its perturbations, then random seeds)."""
    near_attempts: int = 6
    """Attempts seeded at or near the seed before uniform random seeds."""
    seed_spread: float = 0.3
    """Standard deviation (rad) of the perturbations of the seed."""
    max_step: float = 0.8
    """Largest joint change (rad, max norm) of one iteration."""
    damping: float = 1e-3
    """``λ₀``, the damping close to the goal."""
    error_damping: float = 0.05
    """``μ``: ``λ² = λ₀² + μ‖e‖²`` (Levenberg-Marquardt style, ‖e‖ in m and rad)."""
    stall_iterations: int = 12
    """Restart when the error has not halved within this many iterations."""
    min_solutions: int = 1
    """Solutions to collect before the search may stop (the cheapest is returned)."""
    clear_margin: float = 0.05
    """A solution counts as clear of the limits when every joint is at least this
    fraction of its range away from both ends; the search continues (up to
    ``max_attempts``) while no clear solution is found."""
    seed_weight: float = 0.1
    """Weight of the distance to the seed in :func:`configuration_cost`."""

    def __post_init__(self) -> None:
        check_fields(
            self,
            positive=("position_tolerance", "orientation_tolerance", "seed_spread", "max_step"),
            non_negative=("damping", "error_damping", "clear_margin", "seed_weight"),
            ints={"max_iterations": 1, "max_attempts": 1, "stall_iterations": 1,
                  "min_solutions": 1, "near_attempts": 0},
        )


class IKResult(NamedTuple):
    """The outcome of :func:`solve_ik`; ``q`` is the best configuration found either way."""

    q: NDArray[np.float64]
    success: bool
    position_error_m: float
    orientation_error_rad: float
    iterations: int
    """Iterations over all attempts."""
    attempts: int
    cost: float
    """:func:`configuration_cost` of ``q`` (``inf`` when not solved)."""
    solutions: tuple[NDArray[np.float64], ...] = ()
    """Every distinct solution found, cheapest first (``q`` is the first); empty when not solved."""


def limit_clearance(q: ArrayLike, lower: ArrayLike, upper: ArrayLike) -> float:
    """The smallest distance of a joint to either end of its range, as a fraction of the range."""
    qa, lo, up = (np.asarray(x, dtype=float) for x in (q, lower, upper))
    return float(np.min(np.minimum(qa - lo, up - qa) / (up - lo)))


def configuration_cost(
    q: ArrayLike, seed: ArrayLike, lower: ArrayLike, upper: ArrayLike, seed_weight: float = 0.1
) -> float:
    """``Σ ((q − q̄)/half)⁴ / n + seed_weight · ‖q − seed‖² / n``: low far from limits and near the seed.

    The quartic term is flat around mid-range and steep near the limits, so it
    ranks configurations by their worst joints, not by their distance to the centre.
    """
    qa, sa, lo, up = (np.asarray(x, dtype=float) for x in (q, seed, lower, upper))
    u = (qa - 0.5 * (lo + up)) / (0.5 * (up - lo))
    d = qa - sa
    return float((u**4).sum() + seed_weight * (d @ d)) / qa.size


def _attempt(
    forward: Callable[[NDArray[np.float64]], NDArray[np.float64]],
    jacobian: Callable[[NDArray[np.float64]], NDArray[np.float64]],
    q: NDArray[np.float64], T_goal: NDArray[np.float64],
    lower: NDArray[np.float64], upper: NDArray[np.float64], p: IKParams,
) -> tuple[NDArray[np.float64], bool, float, float, int]:
    ptol2, otol2 = p.position_tolerance**2, p.orientation_tolerance**2
    lam0 = p.damping * p.damping
    mu, cap = p.error_damping, p.max_step
    eye6 = np.eye(6)
    solve = fast_solve
    mark = math.inf
    mark_it = 0
    perr2 = oerr2 = math.inf
    at_limit = bool(np.count_nonzero(q <= lower) or np.count_nonzero(q >= upper))
    it = 0
    for it in range(1, p.max_iterations + 1):
        ex, ey, ez, wx, wy, wz = pose_error_floats(forward(q), T_goal)
        perr2 = ex * ex + ey * ey + ez * ez
        oerr2 = wx * wx + wy * wy + wz * wz
        if perr2 <= ptol2 and oerr2 <= otol2:
            return q, True, math.sqrt(perr2), math.sqrt(oerr2), it
        err2 = perr2 + oerr2
        if err2 < 0.25 * mark:
            mark, mark_it = err2, it
        elif it - mark_it >= p.stall_iterations:
            break
        e = np.array((ex, ey, ez, wx, wy, wz))
        J = jacobian(q)
        damp = (lam0 + mu * err2) * eye6
        dq = J.T @ solve(J @ J.T + damp, e)
        if at_limit:
            out = ((q >= upper) & (dq > 0.0)) | ((q <= lower) & (dq < 0.0))
            if out.any():  # joints at a limit pushing outward: solve with the others
                J = J * ~out
                dq = J.T @ solve(J @ J.T + damp, e)
        m = float(np.abs(dq).max())
        if m > cap:
            dq *= cap / m
        q = q + dq
        at_limit = bool(np.count_nonzero(q > upper) or np.count_nonzero(q < lower))
        if at_limit:
            q = np.minimum(np.maximum(q, lower), upper)
    return q, False, math.sqrt(perr2), math.sqrt(oerr2), it


def solve_ik(
    model: KinematicModel,
    T_world_goal: ArrayLike,
    q_seed: ArrayLike,
    params: IKParams | None = None,
    rng: np.random.Generator | int | None = 0,
) -> IKResult:
    """Search a configuration with ``model.forward(q) ≈ T_world_goal`` (see the module docstring).

    ``model`` must be a kinematic copy that nothing else is stepping (``forward``
    may set its state). ``q_seed`` is clipped to the ranges. ``rng`` (a Generator
    or a seed) drives the restarts, so results are reproducible.
    """
    p = params or IKParams()
    lower = np.asarray(model.lower, dtype=float)
    upper = np.asarray(model.upper, dtype=float)
    seed = np.asarray(q_seed, dtype=float).reshape(-1)
    if seed.shape != lower.shape or not np.all(np.isfinite(seed)):
        raise MotionInputError(
            f"solve_ik: expected a finite seed with {lower.size} joint values, got {seed.tolist()}"
        )
    T_goal = np.asarray(T_world_goal, dtype=float)
    if T_goal.shape != (4, 4) or not np.all(np.isfinite(T_goal)):
        raise MotionInputError(f"solve_ik: expected a finite 4x4 target pose, got shape {T_goal.shape}")
    gen = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    seed = np.minimum(np.maximum(seed, lower), upper)
    forward, jacobian = model.forward, model.jacobian
    best: IKResult | None = None
    closest = (seed, math.inf, math.inf, math.inf)
    found: list[tuple[float, NDArray[np.float64]]] = []
    solutions = 0
    iterations = 0
    attempt = 0
    for attempt in range(1, p.max_attempts + 1):
        if attempt == 1:
            start = seed
        elif attempt <= p.near_attempts:
            spread = p.seed_spread * (attempt - 1) / max(1, p.near_attempts - 1)
            start = np.minimum(np.maximum(seed + gen.normal(0.0, spread, seed.size), lower), upper)
        else:
            start = gen.uniform(lower, upper)
        q, ok, perr, oerr, its = _attempt(forward, jacobian, start.copy(), T_goal, lower, upper, p)
        iterations += its
        if not ok:
            score = perr + oerr
            if score < closest[3]:
                closest = (q, perr, oerr, score)
            continue
        solutions += 1
        cost = configuration_cost(q, seed, lower, upper, p.seed_weight)
        same = [k for k, (_, other) in enumerate(found) if float(np.abs(q - other).max()) <= _SAME_SOLUTION]
        if not same:
            found.append((cost, q))
        elif cost < found[same[0]][0]:
            found[same[0]] = (cost, q)
        if best is None or cost < best.cost:
            best = IKResult(q, True, perr, oerr, iterations, attempt, cost)
        if solutions >= p.min_solutions and limit_clearance(best.q, lower, upper) >= p.clear_margin:
            break
    if best is not None:
        logger.debug("solve_ik: %d solutions in %d attempts, %d iterations", solutions, attempt, iterations)
        found.sort(key=lambda cq: cq[0])
        return best._replace(iterations=iterations, attempts=attempt, solutions=tuple(q for _, q in found))
    q, perr, oerr, _ = closest
    logger.debug("solve_ik: no solution in %d attempts (closest %.3g m, %.3g rad)", attempt, perr, oerr)
    return IKResult(q, False, perr, oerr, iterations, attempt, math.inf)
