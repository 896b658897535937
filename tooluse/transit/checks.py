"""Input checks for joint-space planning: bounds and configurations, with the bad value echoed."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["as_bounds", "as_configuration", "as_positive_limits"]


def as_bounds(lower: ArrayLike, upper: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Finite 1-D joint bounds of one length with ``lower < upper`` everywhere."""
    lo = np.asarray(lower, dtype=float).reshape(-1)
    hi = np.asarray(upper, dtype=float).reshape(-1)
    if lo.shape != hi.shape or lo.size == 0:
        raise ValueError(f"joint bounds must be two vectors of one length, got {lo.shape} and {hi.shape}")
    if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi)) and np.all(lo < hi)):
        raise ValueError(f"joint bounds must be finite with lower < upper, got {lo.tolist()} / {hi.tolist()}")
    return lo, hi


def as_configuration(q: ArrayLike, lo: NDArray[np.float64], hi: NDArray[np.float64], what: str) -> NDArray[np.float64]:
    """A configuration of the bounds' length inside them (1e-9 rad of slack)."""
    v = np.asarray(q, dtype=float).reshape(-1)
    if v.shape != lo.shape:
        raise ValueError(f"{what} configuration must have {lo.size} joints, got {v.size}")
    if not np.all(np.isfinite(v)):
        raise ValueError(f"{what} configuration must be finite, got {v.tolist()}")
    bad = np.flatnonzero((v < lo - 1e-9) | (v > hi + 1e-9))
    if bad.size:
        j = int(bad[0])
        raise ValueError(f"{what} configuration: joint {j} at {v[j]:.4f} is outside [{lo[j]:.4f}, {hi[j]:.4f}]")
    return np.clip(v, lo, hi)


def as_positive_limits(values: ArrayLike, n: int, what: str) -> NDArray[np.float64]:
    """``n`` positive finite per-joint limits (velocity, acceleration)."""
    v = np.asarray(values, dtype=float).reshape(-1)
    if v.size == 1:
        v = np.full(n, float(v[0]))
    if v.shape != (n,) or not np.all(np.isfinite(v)) or not np.all(v > 0):
        raise ValueError(f"{what} must be {n} positive finite values, got {v.tolist()}")
    return v
