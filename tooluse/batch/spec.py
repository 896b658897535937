"""Batch spec files: a base scene plus what varies, read strictly into frozen values.

A spec is TOML. Either one base scene (``scene``) whose goal, arm, object poses,
screw threads, physics and fault vary at random, or an explicit list of cases
(``[grid]``: scene files x goals x run seeds) on which the same variations apply::

    scene = "screwdriver.toml"          # relative to the spec file
    runs = 100                          # default of --runs
    max_replans = 3
    goal = ["(screwed screw1 hole1)"]   # a string, or a list drawn from uniformly
    arm = ["screwdriver_panda.toml"]    # the [robot] of any scene file, drawn uniformly
    physics = [false, true]             # a bool, or a list drawn from uniformly

    [[pose]]                            # offsets of a screw, tool or block
    object = "screw1"
    dx = [-0.03, 0.03]                  # metres, uniform; a number is a fixed offset
    dy = [-0.03, 0.03]
    yaw = [-180, 180]                   # degrees about the world z axis

    [[screw]]
    name = "screw1"
    pitch = [0.003, 0.006]              # metres per turn
    length = [0.014, 0.016]             # the holes it was seated in follow it

    [fault]                             # one random fault per run
    kinds = ["displace", "drop", "move-block", "slip", "block"]
    at = [1, 8]                         # default: any action of the nominal plan
    far = 0.25                          # probability that a displace / move-block is large

    [generator]                         # a scene generator from GENERATORS, with its parameters
    name = "clutter"

Every problem is a :class:`~tooluse.errors.SceneError` naming the spec file and the
key, exactly as scene files report theirs.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tooluse.batch.generators import GENERATORS, PARAM_CHECKS
from tooluse.errors import InputError, SceneError, format_choices
from tooluse.execution.faults import FAULT_KINDS
from tooluse.scene import Scene, load_scene
from tooluse.scene.schema import Table, read_toml_file

__all__ = ["Range", "PoseVariation", "ScrewVariation", "FaultDistribution", "Case", "GeneratorSpec",
           "BatchSpec", "load_spec", "MAX_SPEC_BYTES", "MAX_RUNS"]

MAX_SPEC_BYTES = 1_000_000
MAX_RUNS = 10_000_000


@dataclass(frozen=True)
class Range:
    """A uniform interval ``[lo, hi]``; ``lo == hi`` is a fixed value."""

    lo: float
    hi: float


@dataclass(frozen=True)
class PoseVariation:
    object: str
    dx: Range | None = None  # m, world x
    dy: Range | None = None  # m, world y
    yaw: Range | None = None  # degrees about world z


@dataclass(frozen=True)
class ScrewVariation:
    name: str
    pitch: Range | None = None  # m per turn
    length: Range | None = None  # m


@dataclass(frozen=True)
class FaultDistribution:
    """One fault per run: kind, action and size drawn in this order (see sampling.draw_fault)."""

    kinds: tuple[str, ...] = FAULT_KINDS
    at: tuple[int, int] | None = None  # None: 1 .. length of the nominal plan
    far: float = 0.25  # probability that a displace / move-block fault is large
    displace_radius: float = 0.06  # m: small displacements, uniform in a disc
    block_radius: float = 0.03  # m: small block moves, uniform in a disc
    slip: float = 0.008  # m: slips uniform in [-slip, slip]
    far_displace: float = 0.7  # m: a large displacement (off the far edge of the table)
    far_block: float = 0.8  # m: a large block move along +x


@dataclass(frozen=True)
class Case:
    """One scene file with an optional goal and run seed (a row of the grid)."""

    scene: Path
    goal: str | None = None
    seed: int | None = None


@dataclass(frozen=True)
class GeneratorSpec:
    name: str
    params: tuple[tuple[str, Any], ...] = ()


@dataclass(frozen=True)
class BatchSpec:
    file: Path
    cases: tuple[Case, ...]
    grid: bool = False
    runs: int = 100
    max_replans: int = 3
    goals: tuple[str, ...] = ()  # drawn uniformly when not empty
    arms: tuple[Path, ...] = ()  # scene files whose [robot] is drawn uniformly
    physics: tuple[bool, ...] = (False,)
    poses: tuple[PoseVariation, ...] = ()
    screws: tuple[ScrewVariation, ...] = ()
    fault: FaultDistribution | None = None
    generator: GeneratorSpec | None = None
    digest: str = field(default="", compare=False)  # sha256 of the file: --resume checks it


def _range(t: Table, name: str, *, positive: bool = False) -> Range | None:
    if not t.has(name):
        return None
    value = t.data[name]
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        lo = hi = t.number(name, positive=positive)
    else:
        lo, hi = t.vector(name, 2)
        if lo > hi:
            raise t.error(name, f"expected [low, high] with low <= high, got {list(value)}")
        if positive and lo <= 0:
            raise t.error(name, f"expected positive values, got {list(value)}")
    t._read.add(name)
    return Range(lo, hi)


def _choices(t: Table, name: str, kind: type) -> tuple[Any, ...]:
    """A value or a non-empty list of values of ``kind`` (str or bool)."""
    value = t.data[name]
    t._read.add(name)
    values = value if isinstance(value, list) else [value]
    if not values or not all(isinstance(v, kind) and (kind is not str or v) for v in values):
        what = "strings" if kind is str else "booleans (true / false)"
        raise t.error(name, f"expected one or a non-empty list of {what}, got {value!r}")
    return tuple(values)


def _scene_file(t: Table, key: str, text: str, base: Path) -> Path:
    path = (base / text).resolve()
    if not path.is_file():
        raise t.error(key, f"scene file not found: {path}")
    return path


def _fault(t: Table) -> FaultDistribution:
    d = FaultDistribution()
    kinds = _choices(t, "kinds", str) if t.has("kinds") else d.kinds
    for k in kinds:
        if k not in FAULT_KINDS:
            raise t.error("kinds", f"unknown fault kind '{k}'; valid choices: {format_choices(FAULT_KINDS)}")
    at = None
    if t.has("at"):
        lo, hi = t.vector("at", 2)
        if lo != int(lo) or hi != int(hi) or not 1 <= lo <= hi:
            raise t.error("at", f"expected [first, last] actions, 1 <= first <= last, got {t.data['at']!r}")
        at = (int(lo), int(hi))
    far = t.number("far", d.far, nonnegative=True)
    if far > 1:
        raise t.error("far", f"expected a probability in [0, 1], got {far}")
    spec = FaultDistribution(
        kinds=kinds,
        at=at,
        far=far,
        displace_radius=t.number("displace_radius", d.displace_radius, nonnegative=True),
        block_radius=t.number("block_radius", d.block_radius, nonnegative=True),
        slip=t.number("slip", d.slip, nonnegative=True),
        far_displace=t.number("far_displace", d.far_displace, nonnegative=True),
        far_block=t.number("far_block", d.far_block, nonnegative=True),
    )
    if spec.slip > 0.1:
        raise t.error("slip", f"slip distance must be at most 0.1 m, got {spec.slip}")
    t.done()
    return spec


def _check_against(scene: Scene, spec: BatchSpec, goals: tuple[str, ...], file: str, goal_key: str) -> None:
    """Names in the variations exist in a case's scene; goals parse there."""
    from tooluse import planning

    movable = [s.name for s in scene.screws] + [t.name for t in scene.tools] + [b.name for b in scene.blocks]
    for i, p in enumerate(spec.poses):
        if p.object not in movable:
            raise SceneError(file, f"pose[{i}].object", f"no screw, tool or block '{p.object}' in {scene.file}; "
                             f"valid choices: {format_choices(movable)}")
    screws = [s.name for s in scene.screws]
    for i, s in enumerate(spec.screws):
        if s.name not in screws:
            raise SceneError(file, f"screw[{i}].name", f"no screw '{s.name}' in {scene.file}; "
                             f"valid choices: {format_choices(screws)}")
    if spec.fault is not None and "move-block" in spec.fault.kinds and not scene.blocks:
        raise SceneError(file, "fault.kinds", f"'move-block' needs a block; {scene.file} has none")
    domain = planning.parse_domain(scene.domain.read_text(encoding="utf-8"), str(scene.domain))
    for i, goal in enumerate(goals):
        try:
            planning.parse_goal(goal, domain, scene.pddl_objects(), source=f"{goal_key}[{i}]")
        except InputError as exc:
            raise SceneError(file, f"{goal_key}[{i}]", str(exc)) from None


