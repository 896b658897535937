"""Self-motion of a redundant arm: joint configurations that keep one end-effector pose.

A 7-joint arm controlling a 6-D pose has, at a regular configuration, a 1-D
null space of its Jacobian: the joints can move along a curve (the *self-motion
manifold*) while the controlled frame stays where it is. Two primitives, both
on any :class:`~tooluse.motion.model.KinematicModel`:

- :func:`project_to_pose`: Newton steps ``dq = J⁺ e`` (undamped up to a tiny
  regulariser, capped to ``max_step`` rad per iteration: full steps overshoot)
  from a nearby configuration onto the pose; the minimum-norm joint change, so
  consecutive waypoints of a path give a continuous chain;
- :func:`null_step`: a predictor step of ``delta`` rad along the unit null-space
  vector ``n`` (the right singular vector of the smallest singular value, the
  direction kept by ``direction``) followed by :func:`project_to_pose`;
- :func:`trace_self_motion`: samples of the self-motion curve through a
  configuration, both ways, inside the joint ranges.

Both return ``None`` when the correction does not converge (a singular or
unreachable pose): a caller treats that as "no configuration here".
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from tooluse.geometry._kernels import pose_error_floats
from tooluse.motion.model import KinematicModel
from tooluse.motion._kernels import fast_solve, full_svd

__all__ = ["null_direction", "null_step", "project_to_pose", "trace_self_motion"]

#: Default residuals (m, rad) at which a configuration counts as on the pose (a planned
#: configuration is a null-space reference: the controller's feedback holds the pose).
POSITION_TOLERANCE = 5e-5
ORIENTATION_TOLERANCE = 5e-4
#: Regulariser of ``J Jᵀ`` (keeps the solve finite; far below any singular value used).
_REGULARISER = 1e-10
_EYE6 = np.eye(6)


def project_to_pose(
    model: KinematicModel,
    q: NDArray[np.float64],
    T_world_goal: NDArray[np.float64],
    max_iterations: int = 8,
    max_step: float = 0.3,
    position_tolerance: float = POSITION_TOLERANCE,
    orientation_tolerance: float = ORIENTATION_TOLERANCE,
) -> NDArray[np.float64] | None:
    """The configuration near ``q`` at ``T_world_goal`` by capped Newton steps, or ``None``.

    Joint limits are not applied (the caller checks the result against them).
    """
    ptol2, otol2 = position_tolerance**2, orientation_tolerance**2
    forward, jacobian = model.forward, model.jacobian
    for _ in range(max_iterations + 1):
        ex, ey, ez, wx, wy, wz = pose_error_floats(forward(q), T_world_goal)
        if ex * ex + ey * ey + ez * ez <= ptol2 and wx * wx + wy * wy + wz * wz <= otol2:
            return q
        J = jacobian(q)
        dq = J.T @ fast_solve(J @ J.T + _REGULARISER * _EYE6, np.array((ex, ey, ez, wx, wy, wz)))
        m = float(np.abs(dq).max())
        if not math.isfinite(m):
            return None
        if m > max_step:
            dq *= max_step / m
        q = q + dq
    return None


def null_direction(model: KinematicModel, q: NDArray[np.float64]) -> tuple[NDArray[np.float64], float]:
    """``(n, σ_min)``: the unit joint vector along which the controlled frame does not
    move (sign arbitrary), and the Jacobian's smallest singular value at ``q``."""
    _, s, Vt = full_svd(model.jacobian(q))
    return Vt[-1], float(s[-1])


def null_step(
    model: KinematicModel,
    q: NDArray[np.float64],
    T_world_goal: NDArray[np.float64],
    delta: float,
    direction: NDArray[np.float64] | None = None,
    min_sigma: float = 0.0,
) -> tuple[NDArray[np.float64], NDArray[np.float64]] | None:
    """``(q', n)``: ``delta`` rad along the self-motion from ``q`` (on ``T_world_goal``), or ``None``.

    ``n`` is the null-space direction used, signed to agree with ``direction``
    when given (so repeated calls keep going the same way along the curve);
    a negative ``delta`` goes the other way. ``None`` also when the Jacobian's
    smallest singular value at ``q`` is below ``min_sigma`` (near a singularity
    the null space is not one direction, and tracking there is poor).
    """
    n, s_min = null_direction(model, q)
    if s_min < min_sigma:
        return None
    if direction is not None and float(n @ direction) < 0.0:
        n = -n
    out = project_to_pose(model, q + delta * n, T_world_goal)
    return None if out is None else (out, n)


def trace_self_motion(
    model: KinematicModel,
    q: NDArray[np.float64],
    T_world_goal: NDArray[np.float64],
    step: float,
    max_length: float,
    lower: NDArray[np.float64],
    upper: NDArray[np.float64],
    min_sigma: float = 0.0,
) -> tuple[list[NDArray[np.float64]], list[float]]:
    """Samples of the self-motion through ``q`` (on ``T_world_goal``) inside ``[lower, upper]``.

    Returns ``(configurations, arcs)``: ``q`` first (arc 0), then the samples going
    one way (arcs ``step, 2·step, ...``) and the other way (negative arcs), each way
    until a joint leaves its range, the correction fails, the Jacobian's smallest
    singular value falls below ``min_sigma``, ``max_length`` is covered, or the
    curve closes on itself (then the other way is not traced).
    """
    out, arcs = [q], [0.0]
    for sign in (1.0, -1.0):
        cur, direction, arc = q, None, 0.0
        while arc + step <= max_length + 1e-12:
            nxt = null_step(model, cur, T_world_goal, sign * step, direction, min_sigma)
            if nxt is None:
                break
            cand, n = nxt
            if np.count_nonzero(cand < lower) or np.count_nonzero(cand > upper):
                break
            arc += step
            direction = n  # the next step agrees with this one: the same way along the curve
            cur = cand
            out.append(cur)
            arcs.append(sign * arc)
            if arc > 2.5 * step and float(np.abs(cur - q).max()) < 0.75 * step:
                return out, arcs  # closed loop: the other way is the same curve
    return out, arcs
