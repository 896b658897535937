"""JointReference: piecewise-linear joint positions, their slopes, the null-space input."""

from __future__ import annotations

import numpy as np
import pytest

from tooluse.motion import MotionInputError
from tooluse.motion.line_planning.joint_reference import JointReference

QS = np.array([[0.0, 1.0], [1.0, 1.0], [1.0, -1.0]])


def test_interpolates_between_knots_with_their_slopes_and_holds_outside() -> None:
    ref = JointReference((0.0, 2.0, 3.0), QS, gain=4.0)
    q, v = ref.at(1.0)
    np.testing.assert_allclose(q, [0.5, 1.0])
    np.testing.assert_allclose(v, [0.5, 0.0])
    q, v = ref.at(2.5)
    np.testing.assert_allclose(q, [1.0, 0.0])
    np.testing.assert_allclose(v, [0.0, -2.0])
    for t, q_end in ((-1.0, QS[0]), (3.0, QS[2]), (9.0, QS[2])):
        q, v = ref.at(t)
        np.testing.assert_allclose(q, q_end)
        np.testing.assert_allclose(v, 0.0)
    # h = q̇_ref + gain (q_ref − q)
    np.testing.assert_allclose(ref.posture(1.0, [0.0, 0.0]), [0.5 + 4.0 * 0.5, 4.0])
    assert ref.n_dofs == 2


def test_the_knots_are_copied_and_read_only() -> None:
    qs = QS.copy()
    ref = JointReference((0.0, 1.0, 2.0), qs)
    qs[0, 0] = 99.0
    assert ref.qs[0, 0] == 0.0
    with pytest.raises(ValueError):
        ref.qs[0, 0] = 1.0


@pytest.mark.parametrize(
    ("times", "qs", "gain", "message"),
    [
        ((0.0, 1.0), QS, 1.0, r"one joint vector per time, got 2 times and qs of shape \(3, 2\)"),
        ((0.0, 1.0, 1.0), QS, 1.0, "strictly increasing times"),
        ((0.0, 1.0, 2.0), QS * np.nan, 1.0, "finite joints"),
        ((0.0, 1.0, 2.0), QS, -1.0, "gain: expected a non-negative number, got -1.0"),
    ],
)
def test_invalid_references_are_refused(times: tuple[float, ...], qs: np.ndarray, gain: float, message: str) -> None:
    with pytest.raises(MotionInputError, match=message):
        JointReference(times, qs, gain)
