"""Measure the per-step cost of follow_path's own code (model calls excluded).

Run: ``.venv/bin/python tools/bench_follow.py``. The path is first followed
with the toy arm while recording every forward/jacobian result; it is then
replayed against a model that returns the recorded arrays (a list lookup), so
the replay time is the loop's own cost.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests.motion.toy_arm import Q_READY, ToyArm  # noqa: E402
from tooluse.geometry import rotation_about_axis  # noqa: E402
from tooluse.motion import LinePath, ResolvedRateParams, ScrewPath, follow_path  # noqa: E402
from tooluse import machine_info  # noqa: E402


class Recorder:
    def __init__(self, arm: ToyArm) -> None:
        self.arm, self.T, self.J = arm, [], []
        for name in ("n_dofs", "joint_names", "lower", "upper", "velocity_limits", "frame_name"):
            setattr(self, name, getattr(arm, name))

    def forward(self, q):  # noqa: ANN001, ANN201
        self.T.append(self.arm.forward(q))
        return self.T[-1]

    def jacobian(self, q):  # noqa: ANN001, ANN201
        self.J.append(self.arm.jacobian(q))
        return self.J[-1]


class Replay:
    def __init__(self, rec: Recorder) -> None:
        for name in ("n_dofs", "joint_names", "lower", "upper", "velocity_limits", "frame_name"):
            setattr(self, name, getattr(rec, name))
        self.T, self.J = rec.T, rec.J
        self.reset()

    def reset(self) -> None:
        self.T_iter, self.J_iter = iter(self.T), iter(self.J)

    def forward(self, q):  # noqa: ANN001, ANN201
        return next(self.T_iter)

    def jacobian(self, q):  # noqa: ANN001, ANN201
        return next(self.J_iter)


def bench(path, params: ResolvedRateParams, label: str, repeats: int = 20) -> None:  # noqa: ANN001
    arm = ToyArm()
    rec = Recorder(arm)
    t0 = time.perf_counter()
    result = follow_path(rec, Q_READY, path, params)
    full = (time.perf_counter() - t0) / result.steps
    replay = Replay(rec)
    best = float("inf")
    for _ in range(repeats):
        replay.reset()
        t0 = time.perf_counter()
        r2 = follow_path(replay, Q_READY, path, params)
        best = min(best, (time.perf_counter() - t0) / r2.steps)
    assert r2.steps == result.steps
    print(
        f"{label}: {result.steps} steps, with toy arm {full * 1e6:.1f} us/step, "
        f"own code {best * 1e6:.1f} us/step (best of {repeats})"
    )


def main() -> None:
    print(machine_info.summary())
    params = ResolvedRateParams()
    arm = ToyArm()
    T0 = arm.forward(Q_READY)
    Tg = T0.copy()
    Tg[:3, 3] += [0.05, -0.08, 0.06]
    Tg[:3, :3] = rotation_about_axis([0, 1, 0], 0.3) @ Tg[:3, :3]
    bench(LinePath(T0, Tg, params.linear_speed, params.angular_speed), params, "LinePath")
    screw = ScrewPath(T0, T0[:3, 3], T0[:3, 2], 2.0, 0.01, params.angular_speed)
    bench(screw, params, "ScrewPath")
    np.set_printoptions(precision=3)


if __name__ == "__main__":
    main()
