"""Reference paths: endpoints, durations, twists against finite differences."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tooluse.geometry import make_transform, orientation_error, pose_error, rotation_about_axis, so3_exp, so3_log
from tooluse.motion import CartesianPath, LinePath, MotionInputError, ScrewPath
from tooluse.motion.paths import RetimedPath, pose_entries


def numeric_twist(path: CartesianPath, t: float, h: float = 1e-6) -> np.ndarray:
    Tp, Tm = path.pose(t + h), path.pose(t - h)
    return np.concatenate(
        [(Tp[:3, 3] - Tm[:3, 3]) / (2 * h), so3_log(Tp[:3, :3] @ Tm[:3, :3].T) / (2 * h)]
    )


def sample_line() -> LinePath:
    T0 = make_transform(so3_exp([0.2, -0.1, 0.4]), [0.4, 0.1, 0.5])
    T1 = make_transform(so3_exp([-0.3, 0.5, 0.1]), [0.5, -0.1, 0.3])
    return LinePath(T0, T1, linear_speed=0.1, angular_speed=0.6)


def test_line_endpoints_and_duration() -> None:
    path = sample_line()
    assert isinstance(path, CartesianPath)
    np.testing.assert_allclose(path.pose(0.0), path.T_start, atol=1e-12)
    np.testing.assert_allclose(path.pose(path.duration), path.T_goal, atol=1e-12)
    np.testing.assert_allclose(path.pose(-1.0), path.T_start, atol=1e-12)  # clamped
    np.testing.assert_allclose(path.pose(path.duration + 5), path.T_goal, atol=1e-12)
    dist = np.linalg.norm(path.T_goal[:3, 3] - path.T_start[:3, 3])
    angle = orientation_error(path.T_start, path.T_goal)
    assert path.duration == pytest.approx(max(dist / 0.1, angle / 0.6))
    assert path.distance == pytest.approx(dist) and path.angle == pytest.approx(angle)


def test_line_is_straight_and_geodesic() -> None:
    path = sample_line()
    p0, p1 = path.T_start[:3, 3], path.T_goal[:3, 3]
    for t in np.linspace(0, path.duration, 17):
        T = path.pose(t)
        s = t / path.duration
        np.testing.assert_allclose(T[:3, 3], p0 + s * (p1 - p0), atol=1e-12)
        assert orientation_error(path.T_start, T) == pytest.approx(s * path.angle, abs=1e-9)


def test_line_twist_matches_finite_differences_and_stops() -> None:
    path = sample_line()
    for t in np.linspace(0.01, path.duration - 0.01, 9):
        np.testing.assert_allclose(path.twist(t), numeric_twist(path, t), atol=1e-7)
    np.testing.assert_array_equal(path.twist(path.duration), np.zeros(6))
    np.testing.assert_array_equal(path.twist(path.duration + 1.0), np.zeros(6))
    np.testing.assert_array_equal(path.twist(-0.1), np.zeros(6))
    assert not path.twist(0.0).flags.writeable


def test_zero_length_line_is_well_defined() -> None:
    T = make_transform(p=[0.3, 0, 0.4])
    path = LinePath(T, T, 0.1, 0.6)
    assert 0 < path.duration <= 1e-6
    np.testing.assert_array_equal(path.twist(0.0), np.zeros(6))


def test_line_validation() -> None:
    T = np.eye(4)
    with pytest.raises(MotionInputError, match="linear_speed: expected a positive finite number, got 0"):
        LinePath(T, T, 0, 1)
    with pytest.raises(Exception, match="T_goal"):
        LinePath(T, np.eye(3), 1, 1)


def sample_screw(angle: float = 2.5, pitch: float = 0.01) -> ScrewPath:
    T0 = make_transform(so3_exp([2.8, 0.3, 0.1]), [0.5, 0.1, 0.3])
    return ScrewPath(T0, axis_point=[0.52, 0.09, 0.2], axis_dir=[0.1, 0.0, -2.0], angle=angle,
                     pitch=pitch, angular_speed=0.6)


@pytest.mark.parametrize("angle", [2.5, -1.7, 7.0])
def test_screw_endpoints_and_advance(angle: float) -> None:
    path = sample_screw(angle)
    a = path.axis_dir
    assert np.linalg.norm(a) == pytest.approx(1.0)
    np.testing.assert_allclose(path.pose(0.0), path.T_start, atol=1e-12)
    T_end = path.pose(path.duration)
    assert path.duration == pytest.approx(abs(angle) / 0.6)
    # the end is the start turned about the axis by angle and advanced by pitch * turns
    rot = rotation_about_axis(a, angle)
    c = path.axis_point
    expected_p = rot @ (path.T_start[:3, 3] - c) + c + 0.01 * angle / (2 * math.pi) * a
    np.testing.assert_allclose(T_end[:3, 3], expected_p, atol=1e-12)
    np.testing.assert_allclose(T_end[:3, :3], rot @ path.T_start[:3, :3], atol=1e-12)
    # the rotation is about the axis by the angle (mod 2pi), the advance along it
    e = pose_error(path.T_start, T_end)
    wrapped = math.remainder(angle, 2 * math.pi)
    np.testing.assert_allclose(e[3:], wrapped * a, atol=1e-9)
    assert path.advance == pytest.approx(0.01 * angle / (2 * math.pi))


def test_screw_twist_matches_finite_differences() -> None:
    path = sample_screw(3.0, pitch=0.02)
    for t in np.linspace(0.01, path.duration - 0.01, 9):
        np.testing.assert_allclose(path.twist(t), numeric_twist(path, t), atol=1e-7)
    np.testing.assert_array_equal(path.twist(path.duration), np.zeros(6))


def test_screw_validation() -> None:
    with pytest.raises(MotionInputError, match="axis_dir: expected a non-zero direction"):
        ScrewPath(np.eye(4), [0, 0, 0], [0, 0, 0], 1.0, 0.01, 0.5)
    with pytest.raises(MotionInputError, match="angular_speed"):
        ScrewPath(np.eye(4), [0, 0, 0], [0, 0, 1], 1.0, 0.01, -0.5)


# ----------------------------------------------------------------------------- RetimedPath
def _line() -> LinePath:
    T0 = make_transform(p=[0.4, 0.0, 0.3])
    T1 = make_transform(rotation_about_axis([0, 1, 0], 0.6), [0.5, 0.2, 0.1])
    return LinePath(T0, T1, 0.1, 0.5)


def test_retimed_path_keeps_the_geometry_and_scales_the_twist() -> None:
    base = _line()
    D = base.duration
    # a 1 s pause, half the base speed over the first half, then the base speed
    timed = RetimedPath(base, (0.0, 1.0, 1.0 + D, 1.0 + 1.5 * D), (0.0, 0.0, 0.5 * D, D))
    assert timed.duration == pytest.approx(1.0 + 1.5 * D)
    np.testing.assert_allclose(timed.pose(0.5), base.pose(0.0), atol=1e-15)
    np.testing.assert_allclose(timed.twist(0.5), 0.0)  # paused
    t = 1.0 + 0.4 * D
    assert timed.phase(t) == pytest.approx(0.2 * D)
    np.testing.assert_allclose(timed.pose(t), base.pose(0.2 * D), atol=1e-15)
    np.testing.assert_allclose(timed.twist(t), 0.5 * base.twist(0.2 * D))
    np.testing.assert_allclose(timed.twist(1.0 + 1.2 * D), base.twist(0.7 * D))
    np.testing.assert_allclose(timed.pose(timed.duration + 1.0), base.T_goal, atol=1e-12)
    np.testing.assert_allclose(timed.twist(timed.duration), 0.0)
    # the twist is the derivative of the pose (finite differences)
    h = 1e-6
    for t in (1.0 + 0.3 * D, 1.0 + 1.3 * D):
        e = pose_error(timed.pose(t - h), timed.pose(t + h)) / (2 * h)
        np.testing.assert_allclose(e, timed.twist(t), atol=1e-6)


@pytest.mark.parametrize(
    ("times", "phases", "message"),
    [  # phases in units of the base path's duration
        ((0.0,), (0.0,), "at least two knots"),
        ((0.0, 1.0), (0.0, 0.5, 1.0), "at least two knots and as many times as phases"),
        ((0.5, 1.0), (0.0, 1.0), "increasing times from 0"),
        ((0.0, 1.0, 1.0), (0.0, 0.5, 1.0), "increasing times from 0"),
        ((0.0, 1.0, 2.0), (0.0, 0.8, 1.0 - 0.5), "non-decreasing phases from 0 to the base path's duration"),
        ((0.0, 1.0), (0.0, 0.5), "non-decreasing phases from 0 to the base path's duration"),
    ],
)
def test_retimed_path_refuses_bad_knots(times: tuple[float, ...], phases: tuple[float, ...], message: str) -> None:
    base = _line()
    with pytest.raises(MotionInputError, match=message):
        RetimedPath(base, times, tuple(base.duration * p for p in phases))


class _PoseOnly:
    """A path with pose and twist but no pose_entries (what pose_entries falls back on)."""

    def __init__(self, base: CartesianPath) -> None:
        self.base, self.duration = base, base.duration

    def pose(self, t: float) -> np.ndarray:
        return self.base.pose(t)

    def twist(self, t: float) -> np.ndarray:
        return self.base.twist(t)


def test_pose_entries_are_the_pose_top_rows_exactly() -> None:
    line = sample_line()
    T0 = make_transform(so3_exp([0.1, 0.2, -0.3]), [0.3, 0.0, 0.2])
    screw = ScrewPath(T0, [0.3, 0.05, 0.0], [0.0, 0.2, 1.0], 2.5, 0.004, 1.5)
    timed = RetimedPath(line, (0.0, 0.5, 0.5 + line.duration), (0.0, 0.0, line.duration))
    for path in (line, screw, timed, _PoseOnly(screw)):
        for t in np.linspace(-0.1, path.duration + 0.1, 9):
            entries = pose_entries(path, float(t))
            assert len(entries) == 12 and all(type(x) is float for x in entries)
            assert entries == tuple(path.pose(float(t))[:3].ravel().tolist())  # bit for bit
    assert pose_entries(line, 0.3) != pose_entries(line, 0.4)
