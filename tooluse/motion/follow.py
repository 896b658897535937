"""The Cartesian stepping loop: follow a reference path with resolved-rate control.

Each step, with measured joints ``q`` and path time ``τ`` (``τ = t`` unless the
joints' speed limits slow the path down, see below)::

    T_ref  = path.pose(τ)                         # the path end once τ = duration
    e      = pose_error(model.forward(q), T_ref)  # linear first, world frame
    V_fb   = feedback_gain · e ;  V_ff = path.twist(τ)   (0 after the end)
    qdot,σ = J⁺V_fb + σ J⁺V_ff + β N h            # σ = β = 1 unless a speed limit binds
    qdot  *= s,  s in [0, 1] so no joint leaves its range (limit_step_to_range)
    q      = q + qdot·dt    or    q = on_step(qdot, dt)   (the simulator applies it)
    τ     += σ·s·dt

With ``params.saturate_limits`` (the default) a joint that would leave its range
is *saturated* instead of scaling the whole step: it is held at its bound and
the other joints carry the task (:mod:`tooluse.motion.saturation`); the step
is scaled (and the joint reported as blocking) only when the others cannot.

Two refinements of the plain loop ``t += dt; V = twist(t) + K e``:

- the error compares the measured pose with the reference *at the same time*
  and the velocity is then applied over the next ``dt``; for a constant twist the
  tracking error decays as ``(1 − K·dt)^k`` with no steady lag or lead;
- when the joints cannot deliver the feed-forward within their speed limits,
  only the feed-forward is shortened (σ < 1) and the reference waits for the arm
  (τ advances by ``σ·dt``): the frame stays on the line instead of falling
  behind it. With σ = 1, τ = t and this is the plain loop.

Termination: after the path's end the loop converges on the end pose with
feedback only until both residuals are within tolerance. It raises
:class:`~tooluse.errors.UnreachablePose` (naming the frame, the residual to the
path end and, if a joint range blocked a step, that joint) when that takes more
than ``max_settle_steps``, when the reference stalls (σ < 1 %) for
``max_settle_steps`` consecutive steps, or when the path phase exceeds
``max_time_factor`` times the path's duration. So the loop is bounded by
``ceil(max_time_factor · duration / dt) + max_settle_steps`` steps.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from functools import partial
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tooluse.errors import UnreachablePose
from tooluse.geometry import pose_error
from tooluse.geometry._kernels import pose_error_to_entries
from tooluse.motion.controller import ResolvedRateParams, _qdot, step_constants, tracking_qdot
from tooluse.motion.exceptions import MotionInputError
from tooluse.motion._kernels import range_scale, step_within_range
from tooluse.motion.limits import check_joint_positions
from tooluse.motion.model import KinematicModel
from tooluse.motion.paths import CartesianPath, pose_entries
from tooluse.motion.result import MotionResult
from tooluse.motion.saturation import fast_qdot, limited_qdot
from tooluse.motion.sigma_bound import SigmaBound

if TYPE_CHECKING:  # a runtime import would make line_planning (which imports this) circular
    from tooluse.motion.line_planning.joint_reference import JointReference

__all__ = ["OnStep", "StopWhen", "follow_path"]

logger = logging.getLogger(__name__)

#: With a planned posture reference, damping starts below this smallest singular value
#: (instead of ``params.damping_sigma_min``): the plan's timing already bounds the speeds.
#: Damping trades line accuracy for speed: starting the LWA-4D's lines at its singular
#: mid-range pose (tools/bench_reach.py --mid-start), 0.01 left 401 of 403 planned lines
#: that reached their goal 1-10 mm off the line, 1e-4 left 82, 1e-6 leaves almost none
#: (81.2 % succeed, of a ceiling of 82.4 %). From the benchmark's other starts the same
#: lines succeed as with 0.01 (the LWA-4D's worst deviation fell from 0.72 to 0.28 mm).
POSTURE_DAMPING_SIGMA = 1e-6
#: A path step whose reference advances by less than this fraction of ``dt`` counts as stalled.
_STALL_FRACTION = 0.01

#: ``on_step(qdot, dt) -> q_measured``: apply a joint velocity for ``dt``, return the new ``q``.
OnStep = Callable[[NDArray[np.float64], float], ArrayLike]
#: ``stop_when(q) -> bool``: end the motion early (e.g. a contact was detected).
StopWhen = Callable[[NDArray[np.float64]], bool]


def measured_q(value: ArrayLike, n: int) -> NDArray[np.float64]:
    """The joint vector an ``on_step`` callback returned, as a float (n,) array."""
    q = np.asarray(value, dtype=float)
    if q.shape != (n,):
        raise MotionInputError(
            f"on_step: expected it to return joint positions with shape ({n},), got {q.shape}"
        )
    return q


def unreachable(
    frame: str,
    T_cur: NDArray[np.float64],
    T_goal: NDArray[np.float64],
    params: ResolvedRateParams,
    reason: str,
    blocked: str | None,
) -> UnreachablePose:
    """The error for a target not reached: the worse residual to ``T_goal`` and why."""
    e = pose_error(T_cur, T_goal)
    perr = math.sqrt(float(e[:3] @ e[:3]))
    oerr = math.sqrt(float(e[3:] @ e[3:]))
    if perr > params.position_tolerance or oerr <= params.orientation_tolerance:
        residual, tolerance = perr, params.position_tolerance
    else:
        residual, tolerance = oerr, params.orientation_tolerance
    detail = (
        f"{reason}; residual to the target: position {perr:.4g} m "
        f"(tol {params.position_tolerance:.4g}), orientation {oerr:.4g} rad "
        f"(tol {params.orientation_tolerance:.4g})"
    )
    if blocked is not None:
        detail += f"; blocked by joint '{blocked}' at its range limit"
    return UnreachablePose(frame, residual, tolerance, detail=detail)


def follow_path(
    model: KinematicModel,
    q0: ArrayLike,
    path: CartesianPath,
    params: ResolvedRateParams,
    on_step: OnStep | None = None,
    stop_when: StopWhen | None = None,
    q_goal: ArrayLike | None = None,
    posture: JointReference | None = None,
) -> MotionResult:
    """Drive ``model``'s controlled frame along ``path`` from joint positions ``q0``.

    ``q_goal`` (optional, e.g. from :func:`tooluse.motion.ik.solve_ik` for the
    path's end pose) changes the null-space target: instead of mid-range, the
    joints are pulled toward ``q0 + (τ/duration)(q_goal − q0)``, so the redundancy
    is spent on arriving in a configuration known to be good.

    ``posture`` (optional, e.g. the chain of
    :func:`tooluse.motion.line_planning.chain_planner.plan_path`) replaces the null-space pull by
    tracking that joint reference: ``h = q̇_ref(τ) + gain (q_ref(τ) − q)`` (see
    :mod:`tooluse.motion.line_planning.joint_reference`); it needs ``params.saturate_limits``
    and excludes ``q_goal``.

    ``on_step`` (optional) applies each joint velocity for ``dt`` and returns the
    measured joints; exceptions it raises (e.g. :class:`~tooluse.errors.MotionError`
    subclasses) propagate. ``stop_when(q)`` returning true ends the motion with
    ``stopped_early=True``. Raises :class:`~tooluse.errors.JointLimitViolation` if
    ``q0`` is out of range and :class:`~tooluse.errors.UnreachablePose` if the path
    end is not reached within tolerance in the step budgets of the module docstring
    (``max_settle_steps`` after the end, a stall, or ``max_time_factor`` x duration).
    """
    c = step_constants(model, params)
    names = tuple(model.joint_names)
    n = c.lower.size
    q = check_joint_positions(q0, c.lower, c.upper, names)
    duration = float(path.duration)
    if not (math.isfinite(duration) and duration > 0.0):
        raise MotionInputError(f"path.duration: expected a positive finite time, got {duration!r}")
    dt = params.dt
    gain = params.feedback_gain
    ptol, otol = params.position_tolerance, params.orientation_tolerance
    max_settle = params.max_settle_steps
    lower, upper = c.lower, c.upper
    forward, jacobian = model.forward, model.jacobian
    twist = path.twist
    # the reference's top rows as floats: no 4x4 array per step (any path: pose_entries)
    entries = getattr(path, "pose_entries", None) or partial(pose_entries, path)
    path_budget = math.ceil(params.max_time_factor * duration / dt)
    T_end = np.asarray(path.pose(duration), dtype=float)
    end_entries = pose_entries(path, duration)
    saturate = params.saturate_limits
    vmax, gw = c.vmax, c.gain_weights
    bounds = tuple(zip(lower.tolist(), upper.tolist(), vmax.tolist()))  # for fast_qdot
    smin, mdamp = params.damping_sigma_min, params.max_damping
    if posture is not None:
        if q_goal is not None or not saturate or posture.n_dofs != n:
            raise MotionInputError(
                f"follow_path: a posture reference needs saturate_limits=True, no q_goal and "
                f"{n} joints; got saturate_limits={saturate}, q_goal given: {q_goal is not None}, "
                f"{posture.n_dofs} joints"
            )
        # the chain was planned (and timed) through this region: damp only very close to
        # a singularity, where the planned joint speeds bound what the pseudo-inverse asks
        smin = min(smin, POSTURE_DAMPING_SIGMA)
    if q_goal is not None:
        q_start = q.copy()
        q_delta = check_joint_positions(q_goal, lower, upper, names) - q_start
    else:
        q_start, q_delta = c.mid, None
    zero6 = np.zeros(6)
    guard = SigmaBound(smin)  # skips most of the fast path's singular-value checks
    if params.limit_barrier:
        half2 = (0.5 * (upper - lower)) ** 2

        def pull(ref: NDArray[np.float64], q: NDArray[np.float64]) -> NDArray[np.float64]:
            # W grows as 1/((q − l)(u − q)) near a limit (1 at mid-range): limit_proximity_weights
            return gw * (ref - q) * (half2 / np.maximum((q - lower) * (upper - q), 1e-12))
    else:

        def pull(ref: NDArray[np.float64], q: NDArray[np.float64]) -> NDArray[np.float64]:
            return gw * (ref - q)

    tau = 0.0  # reference (path) time; advances by sigma * dt
    max_dev = 0.0
    blocked: str | None = None
    settle_start = -1
    stalled = 0  # consecutive path steps in which the reference hardly advanced
    step = 0
    logger.debug("follow_path: frame %s, %.3f s nominal", model.frame_name, duration)
    while True:
        inside = False  # the step is known to keep every joint in its range
        remaining = duration - tau
        on_path = remaining > 1e-9 * dt
        T_cur = forward(q)
        ex, ey, ez, wx, wy, wz = pose_error_to_entries(T_cur, entries(tau) if on_path else end_entries)
        V_fb = np.array((gain * ex, gain * ey, gain * ez, gain * wx, gain * wy, gain * wz))
        perr = math.sqrt(ex * ex + ey * ey + ez * ez)
        if perr > max_dev:
            max_dev = perr
        if on_path:
            if step >= path_budget or stalled >= max_settle:
                done = f"{tau / duration:.1%} of the path"
                reason = (
                    f"the reference stalled at {done} for {stalled} steps"
                    if stalled >= max_settle
                    else f"the reference covered only {done} in {step} steps "
                    f"({params.max_time_factor:g}x its nominal {duration:.4g} s): joint speed "
                    "limits or a singularity slowed it down"
                )
                raise unreachable(model.frame_name, T_cur, T_end, params, reason, blocked)
            V_ff = twist(tau)
            if remaining < dt:  # last, partial interval: do not overshoot the end
                V_ff = V_ff * (remaining / dt)
            if saturate:
                if posture is not None:
                    h = posture.posture(tau, q)
                else:
                    h = pull(q_start if q_delta is None else q_start + (tau / duration) * q_delta, q)
                J = jacobian(q)
                x = fast_qdot(J, q, V_fb + V_ff, h, bounds, dt, smin, guard)
                if x is not None:  # limited_qdot's common case, with the range check done
                    qdot, sigma, inside = x, 1.0, True
                else:
                    qdot, sigma, j = limited_qdot(
                        J, q, V_fb, V_ff, h, lower, upper, vmax, dt, smin, mdamp
                    )
                    if j is not None:
                        blocked = names[j]
            else:
                qdot, sigma = tracking_qdot(jacobian(q), q, V_fb, V_ff, c, params)
        else:
            oerr = math.sqrt(wx * wx + wy * wy + wz * wz)
            if perr <= ptol and oerr <= otol:
                break
            if settle_start < 0:
                settle_start = step
            elif step - settle_start >= max_settle:
                reason = f"not within tolerance {max_settle} steps after the path's end"
                raise unreachable(model.frame_name, T_cur, T_end, params, reason, blocked)
            if saturate:
                if posture is not None:
                    h = posture.posture(duration, q)
                else:
                    h = pull(q_start if q_delta is None else q_start + q_delta, q)
                qdot, _, j = limited_qdot(
                    jacobian(q), q, V_fb, zero6, h, lower, upper, vmax, dt, smin, mdamp
                )
                if j is not None:
                    blocked = names[j]
            else:
                qdot = _qdot(jacobian(q), q, V_fb, c, params)
            sigma = 0.0
        if inside or step_within_range(q, qdot, lower, upper, dt):
            new = None
        else:
            scale, i = range_scale(q, qdot * dt, lower, upper)
            if i is not None:
                blocked = names[i]
                qdot = qdot * scale
                sigma *= scale
            new = np.minimum(np.maximum(q + qdot * dt, lower), upper)  # clamps rounding only
        if on_step is None:
            q = q + qdot * dt if new is None else new
        else:
            q = measured_q(on_step(qdot, dt), n)
        if on_path:
            tau += sigma * dt if sigma * dt < remaining else remaining
            stalled = stalled + 1 if sigma < _STALL_FRACTION else 0
        step += 1
        if stop_when is not None and stop_when(q):
            e = pose_error(forward(q), T_end)
            perr = math.sqrt(float(e[:3] @ e[:3]))
            oerr = math.sqrt(float(e[3:] @ e[3:]))
            logger.debug("follow_path: stopped early after %d steps", step)
            return MotionResult(q, step, step * dt, perr, oerr, max_dev, True, blocked)
    logger.debug(
        "follow_path: done in %d steps, residual %.3g m / %.3g rad, max deviation %.3g m",
        step, perr, oerr, max_dev,
    )
    return MotionResult(q, step, step * dt, perr, oerr, max_dev, False, blocked)
