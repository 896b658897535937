"""Sample *i* of a spec with seed *S*: drawn from ``(S, i)`` alone, never from a running stream.

Two generators per sample, both seeded only by the batch seed and the index:

- ``numpy.random.default_rng([S, i])`` draws the fault (kind, action, target, size,
  in the order of :func:`draw_fault`);
- ``numpy.random.default_rng([S, i, 1])`` draws the scene: case (grid), goal, arm,
  physics, then each ``[[pose]]`` and ``[[screw]]`` in file order, then the run seed;
- ``numpy.random.default_rng([S, i, 2])`` is the scene generator's.

So sample *i* is the same whatever ``--runs`` is, in whatever order or on whichever
node it runs, and ``tooluse batch SPEC --only i`` reruns it alone.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from tooluse.batch.generators import GENERATORS
from tooluse.batch.spec import BatchSpec, FaultDistribution, Range
from tooluse.execution.faults import Fault
from tooluse.scene import Pose, Scene, load_scene

__all__ = ["Sample", "draw_sample", "draw_samples", "build_scene", "draw_fault", "nominal_plan_length"]

FAULT_STREAM, SCENE_STREAM, GENERATOR_STREAM = (), (1,), (2,)


@dataclass(frozen=True)
class Sample:
    """Everything a worker needs to build and run sample ``index`` (picklable, small)."""

    index: int
    batch_seed: int
    scene: str  # scene file
    goal: str | None  # None: the scene's goal
    arm: str | None  # scene file whose [robot] replaces the scene's
    physics: bool
    max_replans: int
    run_seed: int
    edits: tuple[tuple[str, str, float], ...] = ()  # (object, "dx" | "dy" | "yaw" | "pitch" | "length", value)
    generator: tuple[str, tuple[tuple[str, Any], ...]] | None = None
    fault: Fault | None = None
    params: dict[str, Any] = field(default_factory=dict, compare=False)  # the varied values, for the row


def _uniform(rng: np.random.Generator, r: Range) -> float:
    return r.lo if r.lo == r.hi else float(rng.uniform(r.lo, r.hi))


def _pick(rng: np.random.Generator, values: tuple[Any, ...]) -> Any:
    return values[0] if len(values) == 1 else values[int(rng.integers(len(values)))]


@lru_cache(maxsize=64)
def _scene(path: str) -> Scene:
    return load_scene(path)


@lru_cache(maxsize=64)
def nominal_plan_length(scene_file: str, arm: str | None, goal: str | None) -> int:
    """Actions in the plan from the unvaried scene (the default range of a fault's ``at``)."""
    from tooluse.execution import plan_scene

    return len(plan_scene(build_scene(Sample(0, 0, scene_file, goal, arm, False, 0, 0)), goal).plan.actions)


def draw_fault(rng: np.random.Generator, scene: Scene, at: tuple[int, int], dist: FaultDistribution) -> Fault:
    """One fault: kind, action, whether it is large, then its target and size."""
    kind = str(rng.choice(list(dist.kinds)))
    at_i = int(rng.integers(at[0], at[1] + 1))
    far = bool(rng.uniform() < dist.far)
    if kind == "displace":
        target = str(rng.choice([s.name for s in scene.screws] + [t.name for t in scene.tools]))
        if far:
            a = float(rng.uniform(-0.5, 0.5))
            offset = (dist.far_displace * math.cos(a), dist.far_displace * math.sin(a), 0.0)
        else:
            r, a = dist.displace_radius * math.sqrt(float(rng.uniform())), float(rng.uniform(0, 2 * math.pi))
            offset = (r * math.cos(a), r * math.sin(a), 0.0)
        return Fault(kind, at_i, target, tuple(round(v, 4) for v in offset))  # type: ignore[arg-type]
    if kind == "move-block":
        block = scene.blocks[int(rng.integers(len(scene.blocks)))].name
        if far:
            offset = (dist.far_block, 0.0, 0.0)
        else:
            r, a = dist.block_radius * math.sqrt(float(rng.uniform())), float(rng.uniform(0, 2 * math.pi))
            offset = (r * math.cos(a), r * math.sin(a), 0.0)
        return Fault(kind, at_i, block, tuple(round(v, 4) for v in offset))  # type: ignore[arg-type]
    if kind == "slip":
        return Fault(kind, at_i, distance=round(float(rng.uniform(-dist.slip, dist.slip)), 4))
    if kind == "block":
        return Fault(kind, at_i, str(rng.choice([p.name for p in scene.places])))
    return Fault(kind, at_i)


def _fault_size(fault: Fault) -> float | None:
    if fault.offset is not None:
        return round(math.sqrt(sum(v * v for v in fault.offset)), 4)
    return abs(fault.distance) if fault.kind == "slip" else None


def draw_sample(spec: BatchSpec, seed: int, index: int) -> Sample:
    """Sample ``index`` of ``spec`` with batch seed ``seed``."""
    rng = np.random.default_rng([seed, index, *SCENE_STREAM])
    params: dict[str, Any] = {}
    case = spec.cases[index % len(spec.cases)]
    if len({c.scene for c in spec.cases}) > 1:
        params["scene"] = Path(case.scene).stem
    if len({c.goal for c in spec.cases}) > 1:
        params["goal"] = case.goal
    goal = case.goal
    if spec.goals:
        goal = _pick(rng, spec.goals)
        if len(spec.goals) > 1:
            params["goal"] = goal
    arm = str(_pick(rng, spec.arms)) if spec.arms else None
    if arm is not None:
        params["arm"] = Path(arm).stem
    physics = bool(_pick(rng, spec.physics))
    if len(spec.physics) > 1:
        params["physics"] = physics
    edits: list[tuple[str, str, float]] = []
    for p in spec.poses:
        for name in ("dx", "dy", "yaw"):
            r = getattr(p, name)
            if r is not None:
                edits.append((p.object, name, _uniform(rng, r)))
    for s in spec.screws:
        for name in ("pitch", "length"):
            r = getattr(s, name)
            if r is not None:
                edits.append((s.name, name, _uniform(rng, r)))
    for obj, name, value in edits:
        params[f"{obj}.{name}" + ("_deg" if name == "yaw" else "_m")] = value
    run_seed = case.seed if case.seed is not None else int(np.random.SeedSequence([seed, index]).generate_state(1)[0])
    if case.seed is not None and len({c.seed for c in spec.cases}) > 1:
        params["seed"] = case.seed
    sample = Sample(index, seed, str(case.scene), goal, arm, physics, spec.max_replans, run_seed, tuple(edits),
                    (spec.generator.name, spec.generator.params) if spec.generator else None)
    scene, generated = _build(sample)
    params.update(generated)
    fault = None
    if spec.fault is not None:
        at = spec.fault.at or (1, nominal_plan_length(sample.scene, arm, goal))
        fault = draw_fault(np.random.default_rng([seed, index, *FAULT_STREAM]), scene, at, spec.fault)
        params.update({"fault.kind": fault.kind, "fault.at": fault.at, "fault.size_m": _fault_size(fault)})
    return dataclasses.replace(sample, fault=fault, params=params)


def draw_samples(spec: BatchSpec, seed: int, runs: int | None = None) -> list[Sample]:
    return [draw_sample(spec, seed, i) for i in range(spec.runs if runs is None else runs)]


def _moved(pose: Pose, dx: float, dy: float, yaw: float) -> Pose:
    x, y, z = pose.xyz
    r, p, w = pose.rpy_deg
    return Pose((x + dx, y + dy, z), (r, p, w + yaw))


def _edit(scene: Scene, edits: tuple[tuple[str, str, float], ...]) -> Scene:
    by_obj: dict[str, dict[str, float]] = {}
    for obj, name, value in edits:
        by_obj.setdefault(obj, {})[name] = value

    def pose_of(item: Any) -> Any:
        e = by_obj.get(item.name, {})
        if not ({"dx", "dy", "yaw"} & set(e)):
            return item
        return dataclasses.replace(item, pose=_moved(item.pose, e.get("dx", 0.0), e.get("dy", 0.0), e.get("yaw", 0.0)))

    old_lengths = {s.name: s.length for s in scene.screws}
    screws = []
    for s in map(pose_of, scene.screws):
        e = by_obj.get(s.name, {})
        screws.append(dataclasses.replace(s, pitch=e.get("pitch", s.pitch), length=e.get("length", s.length)))
    new_lengths = {s.name: s.length for s in screws}
    changed = {old_lengths[n]: new_lengths[n] for n in new_lengths if new_lengths[n] != old_lengths[n]}

    def seat(block: Any) -> Any:
        holes = tuple(dataclasses.replace(h, seated_depth=min(changed[h.seated_depth], h.depth))
                      if h.seated_depth in changed else h for h in block.holes)
        return dataclasses.replace(pose_of(block), holes=holes)

    return dataclasses.replace(scene, screws=tuple(screws), tools=tuple(map(pose_of, scene.tools)),
                               blocks=tuple(map(seat, scene.blocks)))


def _build(sample: Sample) -> tuple[Scene, dict[str, Any]]:
    scene = _scene(sample.scene)
    if sample.arm is not None:
        scene = dataclasses.replace(scene, robot=_scene(sample.arm).robot)
    scene = _edit(scene, sample.edits)
    if sample.generator is None:
        return scene, {}
    name, params = sample.generator
    return GENERATORS[name](scene, np.random.default_rng([sample.batch_seed, sample.index, *GENERATOR_STREAM]),
                            dict(params))


def build_scene(sample: Sample) -> Scene:
    """The scene sample ``sample`` runs on (the same in the driver and in any worker)."""
    return _build(sample)[0]
