"""Joint-limit handling by saturation in the null space (SNS, Flacco, De Luca & Khatib 2012).

Scaling the whole joint velocity when one joint reaches its range (the plain
method) stalls the motion there: the task stops although the other joints
could still do it. Saturation instead takes that joint out of the solve, holds
it at the bound it can still move to, and lets the remaining joints carry the
task. Per step, with velocity bounds that include the position ranges::

    hi_i = min(vmax_i, (upper_i − q_i)/dt),  lo_i = max(−vmax_i, (lower_i − q_i)/dt)
    repeat:
        J_f = J[:, free];  r = V − J[:, sat] q̇_sat          (what the free joints must do)
        q̇_f = J_f⁺ r_fb + σ J_f⁺ r_ff + β N_f h_f          (σ = β = 1 when it fits)
        if every q̇_i is inside [lo_i, hi_i]: done
        saturate the joint that overshoots its *range* bound most

Only range bounds saturate a joint; a joint that would only exceed its speed
limit shortens the feed-forward fraction σ instead (the path waits for the arm,
as in :func:`tooluse.motion.controller.tracking_qdot`), which keeps the frame on
the path where saturating would trade path accuracy for speed.

When saturating no longer helps (fewer free joints than the task's rank), the
feed-forward fraction σ and the null-space fraction β are reduced instead, as in
:func:`tooluse.motion.controller.tracking_qdot`: the path then waits for the arm.
"""

from __future__ import annotations


import numpy as np
from numpy.typing import NDArray

from tooluse.motion._kernels import bounded_fraction, joints_inside, thin_svd
from tooluse.motion.pseudo_inverse import damped_svd, damping_lambda2, undamped_pinv_solve
from tooluse.motion.sigma_bound import SigmaBound

__all__ = ["fast_qdot", "limited_qdot", "saturated_qdot", "velocity_bounds"]

#: A joint is saturated only if the others' Jacobian keeps its smallest singular
#: value above this fraction of ``damping_sigma_min`` (else the path stalls there).
_SATURATION_SIGMA_FRACTION = 0.2


