"""Damped pseudo-inverse and exact null-space projector from one SVD.

For ``J = U diag(σ) Vᵀ`` (m x n, singular values descending)::

    J⁺ = V diag(σ_i / (σ_i² + λ²)) Uᵀ          (over the numerical rank r)
    N  = I − V_r V_rᵀ                           (exact projector onto null(J))

The damping is zero while the smallest singular value ``σ_m`` is at least the
threshold ``sigma_min`` and grows smoothly to ``max_damping²`` as ``σ_m → 0``
(Nakamura & Hanafusa 1986; Maciejewski & Klein 1988)::

    λ² = (1 − (σ_m / sigma_min)²) · max_damping²     if σ_m < sigma_min, else 0

so away from singularities ``J⁺ = Jᵀ(JJᵀ)⁻¹`` exactly, and near them every gain
``σ/(σ²+λ²)`` stays bounded (by ``1/sigma_min`` when ``max_damping == sigma_min``).
The null-space projector is built from the right singular vectors of the same
SVD, not as ``I − J⁺J`` from the damped inverse (that one leaks task motion
where damping is active): ``J N = 0`` to rounding.

``rank`` counts singular values above ``rank_tol`` (numpy's default
``max(m, n) · eps · σ_1`` when not given); directions below it get zero gain.

The control loop's fast path, :func:`undamped_pinv_solve`, needs no SVD: when
``σ_m > sigma_min`` there is no damping and ``J⁺ = Jᵀ(JJᵀ)⁻¹`` exactly, and
``σ_m² = λ_min(JJᵀ)``: one symmetric eigenvalue solve of the m x m ``JJᵀ`` tells
(about a third of the SVD's cost for 6x7). Then ``J⁺r = Jᵀy`` with ``JJᵀy = r``
(``cond(JJᵀ) = cond(J)² < (σ_1/sigma_min)²``: a few thousand for an arm's
Jacobian). Otherwise it answers ``None`` and the caller takes the SVD path.
"""

from __future__ import annotations

import logging
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tooluse.motion._kernels import eigvalsh, fast_solve, thin_svd
from tooluse.motion.exceptions import MotionInputError

__all__ = [
    "DampedPinv",
    "damped_pinv",
    "damped_svd",
    "damping_lambda2",
    "thin_svd",
    "undamped_pinv_solve",
]

logger = logging.getLogger(__name__)

_EPS = float(np.finfo(float).eps)


def undamped_pinv_solve(
    J: NDArray[np.float64], r: NDArray[np.float64], sigma_min: float
) -> NDArray[np.float64] | None:
    """``J⁺r = Jᵀ(JJᵀ)⁻¹r`` if the smallest singular value of ``J`` exceeds ``sigma_min``, else ``None``.

    ``J`` is m x n with m <= n (a float array), ``r`` has m entries. With
    ``σ_m > sigma_min`` neither damping nor rank truncation applies, so the result
    equals ``damped_pinv(J, sigma_min, ...)[0] @ r`` (to rounding). ``None`` means
    "near a singularity" (or non-finite input): use :func:`damped_svd`. No
    validation: control-loop code.
    """
    A = J.dot(J.T)  # ndarray.dot: about half the call overhead of ``@`` for these sizes
    # σ_m² = λ_min(JJᵀ); ``not >`` is also true for NaN
    if not eigvalsh(A)[0] > sigma_min * sigma_min:
        return None
    return fast_solve(A, r).dot(J)  # Jᵀy


def damping_lambda2(sigma_smallest: float, sigma_min: float, max_damping: float) -> float:
    """The damping ``λ²`` for the smallest singular value ``sigma_smallest``."""
    if sigma_smallest >= sigma_min:
        return 0.0
    ratio = sigma_smallest / sigma_min
    return (1.0 - ratio * ratio) * max_damping * max_damping


class DampedPinv(NamedTuple):
    """Result of :func:`damped_pinv`: unpacks as ``J_pinv, N``."""

    pinv: NDArray[np.float64]
    """``J⁺`` (n x m)."""
    nullspace: NDArray[np.float64]
    """``N = I − V_r V_rᵀ`` (n x n), the exact projector onto the null space of ``J``."""


def _gains(
    s: NDArray[np.float64], sigma_min: float, max_damping: float, tol: float
) -> tuple[NDArray[np.float64], int]:
    """``σ_i/(σ_i²+λ²)`` over the numerical rank (zero beyond it), and the rank."""
    rank = int(np.count_nonzero(s > tol))
    lam2 = damping_lambda2(float(s[-1]), sigma_min, max_damping)
    gains = np.zeros_like(s)
    sr = s[:rank]
    gains[:rank] = sr / (sr * sr + lam2)
    return gains, rank


def damped_svd(
    J: NDArray[np.float64],
    sigma_min: float,
    max_damping: float,
    rank_tol: float | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], int]:
    """``(U, g, Vᵀ, r)`` from one SVD: ``J⁺ = V diag(g) Uᵀ``, ``N = I − V_rᵀV_r`` with ``V_r = Vᵀ[:r]``.

    ``g_i = σ_i/(σ_i² + λ²)`` over the numerical rank ``r`` and 0 beyond it. No
    validation: this is the control-loop fast path (``J⁺x = Vᵀᵀ(g · (x U))``).
    """
    U, s, Vt = thin_svd(J)
    s_m = s[-1]
    if s_m >= sigma_min and s_m > (
        rank_tol if rank_tol is not None else max(J.shape) * _EPS * s[0]
    ):  # full rank, undamped: the common case
        return U, 1.0 / s, Vt, s.size
    tol = rank_tol if rank_tol is not None else max(J.shape) * _EPS * float(s[0])
    gains, rank = _gains(s, sigma_min, max_damping, tol)
    return U, gains, Vt, rank


def damped_pinv(
    J: ArrayLike,
    sigma_min: float = 0.05,
    max_damping: float = 0.05,
    rank_tol: float | None = None,
) -> DampedPinv:
    """``(J⁺, N)`` from one SVD of ``J`` (see the module docstring).

    ``sigma_min`` is the threshold below which the smallest singular value starts
    damping; ``max_damping`` is ``λ`` at an exact singularity.
    """
    A = np.asarray(J, dtype=float)
    if A.ndim != 2 or A.size == 0 or not np.all(np.isfinite(A)):
        raise MotionInputError(
            f"Expected a finite 2-D Jacobian, got array with shape {A.shape}"
        )
    if not (sigma_min > 0.0 and max_damping >= 0.0):
        raise MotionInputError(
            f"Expected sigma_min > 0 and max_damping >= 0, got {sigma_min!r}, {max_damping!r}"
        )
    U, gains, Vt, rank = damped_svd(A, sigma_min, max_damping, rank_tol)
    Vr = Vt[:rank]
    return DampedPinv((Vt.T * gains) @ U.T, np.eye(A.shape[1]) - Vr.T @ Vr)
