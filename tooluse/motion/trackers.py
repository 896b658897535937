"""Reference trackers: what :func:`~tooluse.motion.follow.follow_path` asks of its reference each step.

A tracker is the task of one motion (mink's ``Task``): it owns the Cartesian
path and the null-space reference, and gives the stepping loop three terms at
path time ``τ``::

    error(T_cur, τ)    e = pose_error(T_cur, path.pose(τ))   (linear first, world frame)
    feedforward(τ, r)  V_ff = path.twist(τ), shortened on the last partial interval
    nullspace(τ, q)    h, the joint velocity the null space of J should follow

The loop (:mod:`tooluse.motion.follow`) owns the gains on ``e``, the solve, the
integration, the range scaling and the termination. One tracker per null-space
mode:

- :class:`CenteringTracker`: ``h = K_n W (q̄ − q)``, toward mid-range (DEVELOPERS.md);
- :class:`GoalTracker`: ``h = K_n W (q_ref(τ) − q)`` with
  ``q_ref(τ) = q0 + (τ/duration)(q_goal − q0)``, toward a known-good final
  configuration (e.g. from :func:`tooluse.motion.ik.solve_ik`);
- :class:`PostureTracker`: ``h = q̇_ref(τ) + gain (q_ref(τ) − q)`` for a planned
  :class:`~tooluse.motion.line_planning.joint_reference.JointReference`.

With ``limit_barrier`` the pull of the first two is weighted by
``half² / ((q − lower)(upper − q))`` (1 at mid-range, growing near a limit; see
:func:`tooluse.motion.limits.limit_proximity_weights`).
"""

from __future__ import annotations

from functools import partial
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from tooluse.geometry._kernels import pose_error_to_entries
from tooluse.motion.controller import StepConstants
from tooluse.motion.paths import CartesianPath, pose_entries

if TYPE_CHECKING:  # a runtime import would make line_planning (which imports follow) circular
    from tooluse.motion.line_planning.joint_reference import JointReference

__all__ = ["CenteringTracker", "GoalTracker", "PathTracker", "PostureTracker"]

Array = NDArray[np.float64]


class PathTracker:
    """The error to a path's reference and its feed-forward; subclasses add :meth:`nullspace`."""

    def __init__(self, path: CartesianPath, dt: float) -> None:
        self.path = path
        self.dt = dt
        self.duration = float(path.duration)
        # the reference's top rows as floats: no 4x4 array per step (any path: pose_entries)
        self._entries = getattr(path, "pose_entries", None) or partial(pose_entries, path)
        self._twist = path.twist
        self.T_end: Array = np.asarray(path.pose(self.duration), dtype=float)
        self._end_entries = pose_entries(path, self.duration)

    def error(self, T_cur: Array, tau: float) -> tuple[float, ...]:
        """``pose_error(T_cur, path.pose(τ))`` as six floats."""
        return pose_error_to_entries(T_cur, self._entries(tau))

    def end_error(self, T_cur: Array) -> tuple[float, ...]:
        """``pose_error(T_cur, T_end)`` as six floats (the settle phase's error)."""
        return pose_error_to_entries(T_cur, self._end_entries)

    def feedforward(self, tau: float, remaining: float) -> Array:
        """``path.twist(τ)``, scaled by ``remaining / dt`` on the last, partial interval
        (``remaining = duration − τ``) so the reference does not overshoot the end."""
        V_ff = self._twist(tau)
        if remaining < self.dt:
            V_ff = V_ff * (remaining / self.dt)
        return V_ff

    def nullspace(self, tau: float, q: Array) -> Array:
        """``h`` at path time ``τ`` and joints ``q``."""
        raise NotImplementedError


class CenteringTracker(PathTracker):
    """Null space: the weighted pull toward mid-range, ``K_n W (q̄ − q)``."""

    def __init__(self, path: CartesianPath, c: StepConstants, barrier: bool) -> None:
        super().__init__(path, c.dt)
        self._gw, self._mid, self._lower, self._upper = c.gain_weights, c.mid, c.lower, c.upper
        self._half2 = (0.5 * (c.upper - c.lower)) ** 2 if barrier else None

    def pull(self, ref: Array, q: Array) -> Array:
        """``K_n W (ref − q)``, with the limit barrier's weights if enabled."""
        if self._half2 is None:
            return self._gw * (ref - q)
        gap = np.maximum((q - self._lower) * (self._upper - q), 1e-12)
        return self._gw * (ref - q) * (self._half2 / gap)

    def nullspace(self, tau: float, q: Array) -> Array:
        # pull(self._mid, q) written out: this runs every control step
        if self._half2 is None:
            return self._gw * (self._mid - q)
        gap = np.maximum((q - self._lower) * (self._upper - q), 1e-12)
        return self._gw * (self._mid - q) * (self._half2 / gap)


class GoalTracker(CenteringTracker):
    """Null space: the pull toward ``q0 + (τ/duration)(q_goal − q0)``."""

    def __init__(
        self, path: CartesianPath, c: StepConstants, barrier: bool, q0: Array, q_goal: Array
    ) -> None:
        super().__init__(path, c, barrier)
        self._q0 = q0.copy()
        self._delta = q_goal - self._q0

    def nullspace(self, tau: float, q: Array) -> Array:
        return self.pull(self._q0 + (tau / self.duration) * self._delta, q)


class PostureTracker(PathTracker):
    """Null space: track a planned joint chain, ``q̇_ref(τ) + gain (q_ref(τ) − q)``."""

    def __init__(self, path: CartesianPath, dt: float, posture: JointReference) -> None:
        super().__init__(path, dt)
        self._posture = posture.posture

    def nullspace(self, tau: float, q: Array) -> Array:
        return self._posture(tau, q)
