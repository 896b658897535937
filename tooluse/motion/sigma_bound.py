"""A lower bound on the Jacobian's smallest singular value along one motion.

The control loop's fast path (:func:`~tooluse.motion.pseudo_inverse.undamped_pinv_solve`)
needs to know that ``σ_m(J) > sigma_min`` before it solves ``JJᵀy = r`` without
damping; an eigenvalue solve of ``JJᵀ`` tells, every step. Singular values are
1-Lipschitz in the matrix (Weyl's inequality for singular values)::

    |σ_i(J) − σ_i(J')| <= ||J − J'||_2 <= ||J − J'||_F

and a Jacobian changes little between control steps, so a bound carried from the
last eigenvalue solve, ``b_k = b_{k−1} − ||J_k − J_{k−1}||_F``, is a certified
lower bound on ``σ_m(J_k)``. While it stays above ``sigma_min`` the eigenvalue
solve is skipped; when it does not, the solve runs and resets the bound to the
true ``σ_m``. The decision is the same as the per-step solve's (the bound never
says "above" when ``σ_m`` is not), so trajectories are unchanged; only the cost
drops (a matrix difference and a dot product instead of an eigenvalue solve).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from tooluse.motion._kernels import eigvalsh, fast_solve

__all__ = ["SigmaBound"]


class SigmaBound:
    """``J⁺r`` on the undamped fast path for the Jacobians of one motion, in order.

    One instance per motion (it remembers the last Jacobian it was given; the
    arrays passed in must not be changed afterwards). :attr:`solves` counts the
    eigenvalue solves actually taken, :attr:`calls` the calls.
    """

    __slots__ = ("sigma_min", "_s2", "_J", "_bound", "calls", "solves")

    def __init__(self, sigma_min: float) -> None:
        self.sigma_min = float(sigma_min)
        self._s2 = self.sigma_min * self.sigma_min
        self._J: NDArray[np.float64] | None = None
        self._bound = 0.0
        self.calls = 0
        self.solves = 0

    @property
    def bound(self) -> float:
        """The current lower bound on the smallest singular value of the last Jacobian
        (0 before the first call)."""
        return self._bound

    def solve(self, J: NDArray[np.float64], r: NDArray[np.float64]) -> NDArray[np.float64] | None:
        """As :func:`~tooluse.motion.pseudo_inverse.undamped_pinv_solve` ``(J, r, sigma_min)``."""
        self.calls += 1
        A = J.dot(J.T)
        previous = self._J
        if previous is not None:
            d = (J - previous).ravel()
            bound = self._bound - math.sqrt(d.dot(d))  # NaN in J: NaN, and the solve below
        else:
            bound = -1.0
        if not bound > self.sigma_min:
            self.solves += 1
            lam = float(eigvalsh(A)[0])
            if not lam > self._s2:  # near a singularity (or NaN): the caller damps
                self._J = None
                return None
            bound = math.sqrt(lam)
        self._J, self._bound = J, bound
        return fast_solve(A, r).dot(J)  # Jᵀy
