"""Overlap at the start: screws, tools, blocks, fixtures and the table, as oriented boxes
around their shapes, may touch but not interpenetrate by more than :data:`OVERLAP_TOLERANCE`
(a screw standing in its hole does not count, nor do two fixtures: a shelf may be built of
overlapping boxes). One of the load-time checks of :mod:`tooluse.scene.checks`.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from tooluse.errors import SceneError
from tooluse.scene.specs import TABLE_PLACE, Scene

__all__ = ["check_overlaps", "penetration", "OVERLAP_TOLERANCE"]

OVERLAP_TOLERANCE = 1e-3  # m: deeper interpenetration at the start is an error


class _Box(NamedTuple):
    """An oriented box: centre, rotation (columns are its axes), half extents."""

    name: str
    key: str
    centre: np.ndarray
    R: np.ndarray
    half: np.ndarray


def _box(name: str, key: str, T: np.ndarray, z0: float, z1: float, rx: float, ry: float) -> _Box:
    """The box from ``z0`` to ``z1`` along a frame's z, ``rx``/``ry`` half wide."""
    centre = T[:3, :3] @ np.array([0.0, 0.0, (z0 + z1) / 2]) + T[:3, 3]
    return _Box(name, key, centre, T[:3, :3], np.array([rx, ry, (z1 - z0) / 2]))


def _boxes(scene: Scene) -> list[_Box]:
    t = scene.table
    boxes = [_box(TABLE_PLACE, "table", t.pose.matrix() @ _shift(-t.size[2] / 2), 0, t.size[2], t.size[0] / 2, t.size[1] / 2)]
    for i, b in enumerate(scene.blocks):
        boxes.append(_box(b.name, f"block[{i}].xyz", b.pose.matrix() @ _shift(-b.size[2] / 2),
                          0, b.size[2], b.size[0] / 2, b.size[1] / 2))
    for i, f in enumerate(scene.fixtures):
        boxes.append(_box(f.name, f"fixture[{i}].xyz", f.pose.matrix() @ _shift(-f.size[2] / 2),
                          0, f.size[2], f.size[0] / 2, f.size[1] / 2))
    for i, s in enumerate(scene.screws):
        T = s.pose.matrix()
        boxes.append(_box(s.name, f"screw[{i}].xyz", T, 0, s.length, s.radius, s.radius))
        boxes.append(_box(s.name, f"screw[{i}].xyz", T, s.length, s.length + s.head_height,
                          s.head_radius, s.head_radius))
    for i, tool in enumerate(scene.tools):
        T = tool.pose.matrix()
        L = tool.shaft_length
        boxes.append(_box(tool.name, f"tool[{i}].xyz", T, 0, L, tool.shaft_radius, tool.shaft_radius))
        boxes.append(_box(tool.name, f"tool[{i}].xyz", T, L, L + tool.handle_length,
                          tool.handle_radius, tool.handle_radius))
    return boxes


def _shift(z: float) -> np.ndarray:
    T = np.eye(4)
    T[2, 3] = z
    return T


def penetration(a: _Box, b: _Box) -> float:
    """How deep two oriented boxes interpenetrate (m), by the separating-axis test: the
    smallest overlap over the 15 candidate axes (0 or less: they are apart or touch)."""
    axes = [a.R[:, k] for k in range(3)] + [b.R[:, k] for k in range(3)]
    axes += [np.cross(a.R[:, i], b.R[:, j]) for i in range(3) for j in range(3)]
    d = b.centre - a.centre
    depth = np.inf
    for axis in axes:
        n = float(np.linalg.norm(axis))
        if n < 1e-9:
            continue
        u = axis / n
        ra = float(np.abs(a.R.T @ u) @ a.half)
        rb = float(np.abs(b.R.T @ u) @ b.half)
        depth = min(depth, ra + rb - abs(float(d @ u)))
        if depth <= 0:
            return depth
    return depth


def _in_hole(scene: Scene, screw: str, block: str) -> bool:
    """The screw stands in one of the block's holes (axis along the hole, shaft inside)."""
    s = scene.screw(screw)
    b = scene.block(block)
    T_screw = s.pose.matrix()
    for h in b.holes:
        T_hole = b.pose.matrix() @ h.T_block_hole()
        axis = T_hole[:3, 2]
        rel = T_screw[:3, 3] - T_hole[:3, 3]
        along = float(rel @ axis)
        radial = float(np.linalg.norm(rel - along * axis))
        if float(T_screw[:3, 2] @ -axis) > 0.999 and radial <= h.radius and -s.length <= along <= h.depth:
            return True
    return False


def check_overlaps(scene: Scene, file: str) -> None:
    boxes = _boxes(scene)
    blocks = {b.name for b in scene.blocks}
    screws = {s.name for s in scene.screws}
    fixtures = {f.name for f in scene.fixtures}
    # broad phase: world-axis bounding boxes that overlap by more than the tolerance
    centres = np.array([b.centre for b in boxes])
    reach = np.array([np.abs(b.R) @ b.half for b in boxes])
    gap = np.abs(centres[:, None, :] - centres[None, :, :]) - (reach[:, None, :] + reach[None, :, :])
    candidates = np.argwhere(np.triu(np.all(gap < -OVERLAP_TOLERANCE, axis=2), k=1))
    for i, j in candidates.tolist():
        a, b = boxes[i], boxes[j]
        if a.name == b.name:
            continue
        depth = penetration(a, b)
        if depth <= OVERLAP_TOLERANCE:
            continue
        pair = {a.name, b.name}
        if pair <= fixtures:  # static boxes may overlap: parts of one shelf or frame
            continue
        if len(pair & screws) == 1 and len(pair & blocks) == 1 and _in_hole(
            scene, *(sorted(pair & screws) + sorted(pair & blocks))
        ):
            continue
        # name the object that was placed (a screw or tool), then a fixture, a block, the table last
        first, second = sorted((a, b), key=lambda x: (x.name == TABLE_PLACE, x.name in blocks, x.name in fixtures))
        where = "the table" if second.name == TABLE_PLACE else f"'{second.name}'"
        hint = " (a fixture's xyz is its box's centre)" if first.name in fixtures else ""
        raise SceneError(
            file, first.key,
            f"'{first.name}' overlaps {where} by {depth * 1000:.1f} mm at the start "
            f"(allowed: {OVERLAP_TOLERANCE * 1000:g} mm){hint}",
        )
