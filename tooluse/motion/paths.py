"""Cartesian reference paths for the controlled frame.

A path has a ``duration`` (s), ``pose(t) -> T_world_frame`` (clamped to
``[0, duration]``) and ``twist(t) -> [v, w]`` (the feed-forward twist, linear
first, world frame, at the frame's origin; zero outside ``[0, duration)``).

- :class:`LinePath`: constant velocity along the straight line, orientation
  along the SO(3) geodesic (the report's constant ``V_e``).
- :class:`ScrewPath`: rotation about a world axis combined with translation
  along it by the thread pitch: the screw-driving motion.
- :class:`RetimedPath`: another path's poses on a new, piecewise-linear
  timing (pauses included): the same geometry, followed at another speed.

``pose`` and ``twist`` run once per control step: their constants are
precomputed at construction and they do no validation.
"""

from __future__ import annotations

import bisect
import logging
import math
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from tooluse.geometry import check_transform, check_vector3, so3_log
from tooluse.geometry._kernels import exp_entries
from tooluse.motion.exceptions import MotionInputError

__all__ = ["CartesianPath", "LinePath", "RetimedPath", "ScrewPath", "MIN_DURATION", "pose_entries"]

logger = logging.getLogger(__name__)

#: The shortest duration a path reports (s), so a zero-length path is well defined.
MIN_DURATION = 1e-6


@runtime_checkable
class CartesianPath(Protocol):
    """What :func:`tooluse.motion.follow.follow_path` follows."""

    @property
    def duration(self) -> float: ...

    def pose(self, t: float) -> NDArray[np.float64]: ...

    def twist(self, t: float) -> NDArray[np.float64]: ...


def _positive(value: float, name: str) -> float:
    v = float(value)
    if not (math.isfinite(v) and v > 0.0):
        raise MotionInputError(f"{name}: expected a positive finite number, got {value!r}")
    return v


def _frozen(arr: NDArray[np.float64]) -> NDArray[np.float64]:
    arr.setflags(write=False)
    return arr


_ZERO_TWIST = _frozen(np.zeros(6))


def _rotated_entries(
    e: tuple[float, ...], r: tuple[float, ...], px: float, py: float, pz: float
) -> tuple[float, ...]:
    """The top three rows of ``[E @ R, p]`` (12 floats, row-major) for row-major 3x3 ``e``, ``r``."""
    e0, e1, e2, e3, e4, e5, e6, e7, e8 = e
    r0, r1, r2, r3, r4, r5, r6, r7, r8 = r
    return (
        e0 * r0 + e1 * r3 + e2 * r6, e0 * r1 + e1 * r4 + e2 * r7, e0 * r2 + e1 * r5 + e2 * r8, px,
        e3 * r0 + e4 * r3 + e5 * r6, e3 * r1 + e4 * r4 + e5 * r7, e3 * r2 + e4 * r5 + e5 * r8, py,
        e6 * r0 + e7 * r3 + e8 * r6, e6 * r1 + e7 * r4 + e8 * r7, e6 * r2 + e7 * r5 + e8 * r8, pz,
    )


def _matrix(entries: tuple[float, ...]) -> NDArray[np.float64]:
    """The 4x4 pose whose top three rows are ``entries`` (12 floats, row-major)."""
    return np.array((*entries, 0.0, 0.0, 0.0, 1.0)).reshape(4, 4)


def pose_entries(path: CartesianPath, t: float) -> tuple[float, ...]:
    """``path.pose(t)``'s top three rows as 12 floats (row-major), by ``path.pose_entries`` if it has one."""
    entries = getattr(path, "pose_entries", None)
    if entries is not None:
        return entries(t)  # type: ignore[no-any-return]
    r0, r1, r2, _ = np.asarray(path.pose(t), dtype=float).tolist()
    return (*r0, *r1, *r2)


