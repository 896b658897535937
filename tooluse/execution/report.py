"""``report.json``: what a run did, built up as the run goes, written atomically, also when it fails.

:class:`RunReport` is the executor's mutable builder; its fields, and what each means, are
those of the frozen :class:`tooluse.outputs.Report` (the one description of the format,
``docs/outputs.md``; ``tests/test_outputs.py`` checks that a real run writes exactly those).
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tooluse.files import write_atomically
from tooluse.geometry import quaternion_wxyz_from_matrix
from tooluse.machine_info import machine, package_versions
from tooluse.outputs import TransitRecord

if TYPE_CHECKING:
    from tooluse.sim import SimWorld
    from tooluse.skills import MotionStats

__all__ = ["StepReport", "Metrics", "RunReport", "object_poses", "versions"]


@dataclass
class StepReport:
    action: str
    ok: bool = False
    sim_time_s: float = 0.0
    wall_time_s: float = 0.0
    position_error_m: float = 0.0
    orientation_error_rad: float = 0.0
    iterations: int = 0
    ratchet_strokes: int = 0
    max_path_deviation_m: float = 0.0
    error: str | None = None
    facts_missing: list[str] = field(default_factory=list)
    facts_unexpected: list[str] = field(default_factory=list)
    transits: list[TransitRecord] = field(default_factory=list)

    def fill(self, outcome: MotionStats, sim_time_s: float, wall_time_s: float) -> None:
        """Copy a skill's MotionStats and the step's timings."""
        self.sim_time_s, self.wall_time_s = sim_time_s, wall_time_s
        self.position_error_m = outcome.position_error_m
        self.orientation_error_rad = outcome.orientation_error_rad
        self.iterations = outcome.iterations
        self.ratchet_strokes = outcome.ratchet_strokes
        self.max_path_deviation_m = outcome.max_path_deviation_m
        self.transits = list(outcome.transits)


@dataclass
class Metrics:
    ratchet_strokes: int = 0
    joint_limit_violations: int = 0
    collisions: int = 0
    max_path_deviation_m: float = 0.0
    screw_depth_m: dict[str, float | None] = field(default_factory=dict)
    screw_axis_error_deg: dict[str, float | None] = field(default_factory=dict)
    tool_offset_from_place_m: dict[str, float | None] = field(default_factory=dict)
    control_steps: int = 0
    real_time_factor: float = 0.0


def versions() -> dict[str, str]:
    return package_versions(("tooluse", "dartpy", "numpy", "scipy", "networkx"))


@dataclass
class RunReport:
    scene: str
    goal: str
    success: bool = False
    plan: list[str] = field(default_factory=list)
    steps: list[StepReport] = field(default_factory=list)
    initial_facts: list[str] = field(default_factory=list)
    final_facts: list[str] = field(default_factory=list)
    objects: dict[str, dict[str, list[float]]] = field(default_factory=dict)
    metrics: Metrics = field(default_factory=Metrics)
    error: str | None = None
    error_type: str | None = None
    exit_code: int = 0
    planning_time_s: float = 0.0
    sim_time_s: float = 0.0
    wall_time_s: float = 0.0
    replans: list[dict[str, Any]] = field(default_factory=list)
    refinement: dict[str, Any] = field(
        default_factory=lambda: {"rounds": 0, "time_s": 0.0, "ok": False, "actions": []})
    knowledge: list[dict[str, Any]] = field(default_factory=list)
    faults: list[dict[str, Any]] = field(default_factory=list)
    seed: int | None = None
    options: dict[str, Any] = field(default_factory=dict)
    files: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    versions: dict[str, str] = field(default_factory=versions)
    machine: dict[str, Any] = field(default_factory=machine)

    def to_dict(self) -> dict[str, Any]:
        return _clean(asdict(self))

    def write(self, path: str | Path) -> None:
        """Write atomically: a temporary file in the same folder, then rename."""
        data = (json.dumps(self.to_dict(), indent=2, allow_nan=False) + "\n").encode("utf-8")
        write_atomically(path, lambda f: f.write(data))


def _clean(value: Any) -> Any:
    """JSON-safe: NaN/inf become null, numpy scalars become Python numbers."""
    if isinstance(value, dict):
        return {k: _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    if hasattr(value, "item") and not isinstance(value, (str, bytes)):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def object_poses(world: SimWorld) -> dict[str, dict[str, list[float]]]:
    names = [s.name for s in world.scene.screws] + [t.name for t in world.scene.tools]
    names += [b.name for b in world.scene.blocks]
    out = {}
    for n in names:
        T = world.T_world(n)
        out[n] = {
            "position": [float(v) for v in T[:3, 3]],
            "quaternion_wxyz": [float(v) for v in quaternion_wxyz_from_matrix(T[:3, :3])],
        }
    return out
