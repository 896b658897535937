"""The geometry kernels: the float forms agree with the public functions they serve."""

from __future__ import annotations

import numpy as np
import pytest

from tooluse.geometry import make_transform, pose_error, so3_exp, so3_log
from tooluse.geometry._kernels import exp_entries, log_entries, pose_error_floats, pose_error_to_entries


def test_exp_and_log_entries_are_so3_exp_and_log() -> None:
    rng = np.random.default_rng(3)
    for w in [*rng.normal(size=(20, 3)), np.array([1e-8, 0.0, 0.0]), np.array([np.pi - 1e-9, 0.0, 0.0])]:
        R = so3_exp(w)
        assert exp_entries(*w.tolist()) == tuple(R.ravel().tolist())
        assert log_entries(*R.ravel().tolist()) == tuple(so3_log(R).tolist())


def test_pose_error_floats_is_pose_error() -> None:
    rng = np.random.default_rng(5)
    T_cur = make_transform(so3_exp(rng.normal(size=3)), rng.normal(size=3))
    T_goal = make_transform(so3_exp(rng.normal(size=3)), rng.normal(size=3))
    assert pose_error_floats(T_cur, T_goal) == tuple(pose_error(T_cur, T_goal).tolist())


def test_pose_error_to_entries_is_pose_error() -> None:
    rng = np.random.default_rng(7)
    for _ in range(20):
        T_cur = make_transform(so3_exp(rng.normal(size=3)), rng.normal(size=3))
        T_goal = make_transform(so3_exp(rng.normal(size=3)), rng.normal(size=3))
        entries = tuple(T_goal[:3].ravel().tolist())
        assert pose_error_to_entries(T_cur, entries) == tuple(pose_error(T_cur, T_goal).tolist())
    assert pose_error_to_entries(T_cur, tuple(T_cur[:3].ravel().tolist())) == pytest.approx((0.0,) * 6, abs=1e-12)
