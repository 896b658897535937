"""line_deviation: distance to the segment and orientation error at the same line point."""

from __future__ import annotations

import numpy as np
import pytest

from tooluse.geometry import make_transform, rotation_about_axis
from tooluse.motion import LinePath, MotionInputError
from tools.line_deviation import line_deviation

T0 = make_transform(p=[0.4, 0.0, 0.3])
T1 = make_transform(rotation_about_axis([0, 0, 1], 1.2), [0.6, 0.3, 0.1])


def test_poses_on_the_line_have_no_deviation_and_their_parameter() -> None:
    path = LinePath(T0, T1, 0.1, 0.5)
    s = np.linspace(0.0, 1.0, 17)
    dev = line_deviation(T0, T1, np.array([path.pose(x * path.duration) for x in s]))
    assert dev.position_m.max() < 1e-9 and dev.orientation_rad.max() < 1e-7
    np.testing.assert_allclose(dev.s, s, atol=1e-9)


def test_an_offset_across_the_segment_is_its_length() -> None:
    T_b = make_transform(p=[0.8, 0.0, 0.3])  # a pure translation along x
    T = make_transform(p=[0.55, 0.004, 0.3])  # 4 mm beside it
    dev = line_deviation(T0, T_b, T[None])
    assert dev.position_m[0] == pytest.approx(0.004, abs=1e-9)
    assert dev.orientation_rad[0] == pytest.approx(0.0, abs=1e-7)
    beyond = make_transform(p=[0.83, 0.0, 0.3])  # past the end: distance to the end point
    assert line_deviation(T0, T_b, beyond[None]).position_m[0] == pytest.approx(0.03, abs=1e-9)


def test_an_orientation_the_line_never_has_counts_as_off_the_line() -> None:
    T_b = make_transform(p=[0.8, 0.0, 0.3])
    T = make_transform(rotation_about_axis([1, 0, 0], 0.02), [0.6, 0.0, 0.3])  # on the segment, turned
    dev = line_deviation(T0, T_b, T[None])
    assert dev.position_m[0] == pytest.approx(0.0, abs=1e-6)
    assert dev.orientation_rad[0] == pytest.approx(0.02, abs=1e-7)


def test_position_and_orientation_are_taken_at_the_same_line_point() -> None:
    # the start position with the goal's orientation: each part alone is on the line,
    # together they are not (a line method must turn while it moves)
    T = T0.copy()
    T[:3, :3] = T1[:3, :3]
    dev = line_deviation(T0, T1, T[None], position_scale=1e-3, rotation_scale=1e-2)
    assert dev.position_m[0] > 0.01 or dev.orientation_rad[0] > 0.1


def test_bad_input_is_refused() -> None:
    with pytest.raises(MotionInputError, match=r"expected finite poses of shape \(N, 4, 4\), got \(4, 4\)"):
        line_deviation(T0, T1, T0)
    with pytest.raises(MotionInputError, match="positive scales"):
        line_deviation(T0, T1, T0[None], position_scale=0.0)
