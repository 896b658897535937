"""Shared fixtures for the motion tests: the numpy LWA-4D and a step recorder."""

from __future__ import annotations

import numpy as np
import pytest

from tests.motion.toy_arm import Q_READY, ToyArm


class StepRecorder:
    """An ``on_step`` that integrates ``q += qdot·dt`` and records every step."""

    def __init__(self, q0: np.ndarray) -> None:
        self.q = np.array(q0, dtype=float)
        self.qs = [self.q.copy()]
        self.qdots: list[np.ndarray] = []

    def __call__(self, qdot: np.ndarray, dt: float) -> np.ndarray:
        self.qdots.append(np.array(qdot))
        self.q = self.q + qdot * dt
        self.qs.append(self.q.copy())
        return self.q


@pytest.fixture
def arm() -> ToyArm:
    return ToyArm()


@pytest.fixture
def q_ready() -> np.ndarray:
    return Q_READY.copy()
