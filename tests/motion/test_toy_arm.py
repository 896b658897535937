"""The numpy LWA-4D used by the motion tests: geometry and Jacobian."""

from __future__ import annotations

import numpy as np

from tests.motion.toy_arm import ToyArm
from tooluse.geometry import check_transform, make_transform, so3_log
from tooluse.motion import KinematicModel


def numeric_jacobian(arm: ToyArm, q: np.ndarray, h: float = 1e-6) -> np.ndarray:
    """Central differences: positions for the linear rows, so3_log(R+ R-ᵀ)/(2h) for the angular."""
    J = np.empty((6, arm.n_dofs))
    for i in range(arm.n_dofs):
        dq = np.zeros(arm.n_dofs)
        dq[i] = h
        Tp, Tm = arm.forward(q + dq), arm.forward(q - dq)
        J[:3, i] = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
        J[3:, i] = so3_log(Tp[:3, :3] @ Tm[:3, :3].T) / (2 * h)
    return J


def test_implements_protocol(arm: ToyArm) -> None:
    assert isinstance(arm, KinematicModel)
    assert arm.n_dofs == 7 and len(arm.joint_names) == 7


def test_zero_configuration_points_straight_up(arm: ToyArm) -> None:
    T = arm.forward(np.zeros(7))
    check_transform(T)
    np.testing.assert_allclose(T[:3, 3], [0, 0, 0.9734], atol=1e-12)
    np.testing.assert_allclose(T[:3, :3], np.eye(3), atol=1e-12)


def test_jacobian_matches_central_differences() -> None:
    rng = np.random.default_rng(42)
    tool = make_transform(p=[0.02, -0.01, 0.15])  # a held tool moves the controlled frame
    for model in (ToyArm(), ToyArm(T_flange_frame=tool, T_world_base=make_transform(p=[0.1, 0.2, 0.3]))):
        for _ in range(20):
            q = rng.uniform(model.lower, model.upper)
            J = model.jacobian(q)
            assert J.shape == (6, 7)
            np.testing.assert_allclose(J, numeric_jacobian(model, q), atol=1e-7)


def test_jacobian_cache_does_not_leak_between_configurations(arm: ToyArm) -> None:
    q1, q2 = np.full(7, 0.1), np.full(7, -0.3)
    J1 = arm.jacobian(q1)
    T2 = arm.forward(q2)
    J1[:] = 0.0  # callers may mutate what they got
    assert not np.allclose(arm.jacobian(q1), 0.0)
    assert not np.allclose(arm.forward(q1), T2)