def load_spec(path: str | Path) -> BatchSpec:
    """Read and check a batch spec; every problem is a SceneError naming file and key."""
    path = Path(path)
    file = str(path)
    raw, data = read_toml_file(path, "spec", MAX_SPEC_BYTES)
    top = Table(data, file, "")
    base = path.resolve().parent
    grid_t = top.table("grid", required=False)
    if grid_t is not None:
        for key in ("scene", "goal"):
            if top.has(key):
                raise top.error(key, f"a spec with [grid] lists its scenes and goals there (grid.{key}s)")
        scenes = [_scene_file(grid_t, "scenes", s, base) for s in grid_t.strings("scenes")]
        if not scenes:
            raise grid_t.error("scenes", "expected at least one scene file")
        goals: tuple[str | None, ...] = grid_t.strings("goals", ()) or (None,)
        seeds_f = grid_t.numbers("seeds", ())
        if any(s != int(s) or s < 0 for s in seeds_f):
            raise grid_t.error("seeds", f"expected integers >= 0, got {list(seeds_f)}")
        seeds: tuple[int | None, ...] = tuple(int(s) for s in seeds_f) or (None,)
        grid_t.done()
        cases = tuple(Case(s, g, r) for s in scenes for g in goals for r in seeds)
        draw_goals: tuple[str, ...] = ()
        goals_to_check = tuple(g for g in goals if g is not None)
    else:
        cases = (Case(_scene_file(top, "scene", top.string("scene"), base)),)
        draw_goals = _choices(top, "goal", str) if top.has("goal") else ()
        goals_to_check = draw_goals
    runs = top.number("runs", float(len(cases)) if grid_t is not None else 100.0, positive=True)
    if runs != int(runs) or runs > MAX_RUNS:
        raise top.error("runs", f"expected a whole number of runs in 1..{MAX_RUNS}, got {runs}")
    replans = top.number("max_replans", 3.0, nonnegative=True)
    if replans != int(replans):
        raise top.error("max_replans", f"expected a whole number >= 0, got {replans}")
    arms = tuple(_scene_file(top, "arm", a, base) for a in _choices(top, "arm", str)) if top.has("arm") else ()
    physics = _choices(top, "physics", bool) if top.has("physics") else (False,)
    poses = []
    for t in top.tables("pose"):
        poses.append(PoseVariation(t.string("object"), _range(t, "dx"), _range(t, "dy"), _range(t, "yaw")))
        t.done()
    screws = []
    for t in top.tables("screw"):
        screws.append(ScrewVariation(t.string("name"), _range(t, "pitch", positive=True),
                                     _range(t, "length", positive=True)))
        t.done()
    fault_t = top.table("fault", required=False)
    fault = _fault(fault_t) if fault_t is not None else None
    gen_t = top.table("generator", required=False)
    generator = None
    if gen_t is not None:
        name = gen_t.string("name")
        if name not in GENERATORS:
            raise gen_t.error("name", f"unknown scene generator '{name}'; valid choices: {format_choices(GENERATORS)}")
        params = tuple(sorted((k, v) for k, v in gen_t.data.items() if k != "name"))
        check = PARAM_CHECKS.get(name)
        bad = check(dict(params)) if check is not None else None
        if bad is not None:
            raise gen_t.error(bad[0], bad[1])
        generator = GeneratorSpec(name, params)
    top.done()
    spec = BatchSpec(
        file=path.resolve(), cases=cases, grid=grid_t is not None, runs=int(runs), max_replans=int(replans),
        goals=draw_goals, arms=arms, physics=physics, poses=tuple(poses), screws=tuple(screws),
        fault=fault, generator=generator, digest=hashlib.sha256(raw).hexdigest(),
    )
    for scene_file in dict.fromkeys(c.scene for c in cases):
        _check_against(load_scene(scene_file), spec, goals_to_check, file, "grid.goals" if spec.grid else "goal")
    for arm in arms:
        load_scene(arm)  # a broken arm scene fails here, naming its own file and key
    return spec
