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

The parts (mink's split of task and solver): a *tracker*
(:mod:`tooluse.motion.trackers`, one per null-space mode) gives ``e``, ``V_ff``
and ``h``; a *rate solver* (:class:`SaturatingSolver` or :class:`ScalingSolver`)
turns them into ``qdot`` and σ; the loop (:func:`track`) owns the gain on
``e``, the range scaling, the integration and the termination.

Termination: after the path's end the loop converges on the end pose with
feedback only until both residuals are within tolerance. It raises
:class:`~tooluse.errors.UnreachablePose` (naming the frame, the residual to the
path end and, if a joint range blocked a step, that joint) when that takes more
than ``max_settle_steps``, when the reference stalls (σ < 1 %) for
``max_settle_steps`` consecutive steps, or when the path phase exceeds
``max_time_factor`` times the path's duration. So the loop is bounded by
``ceil(max_time_factor · duration / dt) + max_settle_steps`` steps, and by
``max_motion_steps``: a longer budget is refused before the first step, or cut
to the bound when ``stop_when`` may end the motion earlier.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tooluse.errors import UnreachablePose
from tooluse.geometry import pose_error
from tooluse.motion._kernels import range_scale, step_within_range
from tooluse.motion.controller import (
    ResolvedRateParams,
    StepConstants,
    rate_qdot,
    step_constants,
    tracking_qdot,
)
from tooluse.motion.exceptions import MotionInputError
from tooluse.motion.limits import check_joint_positions
from tooluse.motion.model import KinematicModel
from tooluse.motion.paths import CartesianPath
from tooluse.motion.result import MotionResult, too_long
from tooluse.motion.saturation import fast_qdot, limited_qdot
from tooluse.motion.sigma_bound import SigmaBound
from tooluse.motion.trackers import CenteringTracker, GoalTracker, PathTracker, PostureTracker

if TYPE_CHECKING:  # a runtime import would make line_planning (which imports this) circular
    from tooluse.motion.line_planning.joint_reference import JointReference

__all__ = ["OnStep", "SaturatingSolver", "ScalingSolver", "StopWhen", "follow_path", "track"]

logger = logging.getLogger(__name__)

#: With a planned posture reference, damping starts below this smallest singular value
#: (instead of ``params.damping_sigma_min``). The chain was planned and timed through
#: this region, so its joint speeds already bound what the pseudo-inverse asks; damping
#: only trades line accuracy for speed. A larger threshold leaves planned lines that
#: start near a singular configuration reaching their goal millimetres off the line
#: (``tools/bench_reach.py --mid-start`` measures it).
POSTURE_DAMPING_SIGMA = 1e-6
#: A path step whose reference advances by less than this fraction of ``dt`` counts as stalled.
_STALL_FRACTION = 0.01
_ZERO6 = np.zeros(6)
_ZERO6.setflags(write=False)

#: ``on_step(qdot, dt) -> q_measured``: apply a joint velocity for ``dt``, return the new ``q``.
OnStep = Callable[[NDArray[np.float64], float], ArrayLike]
#: ``stop_when(q) -> bool``: end the motion early (e.g. a contact was detected).
StopWhen = Callable[[NDArray[np.float64]], bool]

Array = NDArray[np.float64]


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


class SaturatingSolver:
    """``qdot`` by saturation in the null space (:mod:`tooluse.motion.saturation`), fast path first."""

    def __init__(self, jacobian: Callable[[Array], Array], c: StepConstants) -> None:
        self._jacobian, self._c = jacobian, c
        self._guard = SigmaBound(c.sigma_min)  # skips most of the fast path's singular-value checks

    def path_step(
        self, q: Array, V_fb: Array, V_ff: Array, h: Array
    ) -> tuple[Array, float, bool, int | None]:
        """``(qdot, σ, inside, joint)``: ``inside`` when the step is known to stay in range,
        ``joint`` the index of a joint that blocked the task (or ``None``)."""
        J = self._jacobian(q)
        x = fast_qdot(J, q, V_fb + V_ff, h, self._c, self._guard)
        if x is not None:  # limited_qdot's common case, with the range check done
            return x, 1.0, True, None
        qdot, sigma, j = limited_qdot(J, q, V_fb, V_ff, h, self._c)
        return qdot, sigma, False, j

    def settle_step(self, q: Array, V_fb: Array, h: Array) -> tuple[Array, int | None]:
        """``(qdot, joint)`` with feedback only."""
        qdot, _, j = limited_qdot(self._jacobian(q), q, V_fb, _ZERO6, h, self._c)
        return qdot, j


class ScalingSolver:
    """``qdot = J⁺V + N h`` scaled as a whole to the speed limits (the plain method)."""

    def __init__(self, jacobian: Callable[[Array], Array], c: StepConstants) -> None:
        self._jacobian, self._c = jacobian, c

    def path_step(
        self, q: Array, V_fb: Array, V_ff: Array, h: Array
    ) -> tuple[Array, float, bool, int | None]:
        qdot, sigma = tracking_qdot(self._jacobian(q), V_fb, V_ff, h, self._c)
        return qdot, sigma, False, None

    def settle_step(self, q: Array, V_fb: Array, h: Array) -> tuple[Array, int | None]:
        return rate_qdot(self._jacobian(q), V_fb, h, self._c), None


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

    With ``params.saturate_limits=False`` (the plain method) the null space always
    pulls toward mid-range without the limit barrier; ``q_goal`` and
    ``params.limit_barrier`` apply to the saturating method only.

    ``on_step`` (optional) applies each joint velocity for ``dt`` and returns the
    measured joints; exceptions it raises (e.g. :class:`~tooluse.errors.MotionError`
    subclasses) propagate. ``stop_when(q)`` returning true ends the motion with
    ``stopped_early=True``. Raises :class:`~tooluse.errors.JointLimitViolation` if
    ``q0`` is out of range and :class:`~tooluse.errors.UnreachablePose` if the path
    end is not reached within tolerance in the step budgets of the module docstring
    (``max_settle_steps`` after the end, a stall, or ``max_time_factor`` x duration).
    """
    c = step_constants(model, params)
    q = check_joint_positions(q0, c.lower, c.upper, tuple(model.joint_names))
    duration = float(path.duration)
    if not (math.isfinite(duration) and duration > 0.0):
        raise MotionInputError(f"path.duration: expected a positive finite time, got {duration!r}")
    tracker: PathTracker
    if posture is not None:
        n, saturate = c.lower.size, params.saturate_limits
        if q_goal is not None or not saturate or posture.n_dofs != n:
            raise MotionInputError(
                f"follow_path: a posture reference needs saturate_limits=True, no q_goal and "
                f"{n} joints; got saturate_limits={saturate}, q_goal given: {q_goal is not None}, "
                f"{posture.n_dofs} joints"
            )
        c = replace(c, sigma_min=min(c.sigma_min, POSTURE_DAMPING_SIGMA))
        tracker = PostureTracker(path, c.dt, posture)
    elif not params.saturate_limits:
        tracker = CenteringTracker(path, c, barrier=False)
    elif q_goal is not None:
        goal = check_joint_positions(q_goal, c.lower, c.upper, tuple(model.joint_names))
        tracker = GoalTracker(path, c, params.limit_barrier, q, goal)
    else:
        tracker = CenteringTracker(path, c, params.limit_barrier)
    solver = (SaturatingSolver if params.saturate_limits else ScalingSolver)(model.jacobian, c)
    return track(model, q, tracker, solver, c, params, on_step, stop_when)


def track(
    model: KinematicModel,
    q: Array,
    tracker: PathTracker,
    solver: SaturatingSolver | ScalingSolver,
    c: StepConstants,
    params: ResolvedRateParams,
    on_step: OnStep | None = None,
    stop_when: StopWhen | None = None,
) -> MotionResult:
    """The stepping loop of :func:`follow_path` (see the module docstring), from checked joints ``q``.

    A documented hot loop: it runs once per control step, so the per-step state stays
    in locals and the trackers' and solvers' methods are bound once.
    """
    dt, gain, duration, names = c.dt, params.feedback_gain, tracker.duration, tuple(model.joint_names)
    ptol, otol, max_settle = params.position_tolerance, params.orientation_tolerance, params.max_settle_steps
    lower, upper, n = c.lower, c.upper, c.lower.size
    forward, error, end_error = model.forward, tracker.error, tracker.end_error
    feedforward, nullspace = tracker.feedforward, tracker.nullspace
    path_step, settle_step = solver.path_step, solver.settle_step
    path_budget = math.ceil(params.max_time_factor * duration / dt)
    if path_budget + max_settle > params.max_motion_steps:
        if stop_when is None:  # (a motion that may stop early is cut at the bound instead)
            raise too_long(model.frame_name, path_budget + max_settle, params.max_motion_steps)
        path_budget = params.max_motion_steps - max_settle
    tau = max_dev = 0.0  # tau: the reference (path) time; advances by sigma * dt
    blocked: str | None = None
    settle_start, stalled, step = -1, 0, 0  # stalled: consecutive path steps hardly advancing
    logger.debug("follow_path: frame %s, %.3f s nominal", model.frame_name, duration)
    while True:
        remaining = duration - tau
        on_path = remaining > 1e-9 * dt
        T_cur = forward(q)
        ex, ey, ez, wx, wy, wz = error(T_cur, tau) if on_path else end_error(T_cur)
        V_fb = np.array((gain * ex, gain * ey, gain * ez, gain * wx, gain * wy, gain * wz))
        perr = math.sqrt(ex * ex + ey * ey + ez * ez)
        if perr > max_dev:
            max_dev = perr
        if on_path:
            if step >= path_budget or stalled >= max_settle:
                reason = _path_failure(tau / duration, stalled, max_settle, step, params, duration)
                raise unreachable(model.frame_name, T_cur, tracker.T_end, params, reason, blocked)
            qdot, sigma, inside, j = path_step(q, V_fb, feedforward(tau, remaining), nullspace(tau, q))
        else:
            oerr = math.sqrt(wx * wx + wy * wy + wz * wz)
            if perr <= ptol and oerr <= otol:
                break
            if settle_start < 0:
                settle_start = step
            elif step - settle_start >= max_settle:
                reason = f"not within tolerance {max_settle} steps after the path's end"
                raise unreachable(model.frame_name, T_cur, tracker.T_end, params, reason, blocked)
            qdot, j = settle_step(q, V_fb, nullspace(duration, q))
            sigma, inside = 0.0, False
        if j is not None:
            blocked = names[j]
        new = None  # the range-scaled, clamped next joints, when the step needed scaling
        if not (inside or step_within_range(q, qdot, lower, upper, dt)):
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
            e = pose_error(forward(q), tracker.T_end)
            logger.debug("follow_path: stopped early after %d steps", step)
            return MotionResult(q, step, step * dt, math.sqrt(float(e[:3] @ e[:3])),
                                math.sqrt(float(e[3:] @ e[3:])), max_dev, True, blocked)
    logger.debug(
        "follow_path: done in %d steps, residual %.3g m / %.3g rad, max deviation %.3g m",
        step, perr, oerr, max_dev,
    )
    return MotionResult(q, step, step * dt, perr, oerr, max_dev, False, blocked)


def _path_failure(
    done: float, stalled: int, max_settle: int, step: int, params: ResolvedRateParams, duration: float
) -> str:
    """Why the path phase ended without reaching the path's end."""
    if stalled >= max_settle:
        return f"the reference stalled at {done:.1%} of the path for {stalled} steps"
    return (
        f"the reference covered only {done:.1%} of the path in {step} steps "
        f"({params.max_time_factor:g}x its nominal {duration:.4g} s): joint speed "
        "limits or a singularity slowed it down"
    )
