"""Global redundancy resolution along a Cartesian path: plan the posture before moving.

Resolved-rate control decides the arm's posture one step at a time; on a long
line a 7-joint arm can steer itself into a joint limit that a different posture
(the same end-effector poses, another point of each pose's self-motion) would
have avoided. :func:`plan_path` chooses the posture for the whole path first:

1. the path is cut into waypoints (``position_step`` m / ``rotation_step`` rad);
2. at the start pose, the self-motion through ``q0`` is traced both ways inside
   the joint ranges (:mod:`tooluse.motion.line_planning.self_motion`); its samples are the
   first layer (moving along it keeps the frame still: a *start self-motion*);
3. layer by layer, every kept configuration is carried to the next waypoint by
   the minimum-norm Newton projection and *branched* by ``±null_step`` along
   that pose's self-motion; candidates outside the ranges (less
   ``limit_margin``) or jumping more than ``max_joint_step`` are dropped, close
   ones merged; the cheapest ``beam_width`` of well-spread ones survive
   (dynamic programming over a beam);
4. cost = joint travel + ``limit_weight`` · a penalty growing near the limits
   + ``singularity_weight`` · a penalty growing as the Jacobian's smallest
   singular value falls below ``singular_soft_zone`` (the start self-motion
   stops below half of it); the cheapest configuration at the path's end is
   traced back. The residual of the UnreachablePose for "no chain" is the
   distance from ``q0``'s frame to the path's end (tolerance 0: nothing was moved).

The result, a :class:`PlannedPath`, is the same geometry on a new timing (a
pause for the start self-motion, slower segments where the planned joints would
exceed ``speed_fraction`` of their speed limits) and the joint chain as a
:class:`~tooluse.motion.line_planning.joint_reference.JointReference` for the null space of
:func:`~tooluse.motion.follow.follow_path`. When no chain exists within the
ranges, :class:`~tooluse.errors.UnreachablePose` says how far along the path
the search got. :func:`follow_planned` plans and follows in one call.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tooluse.errors import UnreachablePose
from tooluse.geometry import pose_error
from tooluse.motion.controller import ResolvedRateParams
from tooluse.motion.exceptions import MotionInputError
from tooluse.motion.follow import OnStep, StopWhen, follow_path
from tooluse.motion.line_planning.joint_reference import JointReference
from tooluse.motion.limits import check_joint_positions
from tooluse.motion.model import KinematicModel
from tooluse.motion.param_checks import check_fields, check_number
from tooluse.motion.paths import CartesianPath, RetimedPath
from tooluse.motion.result import MotionResult
from tooluse.motion.line_planning.chain_search import Via, expand, path_waypoints, penalties, spread_subset
from tooluse.motion.line_planning.self_motion import project_to_pose, trace_self_motion

__all__ = ["PlannedPath", "RedundancyParams", "follow_planned", "plan_path"]

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class RedundancyParams:
    """Resolution, beam and timing of :func:`plan_path` (validated at construction)."""

    position_step: float = 0.04
    """Largest translation (m) between waypoints."""
    rotation_step: float = 0.12
    """Largest rotation (rad) between waypoints."""
    null_step: float = 0.15
    """Self-motion (rad, joint-space norm) of one branch at one waypoint."""
    branches: int = 1
    """Branches each way along the self-motion per configuration and waypoint."""
    beam_width: int = 24
    """Configurations kept per waypoint."""
    merge_distance: float = 0.04
    """Configurations closer than this (rad, max norm) count as one."""
    limit_margin: float = 0.01
    """Planned configurations keep this far (rad) from every joint limit."""
    max_joint_step: float = 0.5
    """Largest joint change (rad) of one projection to the next waypoint; a larger one
    is split (the interval halved, up to 3 times), and dropped as a jump if it stays larger."""
    start_self_motion: bool = True
    """Allow moving along the start pose's self-motion before the path starts."""
    trace_step: float = 0.15
    """Sampling step (rad) of the start pose's self-motion."""
    max_trace_length: float = 12.0
    """Largest self-motion (rad) traced each way at the start pose."""
    speed_fraction: float = 0.5
    """Planned joint speeds stay within this fraction of the speed limits."""
    posture_gain: float = 5.0
    """Gain (1/s) of the null-space pull toward the planned chain."""
    limit_weight: float = 1.0
    """Weight of the limit-proximity penalty against joint travel (rad)."""
    limit_soft_zone: float = 0.3
    """The penalty starts this far (rad) from a limit."""
    singularity_weight: float = 1.0
    """Weight of the singularity penalty ``(1 − σ_min/singular_soft_zone)²`` (σ_min of J)."""
    singular_soft_zone: float = 0.1
    """The singularity penalty starts below this smallest singular value of the Jacobian
    (the controller damps below ``damping_sigma_min`` = 0.05, and damping costs tracking)."""

    def __post_init__(self) -> None:
        check_fields(
            self,
            positive=(
                "position_step", "rotation_step", "null_step", "merge_distance", "max_joint_step",
                "trace_step", "max_trace_length", "limit_soft_zone", "singular_soft_zone",
            ),
            non_negative=("limit_margin", "posture_gain", "limit_weight", "singularity_weight"),
            ints={"branches": 0, "beam_width": 1},
        )
        check_number(type(self).__name__, "speed_fraction", self.speed_fraction, maximum=1.0)


