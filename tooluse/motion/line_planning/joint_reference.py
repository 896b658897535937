"""A joint-space reference for the null space of a Cartesian motion.

A 7-joint arm following a 6-D path has one joint-space direction left at every
instant. :func:`tooluse.motion.follow.follow_path` normally spends it on pulling
the joints toward mid-range; given a :class:`JointReference` (e.g. the chain
planned by :func:`tooluse.motion.line_planning.chain_planner.plan_path`), it spends it on
tracking ``q_ref(τ)`` instead::

    h = q̇_ref(τ) + gain · (q_ref(τ) − q)        # projected into the null space of J

With ``q_ref`` on the path (``forward(q_ref(τ)) = path.pose(τ)``), the task part
``J⁺V`` and the projected ``h`` together reproduce ``q̇_ref``: the arm follows
the planned chain while the task feedback keeps the frame on the path.

``q_ref`` is piecewise linear through the knots ``(times[k], qs[k])`` and held
constant outside ``[times[0], times[-1]]`` (``q̇_ref`` zero there).
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tooluse.motion.exceptions import MotionInputError

__all__ = ["JointReference"]


@dataclass(frozen=True, eq=False)
class JointReference:
    """Piecewise-linear joint positions over path time, and the gain that pulls toward them."""

    times: tuple[float, ...]
    qs: NDArray[np.float64]
    gain: float = 5.0
    """Proportional gain (1/s) on ``q_ref − q`` (keep ``gain · dt`` well below 1)."""
    _slopes: NDArray[np.float64] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        times = tuple(float(t) for t in self.times)
        qs = np.array(self.qs, dtype=float)
        if qs.ndim != 2 or qs.shape[0] != len(times) or len(times) < 1:
            raise MotionInputError(
                f"JointReference: expected one joint vector per time, got {len(times)} times "
                f"and qs of shape {qs.shape}"
            )
        steps = np.diff(times)
        if not (np.all(np.isfinite(qs)) and all(math.isfinite(t) for t in times) and np.all(steps > 0)):
            raise MotionInputError(
                f"JointReference: expected finite joints and strictly increasing times, got {times}"
            )
        gain = float(self.gain)
        if not (math.isfinite(gain) and gain >= 0.0):
            raise MotionInputError(f"JointReference.gain: expected a non-negative number, got {self.gain!r}")
        qs.setflags(write=False)
        slopes = np.diff(qs, axis=0) / steps[:, None] if len(times) > 1 else np.zeros((0, qs.shape[1]))
        slopes.setflags(write=False)
        set_ = object.__setattr__
        set_(self, "times", times)
        set_(self, "qs", qs)
        set_(self, "gain", gain)
        set_(self, "_slopes", slopes)

    @property
    def n_dofs(self) -> int:
        return int(self.qs.shape[1])

    def at(self, t: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """``(q_ref(t), q̇_ref(t))``."""
        times = self.times
        if t <= times[0]:
            return self.qs[0], np.zeros(self.n_dofs)
        if t >= times[-1]:
            return self.qs[-1], np.zeros(self.n_dofs)
        k = bisect.bisect_right(times, t) - 1
        slope = self._slopes[k]
        return self.qs[k] + (t - times[k]) * slope, slope

    def posture(self, t: float, q: ArrayLike) -> NDArray[np.float64]:
        """The null-space input ``h = q̇_ref(t) + gain · (q_ref(t) − q)``."""
        q_ref, qdot_ref = self.at(t)
        return qdot_ref + self.gain * (q_ref - np.asarray(q, dtype=float))
