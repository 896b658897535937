"""Support surfaces: what an object put down at (x, y) stands on.

The supports are the static boxes of a scene: the table, the ``[[fixture]]`` boxes
(stands, shelves) and the blocks. The top of a box over (x, y) is where the vertical
line through (x, y) leaves it, exact for any box orientation. An object put down in a
region stands on the **highest support top under the region's centre that is not above
the region's top**: a stand under a rack region, the table under a spot, the lower board
of a shelf when the region lies between two boards.

Poses of the blocks may be passed (``T_world``: name -> 4x4) since faults move blocks;
fixtures and the table never move.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from tooluse.scene.specs import TABLE_PLACE, PlaceSpec, Scene

__all__ = ["Support", "vertical_span", "spans_at", "support_under", "region_support", "SUPPORT_TOLERANCE",
           "PUT_DOWN_CLEARANCE", "RESTING_TOLERANCE"]

SUPPORT_TOLERANCE = 1e-6  # m: a top this close above the limit still counts as below it
RESTING_TOLERANCE = 5e-3  # m: a support top at most this far above an object's origin is what it rests on
PUT_DOWN_CLEARANCE = 1e-3  # m: a put-down object's tip stops this far above its support (tooluse.skills.grasping)

Lookup = Callable[[str], np.ndarray] | None


class Support(NamedTuple):
    """A support surface: the body it belongs to and the height of its top (m, world z)."""

    name: str
    z: float


def vertical_span(T_world_box: np.ndarray, size: tuple[float, float, float] | np.ndarray,
                  x: float, y: float) -> tuple[float, float] | None:
    """(bottom z, top z) where the vertical line through (x, y) is inside the box
    (centre pose ``T_world_box``, extents ``size``), or ``None`` if it misses it."""
    R, c = T_world_box[:3, :3], T_world_box[:3, 3]
    origin = R.T @ (np.array([x, y, 0.0]) - c)
    direction = R.T @ np.array([0.0, 0.0, 1.0])
    half = np.asarray(size, dtype=float) / 2
    lo, hi = -np.inf, np.inf
    for k in range(3):
        if abs(direction[k]) < 1e-12:
            if abs(origin[k]) > half[k]:
                return None
            continue
        t1, t2 = (-half[k] - origin[k]) / direction[k], (half[k] - origin[k]) / direction[k]
        lo, hi = max(lo, min(t1, t2)), min(hi, max(t1, t2))
    return (float(lo), float(hi)) if lo <= hi else None


def _boxes(scene: Scene, T_world: Lookup) -> list[tuple[str, np.ndarray, tuple[float, float, float]]]:
    boxes = [(TABLE_PLACE, scene.table.pose.matrix(), scene.table.size)]
    boxes += [(f.name, f.pose.matrix(), f.size) for f in scene.fixtures]
    boxes += [(b.name, b.pose.matrix() if T_world is None else T_world(b.name), b.size) for b in scene.blocks]
    return boxes


def spans_at(scene: Scene, x: float, y: float, T_world: Lookup = None) -> list[tuple[str, float, float]]:
    """(name, bottom z, top z) of every support box the vertical line through (x, y) crosses."""
    out = []
    for name, T, size in _boxes(scene, T_world):
        span = vertical_span(T, size, x, y)
        if span is not None:
            out.append((name, span[0], span[1]))
    return out


def support_under(scene: Scene, x: float, y: float, below_z: float = np.inf,
                  T_world: Lookup = None) -> Support | None:
    """The highest support top over (x, y) at or below ``below_z``; ``None`` if none is."""
    tops = [(top, name) for name, _, top in spans_at(scene, x, y, T_world) if top <= below_z + SUPPORT_TOLERANCE]
    if not tops:
        return None
    z, name = max(tops)
    return Support(name, z)


def region_support(scene: Scene, place: PlaceSpec, T_world: Lookup = None) -> Support | None:
    """What an object put down in ``place`` stands on: the highest support top under the
    region's centre that is not above the region's top (``None``: nothing is)."""
    top = place.center[2] + place.size[2] / 2
    return support_under(scene, place.center[0], place.center[1], top, T_world)
