"""Joint limits: ranges, speed limits, the centering gradient, step limiting.

Two rules from DEVELOPERS.md:

- the whole joint-velocity vector is scaled down to meet the speed limits
  (:func:`scale_to_velocity_limits`); clipping one joint would bend the
  Cartesian path;
- a step is scaled as a whole so no joint leaves its range
  (:func:`limit_step_to_range`), and the joint that forced it is reported.

Null-space joint-limit avoidance uses ``h = −∇z = −W(q − q̄)`` for
``z = ½(q − q̄)ᵀW(q − q̄)``, ``q̄`` the mid-range. The default weights
(:func:`range_normalized_weights`) are ``W_ii = 1 / (half range)²``: then
``z = ½ Σ ((q_i − q̄_i) / half_i)²`` counts every joint in fractions of its own
range, so a joint with a short range is pushed back as hard, relative to its
range, as a long one, and ``|h_i| = 1/half_i`` at the limit.
:func:`limit_proximity_weights` is an alternative that grows without bound
near a limit.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tooluse.errors import JointLimitViolation
from tooluse.motion._kernels import bounded_fraction, range_scale, step_within_range
from tooluse.motion.exceptions import MotionInputError

__all__ = [
    "JointLimits",
    "centering_gradient",
    "check_joint_positions",
    "limit_proximity_weights",
    "limit_step_to_range",
    "bounded_fraction",
    "max_feasible_fraction",
    "range_normalized_weights",
    "scale_to_velocity_limits",
    "step_within_range",
]

logger = logging.getLogger(__name__)


def _readonly(values: ArrayLike, name: str, n: int | None = None) -> NDArray[np.float64]:
    try:
        arr = np.array(values, dtype=float).reshape(-1)
    except (TypeError, ValueError) as exc:
        raise MotionInputError(f"{name}: expected a vector of numbers, got {values!r} ({exc})")
    if n is not None and arr.shape != (n,):
        raise MotionInputError(f"{name}: expected {n} values, got {arr.size}: {arr.tolist()}")
    if not np.all(np.isfinite(arr)):
        raise MotionInputError(f"{name}: expected finite values, got {arr.tolist()}")
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, eq=False)
class JointLimits:
    """Position range ``[lower, upper]`` (rad) and speed limit ``velocity`` (rad/s) per joint.

    Validated at construction: equal lengths, finite, ``lower < upper``,
    ``velocity > 0``. The arrays are stored read-only.
    """

    lower: NDArray[np.float64]
    upper: NDArray[np.float64]
    velocity: NDArray[np.float64]

    def __post_init__(self) -> None:
        lower = _readonly(self.lower, "lower")
        upper = _readonly(self.upper, "upper", lower.size)
        velocity = _readonly(self.velocity, "velocity", lower.size)
        if lower.size == 0:
            raise MotionInputError("JointLimits: expected at least one joint, got none")
        bad = np.flatnonzero(~(lower < upper))
        if bad.size:
            i = int(bad[0])
            raise MotionInputError(
                f"JointLimits: joint {i} has lower {float(lower[i])!r} >= upper {float(upper[i])!r}"
            )
        bad = np.flatnonzero(~(velocity > 0.0))
        if bad.size:
            i = int(bad[0])
            raise MotionInputError(
                f"JointLimits: joint {i} has non-positive velocity limit {float(velocity[i])!r}"
            )
        object.__setattr__(self, "lower", lower)
        object.__setattr__(self, "upper", upper)
        object.__setattr__(self, "velocity", velocity)

    @classmethod
    def from_model(cls, model: object) -> JointLimits:
        """The limits of a :class:`~tooluse.motion.model.KinematicModel` (validated)."""
        return cls(model.lower, model.upper, model.velocity_limits)  # type: ignore[attr-defined]

    @property
    def n_dofs(self) -> int:
        return int(self.lower.size)

    @property
    def mid(self) -> NDArray[np.float64]:
        """Mid-range ``q̄ = (lower + upper) / 2``."""
        return 0.5 * (self.lower + self.upper)


def range_normalized_weights(lower: ArrayLike, upper: ArrayLike) -> NDArray[np.float64]:
    """The default centering weights ``W_ii = 1 / ((upper_i − lower_i) / 2)²``."""
    half = 0.5 * (np.asarray(upper, dtype=float) - np.asarray(lower, dtype=float))
    return 1.0 / (half * half)


def limit_proximity_weights(
    q: ArrayLike, lower: ArrayLike, upper: ArrayLike
) -> NDArray[np.float64]:
    """Weights that grow without bound near a limit (an alternative to the default).

    ``W_ii = half_i² / ((q_i − lower_i)(upper_i − q_i))``: 1 at mid-range, → ∞
    at either limit (a Chan & Dubey style penalty, evaluated at ``q``).
    """
    qa, lo, up = (np.asarray(x, dtype=float) for x in (q, lower, upper))
    half = 0.5 * (up - lo)
    gap = np.maximum((qa - lo) * (up - qa), 1e-12)
    return half * half / gap


def centering_gradient(
    q: ArrayLike,
    lower: ArrayLike,
    upper: ArrayLike,
    weights: ArrayLike | None = None,
) -> NDArray[np.float64]:
    """``h = −W (q − q̄)``, ``q̄ = (lower + upper)/2``; ``weights`` default to range-normalised."""
    lo = np.asarray(lower, dtype=float)
    up = np.asarray(upper, dtype=float)
    w = range_normalized_weights(lo, up) if weights is None else np.asarray(weights, dtype=float)
    return -w * (np.asarray(q, dtype=float) - 0.5 * (lo + up))


def scale_to_velocity_limits(qdot: ArrayLike, vmax: ArrayLike) -> NDArray[np.float64]:
    """``qdot · s`` with ``s = min(1, min_i vmax_i / |qdot_i|)``: direction kept, no clipping."""
    v = np.asarray(qdot, dtype=float)
    ratio = float((np.abs(v) / vmax).max())
    if ratio > 1.0:
        return v / ratio
    return v


def max_feasible_fraction(
    base: NDArray[np.float64], extra: NDArray[np.float64], vmax: NDArray[np.float64]
) -> float:
    """The largest ``β`` in [0, 1] with ``|base_i + β extra_i| <= vmax_i`` for all i.

    ``base`` must already satisfy the limits. This lets a lower-priority term
    (path feed-forward, null-space centering) use only the speed left over by a
    higher-priority one, instead of slowing everything down.
    """
    return bounded_fraction(base, extra, -vmax, vmax)


def limit_step_to_range(
    q: ArrayLike, dq: ArrayLike, lower: ArrayLike, upper: ArrayLike
) -> tuple[NDArray[np.float64], int | None]:
    """Scale the whole step ``dq`` so no joint leaves ``[lower, upper]``.

    Returns ``(dq · s, i)`` with the largest ``s`` in [0, 1] that keeps every
    joint moving *outward* inside its range, and ``i`` the index of the joint that
    set ``s`` (``None`` when the step was not shortened). A joint already outside
    its range may move back inward; moving further out gives ``s = 0``.
    """
    d = np.asarray(dq, dtype=float)
    s, i = range_scale(
        np.asarray(q, dtype=float), d, np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
    )
    return (d, None) if i is None else (d * s, i)


def check_joint_positions(
    q: ArrayLike,
    lower: ArrayLike,
    upper: ArrayLike,
    names: Sequence[str],
    slack: float = 1e-9,
) -> NDArray[np.float64]:
    """Coerce ``q`` and raise :class:`JointLimitViolation` for the first joint out of range."""
    lo = np.asarray(lower, dtype=float)
    up = np.asarray(upper, dtype=float)
    qa = _readonly(q, "q", lo.size).copy()
    bad = np.flatnonzero((qa < lo - slack) | (qa > up + slack))
    if bad.size:
        i = int(bad[0])
        name = names[i] if i < len(names) else f"joint {i}"
        raise JointLimitViolation(name, float(qa[i]), float(lo[i]), float(up[i]))
    return qa
