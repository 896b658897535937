"""What every skill shares: the context it runs in and the outcome it returns."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from tooluse.motion import ResolvedRateParams
from tooluse.perception import Snapshot
from tooluse.scene import Scene
from tooluse.sim import SimWorld

__all__ = ["SkillContext", "MotionStats"]


@dataclass
class MotionStats:
    """Accumulated over the motions of one skill."""

    iterations: int = 0
    sim_time_s: float = 0.0
    position_error_m: float = 0.0
    orientation_error_rad: float = 0.0
    max_path_deviation_m: float = 0.0
    ratchet_strokes: int = 0

    def add(self, result) -> None:  # type: ignore[no-untyped-def]
        self.iterations += int(result.steps)
        self.sim_time_s += float(result.sim_time_s)
        self.position_error_m = float(result.position_error_m)
        self.orientation_error_rad = float(result.orientation_error_rad)
        self.max_path_deviation_m = max(self.max_path_deviation_m, float(result.max_path_deviation_m))


@dataclass
class SkillContext:
    """The world a skill acts on, the control parameters, and a per-step hook."""

    world: SimWorld
    scene: Scene
    params: ResolvedRateParams
    on_step: Callable[[], None] = lambda: None
    stats: MotionStats = field(default_factory=MotionStats)

    @property
    def arm(self):  # type: ignore[no-untyped-def]
        return self.world.arm

    def snapshot(self) -> Snapshot:
        return self.world.snapshot()

    def q(self) -> np.ndarray:
        return self.world.arm.positions()
