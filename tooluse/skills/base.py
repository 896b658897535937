"""What every skill shares: the world it acts on, the context it runs in, the outcome it returns.

A skill sees the simulator only through :class:`SkillWorld`, the few queries and
events it needs (:class:`tooluse.sim.SimWorld` implements it), so a skill can be
written and tested against any world that offers them.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from tooluse.motion import KinematicModel, MotionResult, ResolvedRateParams
from tooluse.outputs import TransitRecord
from tooluse.scene import Scene
from tooluse.sim import Contact
from tooluse.snapshot import Snapshot

__all__ = ["SkillArm", "SkillWorld", "SkillContext", "MotionStats", "TransitRecord"]

Pairs = Iterable[tuple[str, str]]


class SkillArm(KinematicModel, Protocol):
    """The arm as the skills drive it: the motion layer's model plus its measured joints."""

    def positions(self) -> np.ndarray:
        """The current joint positions."""
        ...


class SkillWorld(Protocol):
    """What a skill needs of the simulated world: queries, one control step, and events."""

    @property
    def arm(self) -> SkillArm: ...

    @property
    def held(self) -> str | None: ...

    def T_world(self, name: str) -> np.ndarray: ...

    def snapshot(self) -> Snapshot: ...

    def step(self, qdot: np.ndarray, dt: float, allowed: frozenset[frozenset[str]] = ...) -> np.ndarray: ...

    def expand_allowed(self, pairs: Pairs) -> frozenset[frozenset[str]]: ...

    def collisions_now(self, allowed: Iterable[frozenset[str]] = ...) -> list[Contact]: ...

    def kinematic_copy(self) -> SkillArm:
        """The arm's kinematic copy at its joints, for goal selection and dry runs."""
        ...

    def path_collision(self, qs: Iterable[np.ndarray], allowed: Iterable[frozenset[str]] = ...,
                       padding: float = ..., unpadded: frozenset[frozenset[str]] = ...) -> Contact | None: ...

    def grasp(self, name: str) -> np.ndarray: ...

    def release(self) -> str: ...

    def couple(self, tool: str, screw: str) -> None: ...

    def uncouple(self, tool: str, screw: str) -> None: ...

    def catching_hole(self, screw: str) -> str | None: ...

    def seat_screw(self, screw: str, hole: str) -> None: ...


@dataclass
class MotionStats:
    """Accumulated over the motions of one skill."""

    iterations: int = 0
    sim_time_s: float = 0.0
    position_error_m: float = 0.0
    orientation_error_rad: float = 0.0
    max_path_deviation_m: float = 0.0
    ratchet_strokes: int = 0
    transits: list[TransitRecord] = field(default_factory=list)

    def add(self, result: MotionResult) -> None:
        self.iterations += int(result.steps)
        self.sim_time_s += float(result.sim_time_s)
        self.position_error_m = float(result.position_error_m)
        self.orientation_error_rad = float(result.orientation_error_rad)
        self.max_path_deviation_m = max(self.max_path_deviation_m, float(result.max_path_deviation_m))


@dataclass
class SkillContext:
    """The world a skill acts on, the control parameters, and a per-step hook."""

    world: SkillWorld
    scene: Scene
    params: ResolvedRateParams
    on_step: Callable[[], None] = lambda: None
    stats: MotionStats = field(default_factory=MotionStats)

    @property
    def arm(self) -> SkillArm:
        return self.world.arm

    def snapshot(self) -> Snapshot:
        return self.world.snapshot()

    def q(self) -> np.ndarray:
        return self.world.arm.positions()
