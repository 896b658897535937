"""Time parametrization of a piecewise-straight joint path within speed and acceleration limits.

Each straight segment ``w_k → w_{k+1}`` is traversed as ``q = w_k + s(t) Δ_k`` with a
trapezoidal (or, when the segment is short, triangular) profile of ``s`` that starts
and ends at rest. All joints share ``s``, so the arm stays *exactly* on the segment the
planner checked for collisions; a blended profile would cut the corners, leaving the
checked path. For ``Δ_k`` the fastest profile meeting every joint's limits has

    ṡ_max = min_i  f·v_i / |Δ_ki|,     s̈_max = min_i  f·a_i / |Δ_ki|,

with ``f`` the fraction of the limits the plan may use (the rest is for feedback).
A triangle is used when ``ṡ_max² / s̈_max > 1`` (the peak speed is not reached).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tooluse.transit.checks import as_positive_limits

__all__ = ["TimedPath", "time_parametrize"]


@dataclass(frozen=True)
class TimedPath:
    """Rest-to-rest straight segments between ``waypoints``; segment k spans ``starts[k]`` to ``starts[k+1]``."""

    waypoints: NDArray[np.float64]  # (k+1, n)
    starts: NDArray[np.float64]  # (k+1,): start time of each segment, last = duration
    peak_s_rate: NDArray[np.float64]  # (k,): ṡ reached on each segment
    s_accel: NDArray[np.float64]  # (k,): s̈ used on each segment

    @property
    def duration(self) -> float:
        return float(self.starts[-1])

    def sample(self, t: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Reference ``(q, q̇)`` at time ``t`` (clamped to ``[0, duration]``)."""
        if len(self.waypoints) == 1 or t >= self.duration:
            return self.waypoints[-1].copy(), np.zeros(self.waypoints.shape[1])
        t = max(t, 0.0)
        k = min(int(np.searchsorted(self.starts, t, side="right")) - 1, len(self.peak_s_rate) - 1)
        s, ds = _profile(t - self.starts[k], self.peak_s_rate[k], self.s_accel[k])
        delta = self.waypoints[k + 1] - self.waypoints[k]
        return self.waypoints[k] + s * delta, ds * delta


def _segment_time(v: float, a: float) -> float:
    if v * v / a >= 1.0:  # triangle: accelerate to s = 1/2, then decelerate
        return 2.0 * math.sqrt(1.0 / a)
    return 1.0 / v + v / a


def _profile(tau: float, v: float, a: float) -> tuple[float, float]:
    """``(s, ṡ)`` of the rest-to-rest profile at time ``tau`` into the segment."""
    if v * v / a >= 1.0:
        v = math.sqrt(a)  # the triangle's peak speed
        t_acc = v / a
        total = 2.0 * t_acc
    else:
        t_acc = v / a
        total = 1.0 / v + t_acc
    tau = min(max(tau, 0.0), total)
    if tau < t_acc:
        return 0.5 * a * tau * tau, a * tau
    if tau > total - t_acc:
        r = total - tau
        return 1.0 - 0.5 * a * r * r, a * r
    return 0.5 * a * t_acc * t_acc + v * (tau - t_acc), v


def time_parametrize(
    waypoints: ArrayLike, vmax: ArrayLike, amax: ArrayLike, fraction: float = 0.9
) -> TimedPath:
    """The fastest rest-to-rest timing of the path within ``fraction`` of the limits."""
    w = np.asarray(waypoints, dtype=float)
    if w.ndim != 2 or len(w) == 0:
        raise ValueError(f"waypoints must be a (k, n) array, got shape {w.shape}")
    if not 0.0 < fraction <= 1.0:
        raise ValueError(f"fraction must be in (0, 1], got {fraction!r}")
    n = w.shape[1]
    v_lim = fraction * as_positive_limits(vmax, n, "velocity limits")
    a_lim = fraction * as_positive_limits(amax, n, "acceleration limits")
    starts, rates, accels = [0.0], [], []
    for k in range(len(w) - 1):
        d = np.abs(w[k + 1] - w[k])
        moving = d > 0.0
        if not np.any(moving):
            continue
        v = float(np.min(v_lim[moving] / d[moving]))
        a = float(np.min(a_lim[moving] / d[moving]))
        rates.append(min(v, math.sqrt(a)))
        accels.append(a)
        starts.append(starts[-1] + _segment_time(v, a))
    kept = [w[0]] + [w[k + 1] for k in range(len(w) - 1) if np.any(w[k + 1] != w[k])]
    return TimedPath(np.array(kept), np.array(starts), np.array(rates), np.array(accels))