@dataclass(frozen=True, eq=False)
class PlannedPath:
    """A path with its planned posture: follow ``path`` with ``posture`` as the null-space reference."""

    path: RetimedPath
    """The original path's geometry on the planned timing."""
    posture: JointReference
    """The planned joint chain over the time of ``path``."""
    start_self_motion_rad: float
    """Joint travel (rad, summed norms) of the self-motion before the path starts."""
    waypoints: int
    """Configurations of the chain along the path (after the start self-motion)."""


def _segment_time(dq: NDArray[np.float64], vmax: NDArray[np.float64], nominal: float) -> float:
    return max(nominal, float(np.max(np.abs(dq) / vmax)), 1e-9)


def plan_path(
    model: KinematicModel,
    q0: ArrayLike,
    path: CartesianPath,
    params: RedundancyParams | None = None,
) -> PlannedPath:
    """The joint chain and timing to follow ``path`` from ``q0`` inside the joint ranges.

    ``model`` must be a kinematic model nothing else is stepping (``forward`` sets
    its state). Raises :class:`~tooluse.errors.UnreachablePose` when no chain within
    the ranges is found (the message says at which fraction of the path).
    """
    p = params or RedundancyParams()
    lower = np.asarray(model.lower, dtype=float)
    upper = np.asarray(model.upper, dtype=float)
    vmax = np.asarray(model.velocity_limits, dtype=float) * p.speed_fraction
    q_start = check_joint_positions(q0, lower, upper, tuple(model.joint_names))
    lo, hi = lower + p.limit_margin, upper - p.limit_margin
    phases, poses = path_waypoints(path, p.position_step, p.rotation_step)
    T0 = poses[0]
    q_on = project_to_pose(model, q_start.copy(), T0)
    if q_on is None or np.any(q_on < lower) or np.any(q_on > upper):
        raise _no_chain(model, path, q_start, 0.0, "the start configuration cannot be put on the path's start")

    def cost_at(qs: NDArray[np.float64]) -> NDArray[np.float64]:
        return penalties(model, qs, lower, upper, p.limit_soft_zone, p.limit_weight,
                         p.singular_soft_zone, p.singularity_weight)

    # layer 0: the start pose's self-motion through q0 (q0 itself is always a start)
    if p.start_self_motion:
        trace, arcs = trace_self_motion(model, q_on, T0, p.trace_step, p.max_trace_length, lower, upper,
                                        0.5 * p.singular_soft_zone)
    else:
        trace, arcs = [q_on], [0.0]
    inside = [i for i, q in enumerate(trace) if i == 0 or (np.all(q >= lo) and np.all(q <= hi))]
    Q = np.array([trace[i] for i in inside])
    C = np.abs(np.array([arcs[i] for i in inside])) + cost_at(Q)
    keep = spread_subset(Q, C, p.beam_width, p.merge_distance)
    layer_q, layer_cost = Q[keep], C[keep]
    parents: list[NDArray[np.int64]] = [np.array([inside[i] for i in keep])]  # into the trace
    vias: list[list[Via]] = [[[] for _ in keep]]
    layers = [layer_q]
    for k in range(1, len(poses)):
        cand = expand(model, layer_q, layer_cost, path, phases[k - 1], phases[k], lo, hi,
                      p.max_joint_step, p.null_step, p.branches)
        if not len(cand.qs):
            raise _no_chain(model, path, q_start, phases[k - 1] / path.duration,
                            "no configuration within the joint ranges continues the chain")
        C = cand.travel + cost_at(cand.qs)
        keep = spread_subset(cand.qs, C, p.beam_width, p.merge_distance)
        layer_q, layer_cost = cand.qs[keep], C[keep]
        parents.append(cand.parents[keep])
        vias.append([cand.vias[j] for j in keep])
        layers.append(layer_q)
    # trace the cheapest end back
    j = int(np.argmin(layer_cost))
    chain: Via = []
    for k in range(len(layers) - 1, 0, -1):
        chain.append((phases[k], layers[k][j]))
        chain.extend(reversed(vias[k][j]))
        j = int(parents[k][j])
    prefix = [trace[i] for i in _trace_indices(arcs, int(parents[0][j]))]
    chain.reverse()
    return _timed(path, prefix, chain, vmax, p)


