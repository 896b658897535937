"""The resolved-rate step: ``qdot = J⁺ V + N h``, then scaled to the speed limits.

``J⁺`` is the damped pseudo-inverse and ``N`` the exact null-space projector of
one SVD (:mod:`tooluse.motion.pseudo_inverse`); ``h = nullspace_gain · (−W(q − q̄))``
pulls the joints toward mid-range without disturbing the task
(:mod:`tooluse.motion.limits`). The whole vector is then scaled so no joint
exceeds its speed limit.

:class:`ResolvedRateParams` holds every gain, tolerance and budget of the motion
layer (also used by :func:`tooluse.motion.joint_moves.move_joints`).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tooluse.motion.exceptions import MotionInputError
from tooluse.motion.limits import max_feasible_fraction, range_normalized_weights
from tooluse.motion.model import KinematicModel
from tooluse.motion.param_checks import check_fields, check_number
from tooluse.motion.pseudo_inverse import damped_svd

__all__ = ["ResolvedRateParams", "StepConstants", "rate_step", "step_constants", "tracking_qdot"]

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class ResolvedRateParams:
    """Gains, tolerances and budgets of resolved-rate motion (validated at construction).

    Units: seconds, metres, radians. ``weights`` are the diagonal of ``W`` in the
    centering cost (``None``: range-normalised, ``1/half_range²``).
    """

    dt: float = 0.005
    """Control period (s)."""
    linear_speed: float = 0.10
    """Cartesian path speed (m/s), used by callers building a :class:`LinePath`."""
    angular_speed: float = 0.6
    """Cartesian path angular speed (rad/s)."""
    position_tolerance: float = 5e-4
    """Final position residual (m) that counts as arrived."""
    orientation_tolerance: float = 5e-3
    """Final orientation residual (rad) that counts as arrived."""
    feedback_gain: float = 10.0
    """Proportional gain on the pose error (1/s); ``feedback_gain * dt`` must be < 1."""
    nullspace_gain: float = 0.5
    """Gain on the centering gradient ``h`` (1/s in units of the weights)."""
    weights: tuple[float, ...] | None = None
    """Diagonal of ``W`` (one per joint), or ``None`` for the range-normalised default."""
    damping_sigma_min: float = 0.05
    """Smallest singular value of ``J`` below which damping starts."""
    max_damping: float = 0.05
    """Damping ``λ`` at an exact singularity."""
    max_settle_steps: int = 600
    """Steps allowed after the path's end to get within tolerance (else UnreachablePose)."""
    max_time_factor: float = 4.0
    """The path phase may take up to this many times the path's nominal duration
    when joint speed limits slow the reference down (else UnreachablePose)."""
    joint_tolerance: float = 1e-3
    """Final joint residual (rad, max norm) of :func:`move_joints`."""
    limit_barrier: bool = False
    """Cartesian paths: the null-space pull's weights grow near a joint's limits,
    ``W_ii · half_i² / ((q_i − lower_i)(upper_i − q_i))`` (1 at mid-range), so joints
    are pushed back before they saturate (measured: +8 to +10 points of straight-line
    success on random targets, tools/bench_reach.py). Off by default: it also resists
    motions meant to go near a limit (the wrist's unwind before driving)."""
    saturate_limits: bool = True
    """Cartesian paths: a joint reaching its range is saturated and the others carry
    the task (:mod:`tooluse.motion.saturation`); ``False``: the whole step is scaled
    down (the plain method, which stalls at the first joint limit)."""

    def __post_init__(self) -> None:
        check_fields(
            self,
            positive=(
                "dt", "linear_speed", "angular_speed", "position_tolerance",
                "orientation_tolerance", "damping_sigma_min", "joint_tolerance",
            ),
            non_negative=("feedback_gain", "nullspace_gain", "max_damping"),
            ints={"max_settle_steps": 1},
        )
        check_number(type(self).__name__, "max_time_factor", self.max_time_factor, 1.0, strict=False)
        if self.feedback_gain * self.dt >= 1.0:
            raise MotionInputError(
                f"ResolvedRateParams: feedback_gain * dt = {self.feedback_gain * self.dt:g} "
                "must be < 1 (the discrete loop would overshoot)"
            )
        if self.weights is not None:
            w = tuple(float(x) for x in self.weights)
            if not w or not all(math.isfinite(x) and x >= 0.0 for x in w):
                raise MotionInputError(
                    f"ResolvedRateParams.weights: expected non-negative numbers, got {self.weights!r}"
                )
            object.__setattr__(self, "weights", w)


class StepConstants(NamedTuple):
    """Per-model arrays a control loop computes once (see :func:`step_constants`)."""

    lower: NDArray[np.float64]
    upper: NDArray[np.float64]
    mid: NDArray[np.float64]
    gain_weights: NDArray[np.float64]
    """``nullspace_gain * W`` (diagonal)."""
    vmax: NDArray[np.float64]