def velocity_bounds(
    q: NDArray[np.float64],
    lower: NDArray[np.float64],
    upper: NDArray[np.float64],
    vmax: NDArray[np.float64],
    dt: float,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``(lo, hi)``: the joint velocities that keep speed limits and ranges over one step."""
    hi = np.minimum(vmax, (upper - q) / dt)
    lo = np.maximum(-vmax, (lower - q) / dt)
    return np.minimum(lo, 0.0), np.maximum(hi, 0.0)


def _fit(x: NDArray[np.float64], lo: NDArray[np.float64], hi: NDArray[np.float64]) -> bool:
    return not (np.count_nonzero(x > hi) or np.count_nonzero(x < lo))


def saturated_qdot(
    J: NDArray[np.float64],
    V_feedback: NDArray[np.float64],
    V_feedforward: NDArray[np.float64],
    h: NDArray[np.float64],
    lo: NDArray[np.float64],
    hi: NDArray[np.float64],
    vmax: NDArray[np.float64],
    sigma_min: float,
    max_damping: float,
    task_rank: int = 6,
    svd: tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], int] | None = None,
) -> tuple[NDArray[np.float64], float, int | None]:
    """``(q̇, σ, joint)``: the joint velocity within ``[lo, hi]`` (see the module docstring).

    ``joint`` is the index of the last joint saturated at its range (``None`` if none was).
    ``svd`` is ``damped_svd(J, ...)`` when the caller has it already.
    """
    n = J.shape[1]
    free = np.ones(n, dtype=bool)
    qdot = np.zeros(n)
    last: int | None = None
    Jf, r_fb, hf, lof, hif = J, V_feedback, h, lo, hi
    U, g, Vt, rank = svd if svd is not None else damped_svd(Jf, sigma_min, max_damping)
    while True:
        if rank < Vt.shape[0]:
            Vt, U, g = Vt[:rank], U[:, :rank], g[:rank]
        VtT = Vt.T
        nh = hf - VtT @ (Vt @ hf)
        x = VtT @ (g * ((r_fb + V_feedforward) @ U)) + nh
        if _fit(x, lof, hif):
            qdot[free] = x
            return qdot, 1.0, last
        if int(free.sum()) > task_rank:
            # saturate only where the *range* binds; speed limits shorten σ instead
            vf = vmax[free]
            over = np.maximum(
                np.where(hif < vf, x - hif, -np.inf), np.where(lof > -vf, lof - x, -np.inf)
            )
            k = int(np.argmax(over))
            if over[k] > 0.0:
                j = int(np.flatnonzero(free)[k])
                trial = free.copy()
                trial[j] = False
                Jt = J[:, trial]
                Ut, st, Vtt = thin_svd(Jt)
                # only if the others can still carry the task (else: stall at the limit)
                if st[-1] >= _SATURATION_SIGMA_FRACTION * sigma_min:
                    qdot[j] = hi[j] if x[k] > hi[j] else lo[j]
                    free, last = trial, j
                    Jf = Jt
                    r_fb = V_feedback - J[:, ~free] @ qdot[~free]
                    hf, lof, hif = h[free], lo[free], hi[free]
                    U, Vt = Ut, Vtt
                    rank = int(np.count_nonzero(st > 1e-12))
                    g = st / (st * st + damping_lambda2(float(st[-1]), sigma_min, max_damping))
                    continue
                last = j  # the joint that blocks the task
        # no joint left to saturate: shorten the feed-forward, then the null-space term
        a = VtT @ (g * (r_fb @ U))
        if not _fit(a, lof, hif):
            qdot[free] = a * bounded_fraction(np.zeros_like(a), a, lof, hif)
            return qdot, 0.0, last
        b = VtT @ (g * (V_feedforward @ U))
        sigma = bounded_fraction(a, b, lof, hif)
        a = a + sigma * b
        qdot[free] = a + bounded_fraction(a, nh, lof, hif) * nh
        return qdot, sigma, last


def fast_qdot(
    J: NDArray[np.float64],
    q: NDArray[np.float64],
    V: NDArray[np.float64],
    h: NDArray[np.float64],
    bounds: tuple[tuple[float, float, float], ...],
    dt: float,
    sigma_min: float,
    guard: SigmaBound | None = None,
) -> NDArray[np.float64] | None:
    """The fast path of :func:`limited_qdot` alone: ``h + J⁺(V − J h)``, or ``None``.

    ``V = V_feedback + V_feedforward``; ``bounds`` holds ``(lower, upper, vmax)`` of
    each joint as floats (made once per motion). ``None`` unless ``J`` is away from
    singularities and the result is inside the speed limits with the step inside
    the ranges: then :func:`limited_qdot` returns ``(x, 1.0, None)`` with this ``x``,
    and ``q + x·dt`` needs no range check. ``guard`` (a motion's
    :class:`~tooluse.motion.sigma_bound.SigmaBound` for ``sigma_min``) skips most
    singular-value checks; the result is the same.
    """
    r = V - J.dot(h)
    y = undamped_pinv_solve(J, r, sigma_min) if guard is None else guard.solve(J, r)
    if y is None:
        return None
    x = h + y
    return x if joints_inside(x, q, bounds, dt) else None


def limited_qdot(
    J: NDArray[np.float64],
    q: NDArray[np.float64],
    V_feedback: NDArray[np.float64],
    V_feedforward: NDArray[np.float64],
    h: NDArray[np.float64],
    lower: NDArray[np.float64],
    upper: NDArray[np.float64],
    vmax: NDArray[np.float64],
    dt: float,
    sigma_min: float,
    max_damping: float,
) -> tuple[NDArray[np.float64], float, int | None]:
    """:func:`saturated_qdot` with the bounds of :func:`velocity_bounds`, and a fast path.

    The common case, ``J⁺V + N h = h + J⁺(V − J h)`` inside the speed limits and the
    step inside the ranges away from singularities, costs one Cholesky solve
    (:func:`~tooluse.motion.pseudo_inverse.undamped_pinv_solve`) and a comparison;
    only otherwise is the SVD taken and are the bounds built.
    """
    y = undamped_pinv_solve(J, V_feedback + V_feedforward - J.dot(h), sigma_min)
    if y is not None:
        x = h + y
        if joints_inside(x, q, zip(lower.tolist(), upper.tolist(), vmax.tolist()), dt):
            return x, 1.0, None
        svd = damped_svd(J, sigma_min, max_damping)
    else:  # near a singularity: damped, maybe rank-deficient
        svd = damped_svd(J, sigma_min, max_damping)
        U, g, Vt, rank = svd
        if rank == Vt.shape[0]:
            x = h + Vt.T @ (g * ((V_feedback + V_feedforward) @ U) - Vt @ h)
            if joints_inside(x, q, zip(lower.tolist(), upper.tolist(), vmax.tolist()), dt):
                return x, 1.0, None
    lo, hi = velocity_bounds(q, lower, upper, vmax, dt)
    return saturated_qdot(J, V_feedback, V_feedforward, h, lo, hi, vmax, sigma_min, max_damping, svd=svd)
