"""What the world is at one instant, as plain values: the seam between simulator and perception.

:class:`tooluse.sim.SimWorld` produces a :class:`Snapshot`; :mod:`tooluse.perception`
reads facts off it. Both use the alignment geometry below (the simulator to decide
whether a released screw is caught by its hole, perception for ``(aligned s h)``),
so this module depends on neither: numpy and the scene's frozen specs only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from tooluse.scene import HoleSpec, ScrewSpec

__all__ = ["Snapshot", "T_world_hole", "screw_alignment", "axis_angle", "stands_in"]


@dataclass(frozen=True)
class Snapshot:
    """What perception reads: poses, the hand's weld, the screws on screw joints."""

    time: float
    poses: dict[str, np.ndarray]  # object name -> T_world_object (screws and tools)
    blocks: dict[str, np.ndarray]  # block name -> T_world_block
    T_world_tcp: np.ndarray
    held: str | None
    tool_welds: frozenset[tuple[str, str]] = field(default_factory=frozenset)
    obstacles: dict[str, np.ndarray] = field(default_factory=dict)  # name -> centre (world)


def axis_angle(a: np.ndarray, b: np.ndarray) -> float:
    """The angle (rad) between two vectors."""
    c = float(np.clip(a @ b / (np.linalg.norm(a) * np.linalg.norm(b)), -1.0, 1.0))
    return math.acos(c)


def T_world_hole(snap: Snapshot, hole: HoleSpec) -> np.ndarray:
    return snap.blocks[hole.block] @ hole.T_block_hole()


def screw_alignment(snap: Snapshot, screw: ScrewSpec, hole: HoleSpec) -> tuple[float, float, float]:
    """(axis angle rad, radial offset m, depth m) of a screw relative to a hole."""
    T_s, T_h = snap.poses[screw.name], T_world_hole(snap, hole)
    into = -T_s[:3, 2]  # from head to tip
    d = T_s[:3, 3] - T_h[:3, 3]
    depth = float(d @ T_h[:3, 2])
    radial = float(np.linalg.norm(d - depth * T_h[:3, 2]))
    return axis_angle(into, T_h[:3, 2]), radial, depth


def stands_in(
    snap: Snapshot, screw: ScrewSpec, hole: HoleSpec,
    angle_tol: float, radial_tol: float, min_depth: float, depth_margin: float,
) -> bool:
    """Whether the screw stands in the hole: its axis within ``angle_tol`` of the hole's,
    its tip within ``radial_tol`` of the hole axis, at least ``min_depth`` inside the
    entry and at most ``depth_margin`` past the bottom."""
    angle, radial, depth = screw_alignment(snap, screw, hole)
    return angle <= angle_tol and radial <= radial_tol and min_depth <= depth <= hole.depth + depth_margin
