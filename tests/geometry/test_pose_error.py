"""Pose errors: the definition in DEVELOPERS.md and its consistency."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tooluse.geometry import (
    GeometryError,
    axis_angle_between,
    make_transform,
    orientation_error,
    pose_error,
    position_error,
    rotation_about_axis,
    so3_exp,
)
from tooluse.geometry.pose_error import GeometryError as ReExported


def random_pairs(n: int, seed: int = 17) -> list[tuple[np.ndarray, np.ndarray]]:
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        a = make_transform(so3_exp(rng.normal(size=3)), rng.normal(size=3))
        b = make_transform(so3_exp(rng.normal(size=3)), rng.normal(size=3))
        out.append((a, b))
    return out


def test_pose_error_definition() -> None:
    for cur, goal in random_pairs(200):
        e = pose_error(cur, goal)
        assert e.shape == (6,)
        np.testing.assert_allclose(e[:3], goal[:3, 3] - cur[:3, 3], atol=1e-14)
        # exp of the error applied to cur gives goal (world frame, left multiplication)
        np.testing.assert_allclose(so3_exp(e[3:]) @ cur[:3, :3], goal[:3, :3], atol=1e-10)
        assert np.linalg.norm(e[3:]) <= math.pi + 1e-12


def test_pose_error_is_zero_at_goal_and_world_framed() -> None:
    T = make_transform(so3_exp([0.3, 0.2, -1.0]), [0.5, 0.1, 0.2])
    np.testing.assert_allclose(pose_error(T, T), np.zeros(6), atol=1e-14)
    goal = T.copy()
    goal[:3, :3] = rotation_about_axis([0, 0, 1], 0.1) @ T[:3, :3]  # 0.1 rad about world z
    np.testing.assert_allclose(pose_error(T, goal), [0, 0, 0, 0, 0, 0.1], atol=1e-12)


def test_pose_error_drives_toward_goal() -> None:
    # V = K e integrated for a short time reduces both error norms
    for cur, goal in random_pairs(50, seed=3):
        e = pose_error(cur, goal)
        step = make_transform(so3_exp(0.1 * e[3:]) @ cur[:3, :3], cur[:3, 3] + 0.1 * e[:3])
        e2 = pose_error(step, goal)
        assert np.linalg.norm(e2[:3]) < np.linalg.norm(e[:3])
        assert np.linalg.norm(e2[3:]) < np.linalg.norm(e[3:]) + 1e-12


def test_position_and_orientation_error() -> None:
    for a, b in random_pairs(50, seed=9):
        assert position_error(a, b) == pytest.approx(np.linalg.norm(a[:3, 3] - b[:3, 3]))
        rel = a[:3, :3].T @ b[:3, :3]
        angle = math.acos(np.clip((np.trace(rel) - 1) / 2, -1, 1))
        assert orientation_error(a, b) == pytest.approx(angle, abs=1e-7)
        assert orientation_error(a, b) == pytest.approx(np.linalg.norm(pose_error(a, b)[3:]))


def test_axis_angle_between() -> None:
    assert axis_angle_between([1, 0, 0], [0, 1, 0]) == pytest.approx(math.pi / 2)
    assert axis_angle_between([1, 0, 0], [2, 0, 0]) == pytest.approx(0.0)
    assert axis_angle_between([0, 0, 1], [0, 0, -3]) == pytest.approx(math.pi)
    tiny = 1e-9
    assert axis_angle_between([1, 0, 0], [1, tiny, 0]) == pytest.approx(tiny, rel=1e-6)
    with pytest.raises(GeometryError, match="non-zero finite directions"):
        axis_angle_between([0, 0, 0], [1, 0, 0])
    with pytest.raises(GeometryError, match=r"shape \(3,\)"):
        axis_angle_between([1, 0], [1, 0, 0])


def test_geometry_error_reexported_from_pose_error_module() -> None:
    assert ReExported is GeometryError
