"""Joint-space moves with a quintic time law (e.g. "go home").

``q_ref(t) = q0 + s(t/T)(q_goal − q0)`` with the quintic ``s(τ) = 10τ³ − 15τ⁴ + 6τ⁵``
(zero velocity and acceleration at both ends). Its peak speed is ``15/8 · |Δq_i| / T``,
so ``T = max_i 15/8 · |Δq_i| / (0.9 · vmax_i)`` keeps every joint at or below 90 % of
its limit, leaving headroom for the feedback term. Each step applies
``qdot = q̇_ref + feedback_gain · (q_ref − q)``, scaled as a whole to the speed
limits and to the joint ranges, through ``on_step`` when given (same convention
as :func:`tooluse.motion.follow.follow_path`).

:func:`follow_joint_reference` runs the same loop on any timed joint reference
``q_ref(t), q̇_ref(t)`` (a :class:`JointReference`, e.g. a planned transit's
piecewise-straight path, :class:`tooluse.transit.TimedPath`): the same feedback,
speed scaling, range limiting and termination; ``move_joints`` is it with the
quintic reference.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tooluse.errors import UnreachablePose
from tooluse.motion.exceptions import MotionInputError
from tooluse.geometry import orientation_error, position_error
from tooluse.motion.controller import ResolvedRateParams, StepConstants, step_constants
from tooluse.motion.follow import OnStep, StopWhen, measured_q
from tooluse.motion.limits import (
    check_joint_positions,
    limit_step_to_range,
    scale_to_velocity_limits,
)
from tooluse.motion.model import KinematicModel
from tooluse.motion.result import MotionResult, too_long

__all__ = [
    "PLAN_VELOCITY_FRACTION", "JointReference", "follow_joint_reference", "move_joints", "quintic",
    "quintic_duration",
]

logger = logging.getLogger(__name__)

#: Fraction of each joint's speed limit the time law may use (the rest is for feedback).
PLAN_VELOCITY_FRACTION = 0.9
_QUINTIC_PEAK = 15.0 / 8.0


def quintic(tau: float) -> tuple[float, float]:
    """``(s, ds/dτ)`` of the quintic time law at ``τ`` (clamped to [0, 1])."""
    tau = 0.0 if tau < 0.0 else (1.0 if tau > 1.0 else tau)
    t2 = tau * tau
    return t2 * tau * (10.0 - 15.0 * tau + 6.0 * t2), 30.0 * t2 * (1.0 - 2.0 * tau + t2)


def quintic_duration(delta: ArrayLike, vmax: ArrayLike, dt: float) -> float:
    """Shortest duration (a whole number of ``dt``, at least one) meeting the speed limits."""
    d = np.abs(np.asarray(delta, dtype=float))
    v = PLAN_VELOCITY_FRACTION * np.asarray(vmax, dtype=float)
    T = float(np.max(_QUINTIC_PEAK * d / v)) if d.size else 0.0
    return max(1, math.ceil(T / dt - 1e-9)) * dt


class JointReference(Protocol):
    """A timed joint reference: ``sample(t) -> (q_ref, q̇_ref)``, at rest at ``duration`` and after."""

    @property
    def duration(self) -> float: ...

    def sample(self, t: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]: ...


_Sample = Callable[[float], tuple[NDArray[np.float64], NDArray[np.float64]]]


def move_joints(
    model: KinematicModel,
    q0: ArrayLike,
    q_goal: ArrayLike,
    params: ResolvedRateParams,
    on_step: OnStep | None = None,
    stop_when: StopWhen | None = None,
    reference: KinematicModel | None = None,
) -> MotionResult:
    """Move from ``q0`` to ``q_goal`` in joint space, respecting speed limits and ranges.

    Ends when every joint is within ``params.joint_tolerance`` of ``q_goal`` after
    the time law's end; raises :class:`~tooluse.errors.UnreachablePose` (residual
    in rad, max norm) if that takes more than ``max_settle_steps`` extra steps, and
    :class:`~tooluse.errors.JointLimitViolation` if ``q0`` or ``q_goal`` is out of
    range. The result's Cartesian residuals compare the frame with its pose at
    ``q_goal``; ``max_path_deviation_m`` is the largest distance between the frame
    and its position at ``q_ref(t)`` (this evaluates ``model.forward`` at reference
    configurations, which the protocol allows: ``forward`` is a function of ``q``).

    ``reference`` (optional, a model of the same arm and frame, e.g. a kinematic
    copy) evaluates the frame at ``q_goal`` and at the reference configurations, so
    ``model`` is only ever asked at the measured ``q``: pass the executing arm as
    ``model`` and its copy as ``reference``, and each step sets one configuration
    on each instead of two on one.
    """
    c = step_constants(model, params)
    names = tuple(model.joint_names)
    start = check_joint_positions(q0, c.lower, c.upper, names)
    goal = check_joint_positions(q_goal, c.lower, c.upper, names)
    delta = goal - start
    duration = quintic_duration(delta, c.vmax, params.dt)
    logger.debug("move_joints: %.3f s for max |dq| %.4f rad", duration, float(np.abs(delta).max()))

    def sample(t: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        s, ds = quintic(t / duration)
        return start + s * delta, (ds / duration) * delta

    return _track(model, c, start, goal, duration, sample, params, on_step, stop_when, reference)


def follow_joint_reference(
    model: KinematicModel,
    q0: ArrayLike,
    path: JointReference,
    params: ResolvedRateParams,
    on_step: OnStep | None = None,
    stop_when: StopWhen | None = None,
    reference: KinematicModel | None = None,
) -> MotionResult:
    """Follow the timed joint reference ``path`` from ``q0`` (its start), as :func:`move_joints` does.

    The reference must stay inside the joint ranges and within the speed limits
    (less headroom for the feedback); its end ``path.sample(path.duration)`` is the
    goal. Raises like :func:`move_joints`; ``max_path_deviation_m`` measures the
    frame's distance from its position at ``q_ref(t)``.
    """
    c = step_constants(model, params)
    names = tuple(model.joint_names)
    start = check_joint_positions(q0, c.lower, c.upper, names)
    duration = float(path.duration)
    if not (math.isfinite(duration) and duration >= 0.0):
        raise MotionInputError(f"follow_joint_reference: the path's duration must be finite and >= 0, got {duration!r}")
    goal = check_joint_positions(path.sample(duration)[0], c.lower, c.upper, names)
    # a whole number of control periods, as the quintic's
    duration = max(1, math.ceil(duration / params.dt - 1e-9)) * params.dt
    logger.debug("follow_joint_reference: %.3f s", duration)
    return _track(model, c, start, goal, duration, path.sample, params, on_step, stop_when, reference)


def _track(
    model: KinematicModel,
    c: StepConstants,
    start: NDArray[np.float64],
    goal: NDArray[np.float64],
    duration: float,
    sample: _Sample,
    params: ResolvedRateParams,
    on_step: OnStep | None,
    stop_when: StopWhen | None,
    reference: KinematicModel | None,
) -> MotionResult:
    """The joint-space loop: ``qdot = q̇_ref + gain (q_ref − q)``, scaled to the limits."""
    names = tuple(model.joint_names)
    n = c.lower.size
    q = start.copy()
    dt, gain, jtol = params.dt, params.feedback_gain, params.joint_tolerance
    budget = round(duration / dt) + params.max_settle_steps
    if budget > params.max_motion_steps:
        raise too_long(model.frame_name, budget, params.max_motion_steps)
    forward = model.forward
    forward_ref = forward if reference is None else reference.forward
    T_goal = np.asarray(forward_ref(goal), dtype=float)

    max_dev = 0.0
    blocked: str | None = None
    stopped = False
    step = 0
    while True:
        t = step * dt
        q_ref, qd_ref = sample(t)
        err = q_ref - q
        residual = float(np.abs(goal - q).max())
        p_ref = np.asarray(forward_ref(q_ref), dtype=float)[:3, 3]
        p_cur = np.asarray(forward(q), dtype=float)[:3, 3]
        max_dev = max(max_dev, math.dist(p_ref.tolist(), p_cur.tolist()))
        if t >= duration:
            if residual <= jtol:
                break
            if step >= budget:
                detail = f"joint-space move not finished after {step} steps (rad, max norm)"
                if blocked is not None:
                    detail += f"; blocked by joint '{blocked}' at its range limit"
                raise UnreachablePose(model.frame_name, residual, jtol, detail=detail)
        qdot = scale_to_velocity_limits(qd_ref + gain * err, c.vmax)
        dq, i = limit_step_to_range(q, qdot * dt, c.lower, c.upper)
        if i is not None:
            blocked = names[i]
            qdot = dq / dt
        if on_step is None:
            q = np.minimum(np.maximum(q + dq, c.lower), c.upper)
        else:
            q = measured_q(on_step(qdot, dt), n)
        step += 1
        if stop_when is not None and stop_when(q):
            stopped = True
            break
    T = np.asarray(forward(q), dtype=float)
    perr = position_error(T, T_goal)
    oerr = orientation_error(T, T_goal)
    return MotionResult(q, step, step * dt, perr, oerr, max_dev, stopped, blocked)
