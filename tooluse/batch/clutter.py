"""The clutter generator: a base scene moved within reach, with boxes and loose screws near its objects.

``[generator] name = "clutter"`` in a batch spec (``worlds/batch_clutter.toml``). From
the base scene and the sample's own random generator it draws, in this order:

1. **poses within reach**: each *tray* (a spot region that holds a screw at the start)
   and each *rack* (a rack region) shifted by up to ``tray_shift`` / ``rack_shift`` m in
   x and y, with what stands in it (screws, tools, a stand under a rack); each block
   shifted by up to ``block_shift`` m and turned by up to ``block_yaw`` degrees about
   the vertical. The defaults keep the demo's objects 0.25-0.60 m from the robot base.
2. **obstacles**: ``fixtures = [lo, hi]`` static boxes (``[[fixture]]``, named
   ``clutter_boxK``) of ``box_size`` m footprint sides and ``box_height`` m height,
   standing on the table at a random yaw, each near one of the anchors (trays,
   blocks, racks, drawn uniformly): its centre ``near`` m (gap) beyond the anchor's
   half width plus its own, in a uniformly drawn direction.
3. **loose objects**: ``loose = [lo, hi]`` extra screws (copies of the first screw,
   named ``loose_screwK``), standing on the table near an anchor the same way.

A draw whose scene the load-time checks refuse (:func:`tooluse.scene.checks.check_scene`:
overlaps at the start, a box filling a region's centre, ...) or that leaves an object out of
``reach`` (horizontal distance from the robot base) is drawn again, from the same
generator, up to ``max_tries`` times; so every sample is a valid scene and sample *i* of
seed *S* is the same scene on every machine. The drawn parameters (the row's ``params``)
are the shifts, the number of boxes and loose screws, and how many draws were refused.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from tooluse.errors import SceneError
from tooluse.scene import FixtureSpec, PlaceSpec, Pose, Scene
from tooluse.scene.checks import check_scene

__all__ = ["clutter", "check_params", "DEFAULTS", "anchors"]

#: The generator's parameters and their defaults (metres, degrees, counts).
DEFAULTS: dict[str, Any] = {
    "tray_shift": 0.04,
    "rack_shift": 0.04,
    "block_shift": 0.05,
    "block_yaw": 45.0,
    "fixtures": [1, 3],
    "loose": [0, 2],
    "box_size": [0.02, 0.06],
    "box_height": [0.03, 0.12],
    "near": [0.005, 0.05],
    "reach": [0.25, 0.62],
    "max_tries": 100,
}
_RANGES = ("fixtures", "loose", "box_size", "box_height", "near", "reach")
_COUNTS = ("fixtures", "loose", "max_tries")


def check_params(params: dict[str, Any]) -> tuple[str, str] | None:
    """``(key, problem)`` for the first bad ``[generator]`` parameter, else ``None``."""
    for key, value in params.items():
        if key not in DEFAULTS:
            return key, f"unknown clutter parameter; valid choices: {', '.join(sorted(DEFAULTS))}"
        if key in _RANGES:
            ok = (isinstance(value, list) and len(value) == 2 and all(_number(v) for v in value)
                  and 0 <= value[0] <= value[1])
            if ok and key in _COUNTS:
                ok = all(float(v).is_integer() for v in value) and value[1] <= 20
            if not ok:
                return key, f"expected [low, high] with 0 <= low <= high{' (whole numbers <= 20)' if key in _COUNTS else ''}, got {value!r}"
        elif not _number(value) or value < 0 or (key in _COUNTS and (not float(value).is_integer() or value < 1)):
            return key, f"expected a number >= 0{' (a whole number >= 1)' if key in _COUNTS else ''}, got {value!r}"
    return None


def _number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def anchors(scene: Scene) -> list[tuple[str, str, np.ndarray, float]]:
    """(kind, name, xy centre, half width) of what clutter goes near: trays, blocks, racks."""
    out = []
    for p in scene.places:
        holds_screw = any(p.contains(np.array(s.pose.xyz)) for s in scene.screws)
        if p.kind == "rack" or (p.kind == "spot" and holds_screw):
            out.append(("rack" if p.kind == "rack" else "tray", p.name, np.array(p.center[:2]),
                        max(p.size[:2]) / 2))
    for b in scene.blocks:
        out.append(("block", b.name, np.array(b.pose.xyz[:2]), math.hypot(b.size[0], b.size[1]) / 2))
    return out


def _shift_pose(pose: Pose, d: np.ndarray, yaw: float = 0.0) -> Pose:
    x, y, z = pose.xyz
    r, p, w = pose.rpy_deg
    return Pose((x + float(d[0]), y + float(d[1]), z), (r, p, w + yaw))


def _move_regions(scene: Scene, rng: np.random.Generator, prm: dict[str, Any], drawn: dict[str, Any]) -> Scene:
    """Trays and racks shifted with what stands in them; blocks shifted and turned."""
    screws, tools, fixtures = list(scene.screws), list(scene.tools), list(scene.fixtures)
    places = []
    for p in scene.places:
        holds_screw = any(p.contains(np.array(s.pose.xyz)) for s in scene.screws)
        limit = prm["rack_shift"] if p.kind == "rack" else prm["tray_shift"] if holds_screw else 0.0
        if limit <= 0.0:
            places.append(p)
            continue
        d = rng.uniform(-limit, limit, 2)
        drawn[f"{p.name}.dx_m"], drawn[f"{p.name}.dy_m"] = round(float(d[0]), 4), round(float(d[1]), 4)
        inside = lambda xyz: p.contains(np.array(xyz))  # noqa: E731
        screws = [dataclasses.replace(s, pose=_shift_pose(s.pose, d)) if inside(s.pose.xyz) else s for s in screws]
        tools = [dataclasses.replace(t, pose=_shift_pose(t.pose, d)) if inside(t.pose.xyz) else t for t in tools]
        under = lambda f: all(abs(p.center[k] - f.pose.xyz[k]) <= f.size[k] / 2 for k in (0, 1))  # noqa: E731
        fixtures = [dataclasses.replace(f, pose=_shift_pose(f.pose, d)) if under(f) else f for f in fixtures]
        places.append(PlaceSpec(p.name, p.kind, (p.center[0] + float(d[0]), p.center[1] + float(d[1]), p.center[2]),
                                p.size))
    blocks = []
    for b in scene.blocks:
        d = rng.uniform(-prm["block_shift"], prm["block_shift"], 2)
        yaw = float(rng.uniform(-prm["block_yaw"], prm["block_yaw"]))
        drawn[f"{b.name}.dx_m"], drawn[f"{b.name}.dy_m"] = round(float(d[0]), 4), round(float(d[1]), 4)
        drawn[f"{b.name}.yaw_deg"] = round(yaw, 2)
        blocks.append(dataclasses.replace(b, pose=_shift_pose(b.pose, d, yaw)))
    return dataclasses.replace(scene, screws=tuple(screws), tools=tuple(tools), fixtures=tuple(fixtures),
                               places=tuple(places), blocks=tuple(blocks))


def _near(rng: np.random.Generator, anchor: tuple[str, str, np.ndarray, float], own_half: float,
          gap: list[float]) -> np.ndarray:
    """A point in a uniformly drawn direction from the anchor, ``gap`` beyond both half widths."""
    a = float(rng.uniform(0.0, 2 * math.pi))
    r = anchor[3] + own_half + float(rng.uniform(gap[0], gap[1]))
    return anchor[2] + r * np.array([math.cos(a), math.sin(a)])


def _count(rng: np.random.Generator, lo_hi: list[float]) -> int:
    return int(rng.integers(int(lo_hi[0]), int(lo_hi[1]) + 1))


def _add_clutter(scene: Scene, rng: np.random.Generator, prm: dict[str, Any], drawn: dict[str, Any]) -> Scene:
    near = anchors(scene)
    top = scene.table.top_z
    fixtures = list(scene.fixtures)
    kinds: list[str] = []
    for k in range(_count(rng, prm["fixtures"])):
        sx, sy = (float(v) for v in rng.uniform(prm["box_size"][0], prm["box_size"][1], 2))
        h = float(rng.uniform(*prm["box_height"]))
        yaw = float(rng.uniform(-180.0, 180.0))
        anchor = near[int(rng.integers(len(near)))]
        xy = _near(rng, anchor, math.hypot(sx, sy) / 2, prm["near"])
        kinds.append(anchor[0])
        fixtures.append(FixtureSpec(f"clutter_box{k + 1}", Pose((float(xy[0]), float(xy[1]), top + h / 2),
                                                                (0.0, 0.0, yaw)), (sx, sy, h)))
    screws = list(scene.screws)
    for k in range(_count(rng, prm["loose"])):
        base = scene.screws[0]
        anchor = near[int(rng.integers(len(near)))]
        xy = _near(rng, anchor, base.head_radius, prm["near"])
        kinds.append(anchor[0])
        screws.append(dataclasses.replace(base, name=f"loose_screw{k + 1}",
                                          pose=Pose((float(xy[0]), float(xy[1]), top + 0.001), (0.0, 0.0, 0.0))))
    drawn["fixtures"] = len(fixtures) - len(scene.fixtures)
    drawn["loose"] = len(screws) - len(scene.screws)
    for kind in ("tray", "block", "rack"):
        drawn[f"near_{kind}"] = kinds.count(kind)
    return dataclasses.replace(scene, fixtures=tuple(fixtures), screws=tuple(screws))


def _out_of_reach(scene: Scene, reach: list[float]) -> str | None:
    base = np.array(scene.robot.pose.xyz[:2])
    items = [(s.name, s.pose.xyz) for s in scene.screws] + [(t.name, t.pose.xyz) for t in scene.tools]
    items += [(b.name, b.pose.xyz) for b in scene.blocks] + [(p.name, p.center) for p in scene.places]
    for name, xyz in items:
        r = float(np.linalg.norm(np.array(xyz[:2]) - base))
        if not reach[0] <= r <= reach[1]:
            return f"{name} {r:.3f} m from the robot base"
    return None


def clutter(scene: Scene, rng: np.random.Generator, params: dict[str, Any]) -> tuple[Scene, dict[str, Any]]:
    """One cluttered variant of ``scene`` (the module docstring), and the parameters it drew."""
    bad = check_params(params)
    if bad is not None:
        raise SceneError("[generator]", bad[0], bad[1])
    prm = {**DEFAULTS, **params}
    if not scene.screws or not anchors(scene):
        raise SceneError(str(scene.file), "screw", "the clutter generator needs a screw and a tray, block or rack")
    last = ""
    for tries in range(int(prm["max_tries"])):
        drawn: dict[str, Any] = {}
        candidate = _add_clutter(_move_regions(scene, rng, prm, drawn), rng, prm, drawn)
        far = _out_of_reach(candidate, prm["reach"])
        if far is not None:
            last = f"out of reach: {far}"
            continue
        try:
            check_scene(candidate, f"{scene.file} (clutter sample)")
        except SceneError as exc:
            last = exc.detail
            continue
        drawn["refused_draws"] = tries
        return dataclasses.replace(candidate, name=f"{scene.name}_clutter"), drawn
    raise SceneError("[generator]", "max_tries", f"no valid clutter scene in {prm['max_tries']} draws "
                     f"(the last refused: {last}); widen the ranges or lower fixtures / loose")