def step_constants(model: KinematicModel, params: ResolvedRateParams) -> StepConstants:
    """Limits, mid-range and weighted null-space gain of ``model`` as float arrays."""
    n = int(model.n_dofs)
    lower = np.asarray(model.lower, dtype=float).reshape(-1)
    upper = np.asarray(model.upper, dtype=float).reshape(-1)
    vmax = np.asarray(model.velocity_limits, dtype=float).reshape(-1)
    for name, arr in (("lower", lower), ("upper", upper), ("velocity_limits", vmax)):
        if arr.shape != (n,):
            raise MotionInputError(
                f"model.{name}: expected {n} values (n_dofs), got {arr.size}"
            )
    if params.weights is None:
        w = range_normalized_weights(lower, upper)
    else:
        if len(params.weights) != n:
            raise MotionInputError(
                f"ResolvedRateParams.weights: expected {n} values (one per joint of "
                f"{model.frame_name!r}), got {len(params.weights)}"
            )
        w = np.array(params.weights, dtype=float)
    return StepConstants(lower, upper, 0.5 * (lower + upper), params.nullspace_gain * w, vmax)


def _qdot(
    J: NDArray[np.float64],
    q: NDArray[np.float64],
    V: NDArray[np.float64],
    c: StepConstants,
    params: ResolvedRateParams,
) -> NDArray[np.float64]:
    """``J⁺V + β N h`` within the speed limits (see :func:`rate_step`)."""
    U, g, Vt, rank = damped_svd(J, params.damping_sigma_min, params.max_damping)
    VtT = Vt.T
    a = VtT @ (g * (V @ U))
    vmax = c.vmax
    ratio = float((np.abs(a) / vmax).max())
    if ratio > 1.0:
        return a / ratio
    h = c.gain_weights * (c.mid - q)
    nh = h - VtT @ (Vt @ h) if rank == Vt.shape[0] else h - Vt[:rank].T @ (Vt[:rank] @ h)
    return a + max_feasible_fraction(a, nh, vmax) * nh


def tracking_qdot(
    J: NDArray[np.float64],
    q: NDArray[np.float64],
    V_feedback: NDArray[np.float64],
    V_feedforward: NDArray[np.float64],
    c: StepConstants,
    params: ResolvedRateParams,
) -> tuple[NDArray[np.float64], float]:
    """``(qdot, σ)`` with ``qdot = J⁺V_fb + σ J⁺V_ff + β N h`` within the speed limits.

    When ``J⁺(V_fb + V_ff) + N h`` is within the limits (the common case) σ = β = 1.
    Otherwise the priorities are: the feedback term first (scaled as a whole if it
    alone exceeds a limit, then σ = β = 0), then the largest fraction σ in [0, 1]
    of the path's feed-forward that fits, then the largest fraction β of the
    centering term. The path follower advances its reference time by ``σ·dt``, so
    a path too fast for the joints is slowed down instead of being left behind.
    """
    U, g, Vt, rank = damped_svd(J, params.damping_sigma_min, params.max_damping)
    if rank < Vt.shape[0]:
        Vt = Vt[:rank]
        U = U[:, :rank]
        g = g[:rank]
    VtT = Vt.T
    vmax = c.vmax
    h = c.gain_weights * (c.mid - q)
    y = Vt @ h
    qdot = h + VtT @ (g * ((V_feedback + V_feedforward) @ U) - y)  # J⁺(V_fb+V_ff) + N h
    if not np.count_nonzero(np.abs(qdot) > vmax):
        return qdot, 1.0
    nh = h - VtT @ y
    a = VtT @ (g * (V_feedback @ U))
    ratio = float((np.abs(a) / vmax).max())
    if ratio > 1.0:
        return a / ratio, 0.0
    b = qdot - nh - a  # J⁺V_ff
    sigma = max_feasible_fraction(a, b, vmax)
    a = a + sigma * b
    return a + max_feasible_fraction(a, nh, vmax) * nh, sigma


def rate_step(
    model: KinematicModel,
    q: ArrayLike,
    V: ArrayLike,
    params: ResolvedRateParams,
) -> NDArray[np.float64]:
    """Joint velocity ``J⁺V + N h`` for the desired twist ``V`` (linear first), speed-limited.

    ``J = model.jacobian(q)``; ``h`` is the weighted centering gradient. If the sum
    exceeds a speed limit, the centering term is shortened first (to the largest
    fraction β in [0, 1] that fits: it never affects the task); if ``J⁺V`` alone
    exceeds a limit it is scaled as a whole (direction kept) and β = 0. Either
    way ``|qdot_i| <= velocity_limits_i`` and the task direction is unchanged.
    """
    qa = np.asarray(q, dtype=float)
    Va = np.asarray(V, dtype=float)
    if Va.shape != (6,) or qa.shape != (int(model.n_dofs),):
        raise MotionInputError(
            f"rate_step: expected q with shape ({model.n_dofs},) and V with shape (6,), "
            f"got {qa.shape} and {Va.shape}"
        )
    J = np.asarray(model.jacobian(qa), dtype=float)
    return _qdot(J, qa, Va, step_constants(model, params), params)