@dataclass(frozen=True, eq=False)
class LinePath:
    """Straight line from ``T_start`` to ``T_goal`` at constant linear and angular velocity.

    ``duration = max(distance / linear_speed, angle / angular_speed, MIN_DURATION)``;
    both speeds are upper bounds, reached by whichever part takes longer.
    """

    T_start: NDArray[np.float64]
    T_goal: NDArray[np.float64]
    linear_speed: float
    angular_speed: float
    duration: float = field(init=False)
    distance: float = field(init=False)
    angle: float = field(init=False)
    _twist: NDArray[np.float64] = field(init=False, repr=False)
    _floats: tuple[tuple[float, ...], ...] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        T0 = _frozen(check_transform(self.T_start, "T_start").copy())
        T1 = _frozen(check_transform(self.T_goal, "T_goal").copy())
        v = _positive(self.linear_speed, "linear_speed")
        w = _positive(self.angular_speed, "angular_speed")
        dp = T1[:3, 3] - T0[:3, 3]
        rot = so3_log(T1[:3, :3] @ T0[:3, :3].T)  # world-frame rotation vector
        distance = math.sqrt(float(dp @ dp))
        angle = math.sqrt(float(rot @ rot))
        duration = max(distance / v, angle / w, MIN_DURATION)
        set_ = object.__setattr__
        for name, value in (
            ("T_start", T0), ("T_goal", T1), ("linear_speed", v), ("angular_speed", w),
            ("duration", duration), ("distance", distance), ("angle", angle),
            ("_twist", _frozen(np.concatenate((dp, rot)) / duration)),
            ("_floats", (tuple(T0[:3, :3].ravel().tolist()), tuple(T0[:3, 3].tolist()),
                         tuple(dp.tolist()), tuple(rot.tolist()))),
        ):
            set_(self, name, value)
        logger.debug("LinePath %.4f m, %.4f rad, %.3f s", distance, angle, duration)

    def pose(self, t: float) -> NDArray[np.float64]:
        """``T_world_frame`` at time ``t`` (clamped to the path)."""
        return _matrix(self.pose_entries(t))

    def pose_entries(self, t: float) -> tuple[float, ...]:
        """The top three rows of :meth:`pose` as 12 floats (row-major), for control loops."""
        s = t / self.duration
        s = 0.0 if s < 0.0 else (1.0 if s > 1.0 else s)
        r, (px, py, pz), (dx, dy, dz), (wx, wy, wz) = self._floats
        return _rotated_entries(
            exp_entries(s * wx, s * wy, s * wz), r, px + s * dx, py + s * dy, pz + s * dz
        )

    def twist(self, t: float) -> NDArray[np.float64]:
        """The constant twist on ``[0, duration)``, zero elsewhere (read-only array)."""
        return self._twist if 0.0 <= t < self.duration else _ZERO_TWIST


@dataclass(frozen=True, eq=False)
class ScrewPath:
    """Rotate the frame about a world axis by ``angle`` while advancing along it.

    The axis passes through ``axis_point`` with direction ``axis_dir`` (normalised).
    The frame turns by ``angle`` rad (the sign gives the direction, right-hand rule
    about ``axis_dir``) at ``angular_speed`` and translates along ``axis_dir`` by
    ``pitch * angle / (2π)`` (``pitch`` in metres per revolution; a positive pitch
    and a positive angle advance along ``axis_dir``, a right-hand thread).
    """

    T_start: NDArray[np.float64]
    axis_point: NDArray[np.float64]
    axis_dir: NDArray[np.float64]
    angle: float
    pitch: float
    angular_speed: float
    duration: float = field(init=False)
    _omega: float = field(init=False, repr=False)
    _last: list[object] = field(init=False, repr=False, default_factory=list)
    _floats: tuple[tuple[float, ...], ...] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        T0 = _frozen(check_transform(self.T_start, "T_start").copy())
        c = _frozen(check_vector3(self.axis_point, "axis_point").copy())
        a = check_vector3(self.axis_dir, "axis_dir")
        norm = math.sqrt(float(a @ a))
        if norm < 1e-12:
            raise MotionInputError(f"axis_dir: expected a non-zero direction, got {a.tolist()}")
        a = _frozen(a / norm)
        angle = float(self.angle)
        pitch = float(self.pitch)
        if not (math.isfinite(angle) and math.isfinite(pitch)):
            raise MotionInputError(f"angle, pitch: expected finite numbers, got {angle!r}, {pitch!r}")
        speed = _positive(self.angular_speed, "angular_speed")
        duration = max(abs(angle) / speed, MIN_DURATION)
        omega = angle / duration
        set_ = object.__setattr__
        for name, value in (
            ("T_start", T0), ("axis_point", c), ("axis_dir", a), ("angle", angle),
            ("pitch", pitch), ("angular_speed", speed), ("duration", duration),
            ("_omega", omega),
            ("_floats", (tuple(T0[:3, :3].ravel().tolist()), tuple((T0[:3, 3] - c).tolist()),
                         tuple(c.tolist()), tuple(a.tolist()))),
        ):
            set_(self, name, value)

    @property
    def advance(self) -> float:
        """Total signed translation along ``axis_dir`` (m): ``pitch * angle / (2π)``."""
        return self.pitch * self.angle / (2.0 * math.pi)

    def _at(self, t: float) -> tuple[tuple[float, ...], float, float, float]:
        """Rotation entries ``Rot(θ(t))`` and the frame origin ``p(t)`` as floats."""
        last = self._last
        if last and last[0] == t:  # pose(t) and twist(t) are asked for the same t
            return last[1]  # type: ignore[return-value]
        s = t / self.duration
        s = 0.0 if s < 0.0 else (1.0 if s > 1.0 else s)
        theta = s * self.angle
        _, (rx, ry, rz), (cx, cy, cz), (ax, ay, az) = self._floats
        e = exp_entries(theta * ax, theta * ay, theta * az)
        d = self.pitch * theta / (2.0 * math.pi)
        out = (
            e,
            e[0] * rx + e[1] * ry + e[2] * rz + cx + d * ax,
            e[3] * rx + e[4] * ry + e[5] * rz + cy + d * ay,
            e[6] * rx + e[7] * ry + e[8] * rz + cz + d * az,
        )
        last[:] = (t, out)
        return out

    def pose(self, t: float) -> NDArray[np.float64]:
        """``T_world_frame`` at time ``t`` (clamped): ``Screw(θ(t)) @ T_start``."""
        return _matrix(self.pose_entries(t))

    def pose_entries(self, t: float) -> tuple[float, ...]:
        """The top three rows of :meth:`pose` as 12 floats (row-major), for control loops."""
        e, px, py, pz = self._at(t)
        return _rotated_entries(e, self._floats[0], px, py, pz)

    def twist(self, t: float) -> NDArray[np.float64]:
        """``[ω × (p(t) − c) + ḋ a, ω]`` on ``[0, duration)``, zero elsewhere."""
        if not 0.0 <= t < self.duration:
            return _ZERO_TWIST
        _, px, py, pz = self._at(t)
        _, _, (cx, cy, cz), (ax, ay, az) = self._floats
        px, py, pz = px - cx, py - cy, pz - cz
        w = self._omega
        wx, wy, wz = w * ax, w * ay, w * az
        d = self.pitch * w / (2.0 * math.pi)
        return np.array(
            (wy * pz - wz * py + d * ax, wz * px - wx * pz + d * ay, wx * py - wy * px + d * az,
             wx, wy, wz)
        )