def _trace_indices(arcs: list[float], end: int) -> list[int]:
    """Trace indices from q0 (index 0) to ``end``, in order along the self-motion."""
    if end == 0:
        return [0]
    side = 1.0 if arcs[end] > 0 else -1.0
    idx = [i for i, a in enumerate(arcs) if i == 0 or (a * side > 0 and abs(a) <= abs(arcs[end]))]
    return sorted(idx, key=lambda i: abs(arcs[i]))


def _timed(path: CartesianPath, prefix: list[NDArray[np.float64]],
           chain: Via, vmax: NDArray[np.float64],
           p: RedundancyParams) -> PlannedPath:
    """The planned timing: the start self-motion as a pause, then each segment at its
    nominal speed or slower, so the chain's joint speeds stay within ``vmax``."""
    qs = list(prefix)
    times, knots = [0.0], [0.0]
    self_motion = 0.0
    for a, b in zip(prefix, prefix[1:]):
        self_motion += float(np.linalg.norm(b - a))
        times.append(times[-1] + _segment_time(b - a, vmax, 0.0))
        knots.append(0.0)
    last, last_phase = prefix[-1], 0.0
    for phase, q in chain:
        times.append(times[-1] + _segment_time(q - last, vmax, phase - last_phase))
        knots.append(phase)
        qs.append(q)
        last, last_phase = q, phase
    timed = RetimedPath(path, tuple(times), tuple(knots))
    logger.debug("plan_path: %d knots, start self-motion %.3f rad, %.3f s (nominal %.3f s)",
                 len(times), self_motion, timed.duration, path.duration)
    return PlannedPath(timed, JointReference(tuple(times), np.array(qs), p.posture_gain),
                       self_motion, len(chain))


def _no_chain(model: KinematicModel, path: CartesianPath, q0: NDArray[np.float64],
              fraction: float, why: str) -> UnreachablePose:
    e = pose_error(model.forward(q0), path.pose(path.duration))
    residual = math.sqrt(float(e[:3] @ e[:3]))
    return UnreachablePose(model.frame_name, residual, 0.0,
                           detail=f"{why} (planned up to {fraction:.0%} of the path)")


def follow_planned(
    model: KinematicModel,
    q0: ArrayLike,
    path: CartesianPath,
    params: ResolvedRateParams,
    redundancy: RedundancyParams | None = None,
    on_step: OnStep | None = None,
    stop_when: StopWhen | None = None,
    planning_model: KinematicModel | None = None,
) -> tuple[MotionResult, PlannedPath]:
    """:func:`plan_path` on ``planning_model`` (default ``model``), then :func:`follow_path`.

    Pass a kinematic copy as ``planning_model`` when a simulator steps ``model``.
    """
    planned = plan_path(planning_model or model, q0, path, redundancy)
    result = follow_path(model, q0, planned.path, params, on_step=on_step, stop_when=stop_when,
                         posture=planned.posture)
    return result, planned
