"""Self-motion primitives on the numpy LWA-4D: projection, null steps, tracing."""

from __future__ import annotations

import numpy as np
import pytest

from tests.motion.toy_arm import Q_READY, ToyArm
from tooluse.geometry import make_transform, orientation_error, position_error, rotation_about_axis
from tooluse.motion.line_planning.self_motion import null_direction, null_step, project_to_pose, trace_self_motion


def on_pose(arm: ToyArm, q: np.ndarray, T: np.ndarray) -> bool:
    Tq = arm.forward(q)
    return position_error(Tq, T) <= 5e-5 and orientation_error(Tq, T) <= 5e-4


def test_projection_lands_on_a_nearby_pose_with_a_small_joint_change() -> None:
    arm = ToyArm()
    T = arm.forward(Q_READY)
    T_near = make_transform(rotation_about_axis([0, 0, 1], 0.05) @ T[:3, :3], T[:3, 3] + [0.02, -0.01, 0.01])
    q = project_to_pose(arm, Q_READY, T_near)
    assert q is not None and on_pose(arm, q, T_near)
    assert np.abs(q - Q_READY).max() < 0.2


def test_projection_of_an_out_of_reach_pose_gives_none() -> None:
    arm = ToyArm()
    T = arm.forward(Q_READY)
    T[:3, 3] = [2.0, 0.0, 0.5]  # 2 m away: the arm reaches ~0.73 m from the shoulder
    assert project_to_pose(arm, Q_READY, T) is None


def test_null_direction_is_a_unit_vector_the_jacobian_maps_to_zero() -> None:
    arm = ToyArm()
    n, s_min = null_direction(arm, Q_READY)
    assert np.linalg.norm(n) == pytest.approx(1.0)
    assert np.abs(arm.jacobian(Q_READY) @ n).max() < 1e-12
    assert s_min == pytest.approx(np.linalg.svd(arm.jacobian(Q_READY), compute_uv=False)[-1])


def test_null_step_keeps_the_pose_moves_by_delta_and_keeps_its_direction() -> None:
    arm = ToyArm()
    T = arm.forward(Q_READY)
    q1, n1 = null_step(arm, Q_READY, T, 0.1)  # type: ignore[misc]
    assert on_pose(arm, q1, T)
    assert np.linalg.norm(q1 - Q_READY) == pytest.approx(0.1, rel=0.05)
    q2, n2 = null_step(arm, q1, T, 0.1, direction=n1)  # type: ignore[misc]
    assert float(n2 @ n1) > 0.9  # the same way along the curve, not back
    assert np.linalg.norm(q2 - Q_READY) > 0.18
    back = null_step(arm, q1, T, -0.1, direction=n1)
    assert back is not None and np.abs(back[0] - Q_READY).max() < 0.01
    assert null_step(arm, Q_READY, T, 0.1, min_sigma=10.0) is None  # "too close to a singularity"


def test_trace_stays_on_the_pose_inside_the_ranges_with_signed_arcs() -> None:
    arm = ToyArm()
    T = arm.forward(Q_READY)
    step = 0.15
    qs, arcs = trace_self_motion(arm, Q_READY, T, step, 6.0, arm.lower, arm.upper)
    assert len(qs) == len(arcs) > 10 and arcs[0] == 0.0
    np.testing.assert_array_equal(qs[0], Q_READY)
    assert any(a > 0 for a in arcs) and any(a < 0 for a in arcs)
    assert max(abs(a) for a in arcs) <= 6.0 + 1e-9
    for q in qs:
        assert on_pose(arm, q, T)
        assert np.all(q >= arm.lower) and np.all(q <= arm.upper)
    # consecutive samples along each way are about one step apart (a continuous curve)
    for sign in (1.0, -1.0):
        way = [qs[0]] + [q for q, a in zip(qs, arcs) if a * sign > 0]
        gaps = [np.linalg.norm(b - a) for a, b in zip(way, way[1:])]
        assert max(gaps) < 1.5 * step


def test_trace_stops_at_a_joint_range() -> None:
    arm = ToyArm()
    T = arm.forward(Q_READY)
    lower, upper = arm.lower.copy(), arm.upper.copy()
    lower[2], upper[2] = Q_READY[2] - 0.1, Q_READY[2] + 0.1  # joint 3 may move only ±0.1 rad
    qs, _ = trace_self_motion(arm, Q_READY, T, 0.05, 6.0, lower, upper)
    q3 = np.array(qs)[:, 2]
    assert np.all(q3 >= lower[2]) and np.all(q3 <= upper[2])
    assert len(qs) < 20
