"""The rest-to-rest time law: on the segments, within the limits, at rest at every waypoint."""

from __future__ import annotations

import numpy as np
import pytest

from tooluse.transit import time_parametrize

VMAX = np.array([0.5, 1.0, 2.0])
AMAX = np.array([1.0, 2.0, 4.0])


def sampled(path, dt=1e-3):
    ts = np.linspace(0.0, path.duration, int(path.duration / dt) + 2)
    q = np.array([path.sample(t)[0] for t in ts])
    qd = np.array([path.sample(t)[1] for t in ts])
    return ts, q, qd


@pytest.mark.parametrize("scale", [1.0, 0.02])  # long segments (trapezoids) and short ones (triangles)
def test_limits_hold_and_velocity_is_the_derivative(scale: float) -> None:  # noqa: D103
    w = scale * np.array([[0, 0, 0], [1.0, -0.5, 2.0], [1.5, 1.0, 2.0], [0.0, 0.0, 0.0]])
    path = time_parametrize(w, VMAX, AMAX, fraction=0.9)
    ts, q, qd = sampled(path)
    assert np.all(np.abs(qd) <= 0.9 * VMAX + 1e-9)
    acc = np.diff(qd, axis=0) / np.diff(ts)[:, None]
    assert np.all(np.abs(acc) <= 0.9 * AMAX * (1 + 1e-6) + 1e-6)
    fd = np.diff(q, axis=0) / np.diff(ts)[:, None]
    mid = 0.5 * (qd[1:] + qd[:-1])
    # the mean speed over a step and the mean of its end speeds differ by at most a·dt/4
    assert np.all(np.abs(fd - mid) <= 0.9 * AMAX * np.diff(ts)[:, None] / 4 + 1e-9)
    for k, t in enumerate(path.starts):  # at rest, exactly on each waypoint
        qk, vk = path.sample(float(t))
        assert np.allclose(qk, path.waypoints[k], atol=1e-12) and np.allclose(vk, 0.0, atol=1e-9)


def test_stays_on_the_straight_segments() -> None:
    w = np.array([[0, 0, 0], [1.0, -0.5, 2.0], [1.5, 1.0, 2.0]])
    path = time_parametrize(w, VMAX, AMAX)
    for t in np.linspace(0, path.duration, 200):
        q, _ = path.sample(float(t))
        k = min(int(np.searchsorted(path.starts, t, side="right")) - 1, len(w) - 2)
        d = w[k + 1] - w[k]
        s = float(np.dot(q - w[k], d) / np.dot(d, d))
        assert np.allclose(q, w[k] + s * d, atol=1e-12) and -1e-12 <= s <= 1 + 1e-12


def test_the_limiting_joint_reaches_its_limit_on_a_long_segment() -> None:
    path = time_parametrize(np.array([[0.0, 0, 0], [10.0, 0, 0]]), VMAX, AMAX, fraction=1.0)
    _, _, qd = sampled(path)
    assert np.max(np.abs(qd[:, 0])) == pytest.approx(0.5, rel=1e-9)
    assert path.duration == pytest.approx(10.0 / 0.5 + 0.5 / 1.0)  # cruise + one ramp


def test_repeated_waypoints_are_dropped_and_bad_limits_refused() -> None:
    path = time_parametrize(np.array([[0.0, 0, 0], [0.0, 0, 0], [1.0, 0, 0]]), VMAX, AMAX)
    assert len(path.waypoints) == 2 and len(path.starts) == 2
    with pytest.raises(ValueError, match="velocity limits must be 3 positive"):
        time_parametrize(np.zeros((2, 3)), [1.0, 0.0, 1.0], AMAX)
    with pytest.raises(ValueError, match="fraction must be in"):
        time_parametrize(np.zeros((2, 3)), VMAX, AMAX, fraction=1.5)
