"""The motion layer's numeric kernels: raw linear algebra and per-joint float loops.

The control loop runs these once per step (the goal selection and the line
planner once per iteration), so their constant cost matters more than their
asymptotics. Two kinds:

- **numpy's raw gufuncs** (``numpy.linalg._umath_linalg``: ``svd_s``, ``svd_f``,
  ``solve1``, ``eigvalsh_lo``). ``np.linalg.svd``/``solve``/``eigvalsh`` wrap them
  with checks and conversions that cost several µs per call for 6x7 matrices.
  The module is private to numpy, so each gufunc is used only if it exists and
  agrees with the public function on a probe matrix; otherwise the public
  function is used (same results, slower).
- **per-joint loops on Python floats** (range and bound checks, the largest
  feasible fraction of a step): for 7 joints a loop over ``tolist()`` costs
  about a third of the equivalent numpy expression.

No input is validated here; the callers (:mod:`tooluse.motion.pseudo_inverse`,
:mod:`tooluse.motion.limits`, :mod:`tooluse.motion.saturation`, ...) do.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterable
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "bounded_fraction",
    "eigvalsh",
    "fast_solve",
    "full_svd",
    "joints_inside",
    "range_scale",
    "step_within_range",
    "thin_svd",
]

Array = NDArray[np.float64]


def _raw(name: str, probe: Callable[[Any], bool], fallback: Any) -> Any:
    """numpy's raw gufunc ``name`` if it exists and ``probe(gufunc)`` holds, else ``fallback``."""
    try:
        raw = getattr(importlib.import_module("numpy.linalg._umath_linalg"), name)
        if probe(raw):
            return raw
    except Exception:  # pragma: no cover - depends on the numpy build
        pass
    return fallback  # pragma: no cover


_PROBE = np.arange(1.0, 43.0).reshape(6, 7) ** 0.5


def _thin_svd_agrees(raw: Any) -> bool:
    U, s, Vt = raw(_PROBE)
    return bool(U.shape == (6, 6) and Vt.shape == (6, 7) and np.allclose((U * s) @ Vt, _PROBE))


def _full_svd_agrees(raw: Any) -> bool:
    U, s, Vt = raw(_PROBE)
    return bool(
        Vt.shape == (7, 7)
        and np.allclose((U * s) @ Vt[:6], _PROBE)
        and abs(_PROBE @ Vt[-1]).max() < 1e-9
    )


def _solve_agrees(raw: Any) -> bool:
    A = np.array([[4.0, 1.0], [1.0, 3.0]])
    return bool(np.allclose(raw(A, np.array([1.0, 2.0])), np.linalg.solve(A, [1.0, 2.0])))


def _eigvalsh_agrees(raw: Any) -> bool:
    return bool(np.allclose(raw(np.array([[2.0, 1.0], [1.0, 2.0]])), [1.0, 3.0]))


_RAW_SVD = _raw("svd_s", _thin_svd_agrees, None)

#: ``solve(A, b)`` for a square, well-conditioned ``A`` (about 6 µs cheaper than ``np.linalg.solve``).
fast_solve: Callable[[Array, Array], Array] = _raw("solve1", _solve_agrees, np.linalg.solve)

#: ``eigvalsh(A)``: the ascending eigenvalues of a symmetric matrix.
eigvalsh: Callable[[Array], Array] = _raw("eigvalsh_lo", _eigvalsh_agrees, np.linalg.eigvalsh)

#: ``full_svd(J) -> (U, σ, Vᵀ)`` with the full square ``Vᵀ`` (about 15 µs cheaper per call).
full_svd: Callable[[Array], tuple[Array, Array, Array]] = _raw(
    "svd_f", _full_svd_agrees, lambda J: np.linalg.svd(J, full_matrices=True)
)


def thin_svd(J: Array) -> tuple[Array, Array, Array]:
    """``U, σ, Vᵀ`` of ``J`` (``full_matrices=False``); raises ``LinAlgError`` on failure.

    The raw gufunc (about 7 µs cheaper than ``np.linalg.svd``) signals failure
    with NaNs; then the public function is called, which raises.
    """
    if _RAW_SVD is not None:
        U, s, Vt = _RAW_SVD(J)
        if s[0] == s[0]:  # not NaN
            return U, s, Vt
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    return U, s, Vt


def step_within_range(q: Array, qdot: Array, lower: Array, upper: Array, dt: float) -> bool:
    """``lower <= q + qdot·dt <= upper`` for every joint.

    The same test as ``not (np.any(q + qdot*dt > upper) or np.any(q + qdot*dt < lower))``
    (the same float arithmetic), on Python floats.
    """
    for qi, vi, lo, up in zip(q.tolist(), qdot.tolist(), lower.tolist(), upper.tolist()):
        new = qi + vi * dt
        if new > up or new < lo:
            return False
    return True


def joints_inside(x: Array, q: Array, bounds: Iterable[tuple[float, float, float]], dt: float) -> bool:
    """``|x| <= vmax`` and ``lower <= q + x·dt <= upper`` for every joint, with ``bounds``
    the ``(lower, upper, vmax)`` of each joint as floats."""
    for xi, qi, (lo, up, v) in zip(x.tolist(), q.tolist(), bounds):
        if xi > v or -xi > v:
            return False
        new = qi + xi * dt
        if new > up or new < lo:
            return False
    return True


def bounded_fraction(base: Array, extra: Array, lo: Array, hi: Array) -> float:
    """The largest ``β`` in [0, 1] with ``lo <= base + β extra <= hi`` (``base`` inside)."""
    beta = 1.0
    for x, y, a, b in zip(base.tolist(), extra.tolist(), lo.tolist(), hi.tolist()):
        t = x + y
        if t > b and y > 0.0:
            f = (b - x) / y
        elif t < a and y < 0.0:
            f = (a - x) / y
        else:
            continue
        if f < beta:
            beta = f
    return beta if beta > 0.0 else 0.0


def range_scale(q: Array, d: Array, lower: Array, upper: Array) -> tuple[float, int | None]:
    """``(s, i)``: the largest ``s`` in [0, 1] that keeps every joint moving *outward*
    inside ``[lower, upper]`` over the step ``d``, and the joint ``i`` that set it
    (``(1.0, None)`` when the whole step fits or only inward-moving joints are outside)."""
    new = q + d
    if not (np.count_nonzero(new > upper) or np.count_nonzero(new < lower)):
        return 1.0, None
    scale = np.ones_like(d)
    over = (new > upper) & (d > 0.0)
    under = (new < lower) & (d < 0.0)
    scale[over] = (upper[over] - q[over]) / d[over]
    scale[under] = (lower[under] - q[under]) / d[under]
    i = int(np.argmin(scale))
    s = min(1.0, max(0.0, float(scale[i])))
    if s >= 1.0:
        return 1.0, None
    return s, i
