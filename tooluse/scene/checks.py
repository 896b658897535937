"""Load-time checks of a scene's meaning: names, fit of screws in holes, overlaps at the start.

The schema (:mod:`tooluse.scene.schema`) checks each key alone; these checks
look at several together and refuse a scene that cannot be what it says:

- extents: every coordinate within :data:`MAX_COORD` of the world origin, every
  size, length and radius in [:data:`MIN_SIZE`, :data:`MAX_SIZE`], every mass in
  [:data:`MIN_MASS`, :data:`MAX_MASS`] (beyond them the simulation overflows or
  divides by zero);
- names: a PDDL name (a letter, then letters, digits, ``-``, ``_``; at most
  :data:`MAX_NAME` characters), unique without regard to case (PDDL folds
  case), ``table`` reserved;
- fit: a screw fits a hole when its radius is at most the hole's and its
  length at most the hole's depth; a hole's ``seated_depth`` is at most the
  screw's length (the head cannot sink into the block); every screw fits some
  hole, and each ``(screwed S H)`` of the scene's goal names a fitting pair;
  ``execution.insert_depth`` is shallower than every hole's ``seated_depth``;
- overlap at the start: screws, tools, blocks, fixtures and the table, as
  oriented boxes around their shapes, may touch but not interpenetrate by more
  than :data:`OVERLAP_TOLERANCE` (a screw standing in its hole does not count,
  nor do two fixtures: a shelf may be built of overlapping boxes;
  :mod:`tooluse.scene.overlaps`);
- supports: an object put down in a place stands on the support under the
  region's centre (tooluse.scene.supports); that support's top must lie inside
  the region's height, and no fixture or block may fill the region's centre above it;
- step bounds: with ``execution.dt`` and the speeds, the longest straight line
  across the table (plus lift and approach), a half turn and a wrist stroke must
  each fit in :data:`~tooluse.bounds.MAX_MOTION_STEPS` control steps, and driving
  any one screw home in half of :data:`~tooluse.bounds.MAX_RUN_STEPS`.

Each failure is a :class:`~tooluse.errors.SceneError` naming the file and key
(docs/scene-checks.md).
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from typing import Any

from tooluse.bounds import MAX_MOTION_STEPS, MAX_RUN_STEPS
from tooluse.errors import SceneError
from tooluse.scene.overlaps import OVERLAP_TOLERANCE, check_overlaps
from tooluse.scene.specs import TABLE_PLACE, ExecutionSpec, Scene
from tooluse.scene.supports import PUT_DOWN_CLEARANCE, SUPPORT_TOLERANCE, region_support, spans_at

__all__ = ["check_scene", "goal_misfit", "problem_name_from", "MAX_NAME", "OVERLAP_TOLERANCE", "FIT_TOLERANCE"]

MAX_NAME = 64
NAME = re.compile(r"[A-Za-z][A-Za-z0-9_-]*")
FIT_TOLERANCE = 1e-9  # m: round-off allowed in radius / length comparisons
SEAT_TOLERANCE = 0.5e-3  # m: as perception.SEATED_TOL
_GOAL_SCREWED = re.compile(r"\(\s*screwed\s+([^\s()]+)\s+([^\s()]+)\s*\)", re.IGNORECASE)


def check_scene(scene: Scene, file: str) -> None:
    """Every check of this module; the first failure raises."""
    check_extents(scene, file)
    check_names(scene, file)
    check_fit(scene, file)
    check_overlaps(scene, file)
    check_place_supports(scene, file)
    check_step_bounds(scene, file)


# --------------------------------------------------------------------- extents
MAX_COORD = 100.0  # m: farthest coordinate from the world origin
MIN_SIZE, MAX_SIZE = 1e-4, 100.0  # m: sizes, lengths and radii
MIN_MASS, MAX_MASS = 1e-6, 1e4  # kg
_SIZES = {
    "screw": ("length", "radius", "head_radius", "head_height"),
    "block": ("size",),
    "tool": ("shaft_length", "shaft_radius", "handle_length", "handle_radius"),
    "place": ("size",),
    "fixture": ("size",),
}


def _values(scene: Scene) -> list[tuple[str, str, tuple[float, ...]]]:
    """(kind, key, values) of every coordinate ("xyz"), size ("size") and mass ("mass")."""
    out: list[tuple[str, str, tuple[float, ...]]] = [
        ("xyz", "robot.xyz", scene.robot.pose.xyz), ("xyz", "table.xyz", scene.table.pose.xyz),
        ("size", "table.size", scene.table.size)]
    groups: tuple[tuple[str, Sequence[Any]], ...] = (
        ("screw", scene.screws), ("block", scene.blocks), ("tool", scene.tools), ("place", scene.places),
        ("fixture", scene.fixtures))
    for kind, items in groups:
        for i, item in enumerate(items):
            key = f"{kind}[{i}]"
            out.append(("xyz", f"{key}.xyz", item.center if kind == "place" else item.pose.xyz))
            out += [("size", f"{key}.{name}", _tuple(getattr(item, name))) for name in _SIZES[kind]]
            if kind not in ("place", "fixture"):
                out.append(("mass", f"{key}.mass", (item.mass,)))
            if kind == "tool":
                out += [("xyz", f"{key}.grip_xyz", item.grip.xyz), ("xyz", f"{key}.tip_xyz", item.tip.xyz)]
            if kind == "block":
                for j, h in enumerate(item.holes):
                    out += [("xyz", f"{key}.hole[{j}].xyz", h.xyz)]
                    out += [("size", f"{key}.hole[{j}].{n}", (getattr(h, n),)) for n in ("radius", "depth", "seated_depth")]
    return out


def _tuple(value: float | tuple[float, ...]) -> tuple[float, ...]:
    return value if isinstance(value, tuple) else (value,)


def check_extents(scene: Scene, file: str) -> None:
    ranges = {"xyz": (-MAX_COORD, MAX_COORD, "m"), "size": (MIN_SIZE, MAX_SIZE, "m"), "mass": (MIN_MASS, MAX_MASS, "kg")}
    for kind, key, values in _values(scene):
        low, high, unit = ranges[kind]
        for v in values:
            if not low <= v <= high:
                raise SceneError(file, key, f"{v:g} {unit} is outside [{low:g}, {high:g}] {unit}")


# ----------------------------------------------------------------------- names
def problem_name_from(stem: str) -> str:
    """A scene's default name (its file's stem) made a PDDL name: ``2nd try`` -> ``s-2nd-try``."""
    name = re.sub(r"[^A-Za-z0-9_-]+", "-", stem.encode("ascii", "replace").decode())[:MAX_NAME] or "scene"
    return name if name[0].isalpha() else f"s-{name}"[:MAX_NAME]


def check_names(scene: Scene, file: str) -> None:
    if len(scene.name) > MAX_NAME or not NAME.fullmatch(scene.name):
        raise SceneError(file, "name", f"invalid scene name {scene.name[:MAX_NAME]!r}: it names the PDDL "
                         f"problem, so it starts with an ASCII letter and has only letters, digits, '-' and '_'")
    keyed = [(f"screw[{i}].name", s.name, "screw") for i, s in enumerate(scene.screws)]
    keyed += [(f"block[{i}].name", b.name, "block") for i, b in enumerate(scene.blocks)]
    keyed += [
        (f"block[{i}].hole[{j}].name", h.name, "hole")
        for i, b in enumerate(scene.blocks)
        for j, h in enumerate(b.holes)
    ]
    keyed += [(f"tool[{i}].name", t.name, "tool") for i, t in enumerate(scene.tools)]
    keyed += [(f"place[{i}].name", p.name, "place") for i, p in enumerate(scene.places)]
    keyed += [(f"fixture[{i}].name", f.name, "fixture") for i, f in enumerate(scene.fixtures)]
    seen: dict[str, tuple[str, str]] = {TABLE_PLACE: (TABLE_PLACE, "the table (a reserved name)")}
    for key, name, kind in keyed:
        if len(name) > MAX_NAME or not NAME.fullmatch(name):
            shown = name if len(name) <= MAX_NAME else name[:MAX_NAME] + "..."
            raise SceneError(
                file, key,
                f"invalid name {shown!r}: a name starts with an ASCII letter and has only "
                f"letters, digits, '-' and '_' (at most {MAX_NAME} characters)",
            )
        folded = name.lower()
        if folded in seen:
            other, what = seen[folded]
            same = "" if other == name else f" '{other}' (names are case-insensitive in PDDL)"
            raise SceneError(file, key, f"name '{name}' is already used by {_a(what)}{same}")
        seen[folded] = (name, kind)
    for i, tool in enumerate(scene.tools):
        for kind in tool.fits:
            if len(kind) > MAX_NAME or not NAME.fullmatch(kind):
                raise SceneError(file, f"tool[{i}].fits", f"invalid drive name {kind[:MAX_NAME]!r}")
    for i, screw in enumerate(scene.screws):
        if len(screw.drive) > MAX_NAME or not NAME.fullmatch(screw.drive):
            raise SceneError(file, f"screw[{i}].drive", f"invalid drive name {screw.drive[:MAX_NAME]!r}")


def _a(what: str) -> str:
    return what if what.startswith("the ") else f"a {what}"


# ------------------------------------------------------------------------- fit
def _misfit(scene: Scene, s: int, h: str) -> tuple[str, str] | None:
    """(key, reason) why screw ``s`` cannot be seated in hole ``h``; None if it can."""
    screw, hole = scene.screws[s], scene.hole(h)
    if screw.radius > hole.radius + FIT_TOLERANCE:
        return (f"screw[{s}].radius", f"{screw.name} (radius {screw.radius:g} m) does not fit "
                f"{hole.name} (radius {hole.radius:g} m)")
    if screw.length > hole.depth + FIT_TOLERANCE:
        return (f"screw[{s}].length", f"{screw.name} (length {screw.length:g} m) is longer than "
                f"{hole.name} is deep ({hole.depth:g} m)")
    if hole.seated_depth > screw.length + SEAT_TOLERANCE:
        return (f"{_hole_key(scene, h)}.seated_depth",
                f"{hole.seated_depth:g} m is deeper than {screw.name}'s length {screw.length:g} m "
                "(its head would sink into the block)")
    return None


def _hole_key(scene: Scene, name: str) -> str:
    for i, b in enumerate(scene.blocks):
        for j, h in enumerate(b.holes):
            if h.name == name:
                return f"block[{i}].hole[{j}]"
    return name


def goal_misfit(scene: Scene, goal: str) -> tuple[str, str] | None:
    """(key, message) for the first ``(screwed S H)`` of ``goal`` whose screw cannot be
    seated in its hole; None if there is none (names are compared without case)."""
    index = {s.name.lower(): i for i, s in enumerate(scene.screws)}
    holes = {h.name.lower(): h.name for h in scene.holes}
    for screw, hole in _GOAL_SCREWED.findall(goal):
        if screw.lower() in index and hole.lower() in holes:
            misfit = _misfit(scene, index[screw.lower()], holes[hole.lower()])
            if misfit is not None:
                return misfit[0], f"the goal's (screwed {screw} {hole}) cannot hold: {misfit[1]}"
    return None


def check_fit(scene: Scene, file: str) -> None:
    holes = [h.name for h in scene.holes]
    for i in range(len(scene.screws)):
        reasons = [_misfit(scene, i, h) for h in holes]
        if holes and all(reasons):
            key, reason = next(r for r in reasons if r is not None)
            raise SceneError(file, key, f"fits no hole of the scene: {reason}")
    misfit = goal_misfit(scene, scene.goal)
    if misfit is not None:
        raise SceneError(file, misfit[0], misfit[1])
    insert = scene.execution.insert_depth
    for name in holes:
        hole = scene.hole(name)
        if insert >= hole.seated_depth:
            raise SceneError(
                file, "execution.insert_depth",
                f"{insert:g} m is not shallower than {name}'s seated_depth {hole.seated_depth:g} m",
            )


# -------------------------------------------------------------------- supports
def check_place_supports(scene: Scene, file: str) -> None:
    """An object put down in a place stands on the support under the region's centre: it
    must lie within the region's height, and nothing may fill the region's centre above it."""
    for i, place in enumerate(scene.places):
        cx, cy, cz = place.center
        bottom, top = cz - place.size[2] / 2, cz + place.size[2] / 2
        for name, low, high in spans_at(scene, cx, cy):
            if low < top - SUPPORT_TOLERANCE and high > top + SUPPORT_TOLERANCE:
                raise SceneError(file, f"place[{i}].xyz", f"'{name}' fills the centre of '{place.name}' "
                                 f"(z {low:.4g}..{high:.4g} m, the region's top is at {top:.4g} m)")
        support = region_support(scene, place)
        if support is None:
            raise SceneError(file, f"place[{i}].xyz", f"nothing supports the centre of '{place.name}' "
                             f"below its top (z {top:g} m): it lies off the table and every fixture")
        if support.z + PUT_DOWN_CLEARANCE < bottom - SUPPORT_TOLERANCE:
            what = "the table" if support.name == TABLE_PLACE else f"'{support.name}'"
            raise SceneError(file, f"place[{i}].xyz", f"'{place.name}' spans z {bottom:.4g}..{top:.4g} m, "
                             f"above its support ({what}, top at z {support.z:.4g} m): an object put down "
                             f"there would not be in it; lower the region or extend its size[2] down")


# ----------------------------------------------------------------- step bounds
MAX_MOVE_LENGTH = 5.0  # m: longest lift_height / approach_distance
TIME_FACTOR, SETTLE_STEPS = 4.0, 600  # as ResolvedRateParams.max_time_factor / max_settle_steps


def check_step_bounds(scene: Scene, file: str) -> None:
    """Refuse a dt and speeds whose motions would exceed the step bounds (naming the key)."""
    ex, default = scene.execution, ExecutionSpec()
    for key in ("lift_height", "approach_distance"):
        if getattr(ex, key) > MAX_MOVE_LENGTH:
            raise SceneError(file, f"execution.{key}", f"{getattr(ex, key):g} m is longer than {MAX_MOVE_LENGTH:g} m")
    t = scene.table
    across = math.hypot(t.size[0], t.size[1]) + ex.lift_height + ex.approach_distance
    moves = (("linear_speed", across, "m"), ("angular_speed", math.pi, "rad"), ("drive_speed", 2 * math.pi, "rad"))
    for key, length, unit in moves:
        speed = getattr(ex, key)
        steps = math.ceil(TIME_FACTOR * length / (speed * ex.dt)) + SETTLE_STEPS
        if steps > MAX_MOTION_STEPS:
            raise _bound_error(file, ex, default, key, f"a motion of {length:.3g} {unit}", steps, MAX_MOTION_STEPS)
    limit = MAX_RUN_STEPS // 2  # driving one screw home may take half a run
    for i, screw in enumerate(scene.screws):
        depth = max((h.seated_depth for h in scene.holes if _misfit(scene, i, h.name) is None), default=0.0)
        steps = math.ceil(depth / screw.pitch * 2 * math.pi / (ex.drive_speed * ex.dt))
        if steps <= limit:
            continue
        if ex.drive_speed * ex.dt >= default.drive_speed * default.dt:
            raise SceneError(file, f"screw[{i}].pitch", f"{screw.pitch:g} m per turn: driving {screw.name} "
                             f"home would take {steps} control steps; the limit is {limit}")
        raise _bound_error(file, ex, default, "drive_speed", f"driving {screw.name} home", steps, limit)


def _bound_error(file: str, ex: ExecutionSpec, default: ExecutionSpec, key: str, what: str,
                 steps: int, limit: int) -> SceneError:
    """Name the key that departs most from its default: ``dt`` or the speed ``key``."""
    blame = "dt" if default.dt / ex.dt > getattr(default, key) / getattr(ex, key) else key
    return SceneError(
        file, f"execution.{blame}",
        f"with dt {ex.dt:g} s and {key} {getattr(ex, key):g}, {what} would take "
        f"up to {steps} control steps; the limit is {limit} (tooluse.bounds)",
    )