@dataclass(frozen=True, eq=False)
class RetimedPath:
    """``base`` on a new timing: ``pose(t) = base.pose(φ(t))``, ``twist(t) = φ'(t) base.twist(φ(t))``.

    ``φ`` is piecewise linear through the knots ``(times[k], phases[k])``: ``times``
    strictly increasing from 0, ``phases`` non-decreasing from 0 to ``base.duration``.
    A segment with equal phases is a pause (the pose held, zero twist). The
    geometry is exactly ``base``'s; only the speed along it changes.
    """

    base: CartesianPath
    times: tuple[float, ...]
    phases: tuple[float, ...]
    duration: float = field(init=False)
    _rates: tuple[float, ...] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        times = tuple(float(t) for t in self.times)
        phases = tuple(float(s) for s in self.phases)
        end = float(self.base.duration)
        if len(times) < 2 or len(times) != len(phases):
            raise MotionInputError(
                f"RetimedPath: expected at least two knots and as many times as phases, "
                f"got {len(times)} times and {len(phases)} phases"
            )
        steps = [b - a for a, b in zip(times, times[1:])]
        rises = [b - a for a, b in zip(phases, phases[1:])]
        if times[0] != 0.0 or not all(math.isfinite(d) and d > 0.0 for d in steps):
            raise MotionInputError(f"RetimedPath.times: expected increasing times from 0, got {times}")
        if (
            phases[0] != 0.0
            or not all(math.isfinite(r) and r >= 0.0 for r in rises)
            or abs(phases[-1] - end) > 1e-9 * max(1.0, end)
        ):
            raise MotionInputError(
                f"RetimedPath.phases: expected non-decreasing phases from 0 to the base "
                f"path's duration {end:.6g}, got {phases}"
            )
        set_ = object.__setattr__
        set_(self, "times", times)
        set_(self, "phases", phases[:-1] + (end,))
        set_(self, "duration", times[-1])
        set_(self, "_rates", tuple(r / d for r, d in zip(rises, steps)))

    def _segment(self, t: float) -> int:
        k = bisect.bisect_right(self.times, t) - 1
        return 0 if k < 0 else (len(self._rates) - 1 if k >= len(self._rates) else k)

    def phase(self, t: float) -> float:
        """``φ(t)``, the base path's time at ``t`` (clamped to the path)."""
        if t <= 0.0:
            return 0.0
        if t >= self.duration:
            return self.phases[-1]
        k = self._segment(t)
        return min(self.phases[k] + self._rates[k] * (t - self.times[k]), self.phases[-1])

    def pose(self, t: float) -> NDArray[np.float64]:
        """``T_world_frame`` at time ``t``: the base path's pose at ``φ(t)``."""
        return self.base.pose(self.phase(t))

    def pose_entries(self, t: float) -> tuple[float, ...]:
        """The top three rows of :meth:`pose` as 12 floats (row-major), for control loops."""
        return pose_entries(self.base, self.phase(t))

    def twist(self, t: float) -> NDArray[np.float64]:
        """``φ'(t) · base.twist(φ(t))`` on ``[0, duration)``, zero elsewhere and in pauses."""
        if not 0.0 <= t < self.duration:
            return _ZERO_TWIST
        rate = self._rates[self._segment(t)]
        if rate == 0.0:
            return _ZERO_TWIST
        return np.asarray(self.base.twist(self.phase(t)), dtype=float) * rate
