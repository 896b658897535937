"""How a run monitors, recovers and is disturbed (:class:`RunOptions`), and its control parameters."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

from tooluse.execution.faults import Fault
from tooluse.motion import ResolvedRateParams
from tooluse.scene import Scene

__all__ = ["RunOptions", "control_params"]


@dataclass(frozen=True)
class RunOptions:
    """How a run monitors, recovers and is disturbed."""

    max_replans: int = 3
    faults: tuple[Fault, ...] = ()
    seed: int | None = None  # None: the scene's execution.seed
    physics: bool = False
    search: str | None = None  # None: the planner's default configuration (lama-first)
    heuristic: str | None = None
    config: str | None = None  # a planning.CONFIGS name; replaces search and heuristic
    time_limit: float | None = None  # seconds per planner call
    memory_limit: float | None = None  # MiB of peak memory per planner call
    plan_file: str | Path | None = None  # an IPC plan to execute first (replans are planned)
    #: Action schema -> skill, added to (or replacing entries of) the ``SKILLS`` registry.
    skills: Mapping[str, Callable[..., None]] = field(default_factory=lambda: MappingProxyType({}))


def control_params(scene: Scene) -> ResolvedRateParams:
    ex = scene.execution
    return ResolvedRateParams(dt=ex.dt, linear_speed=ex.linear_speed, angular_speed=ex.angular_speed)
