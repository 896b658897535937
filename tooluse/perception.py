"""World -> symbolic facts, read off the simulated geometry.

Perception sees a :class:`Snapshot` (object poses, which object is welded to
the hand, which screws sit on a screw joint) and the scene's static
properties (shapes, drives). It never reads the scene's initial poses. The
tolerances below are the documented meaning of each predicate:

- ``(holding o)``: ``o`` is welded to the hand. ``(handempty)``: nothing is.
- ``(at o p)``: ``o`` is not held, not in a hole, and its frame origin (a
  screw's tip, a tool's tip) lies in the box region ``p``; ``p`` is ``table``
  (the table top up to ``TABLE_REGION_HEIGHT``, or the top of a fixture or a block up
  to as high, tooluse.scene.supports) when it lies in no named place.
- ``(aligned s h)``: the screw's axis is within ``ALIGN_ANGLE_TOL`` of the
  hole's axis, its tip within ``ALIGN_RADIAL_TOL`` of the axis, and the tip
  at least ``ENTRY_MIN_DEPTH`` inside the entry (and not past the bottom).
- ``(occupied h)``: some screw is aligned in ``h``.
- ``(inserted s)``: the hand holds ``s`` and it is aligned in some hole.
- ``(screwed s h)``: aligned, and the tip depth is within ``SEATED_TOL`` of
  the hole's seated depth or deeper.
- ``(engaged t s)``: the tool's tip is within ``ENGAGE_DIST_TOL`` of the screw
  head's socket point and the two axes agree within ``ENGAGE_ANGLE_TOL``.
- ``(in-use t)``: ``t`` is engaged with some screw.
- ``(clear p)``: no loose object rests in the region ``p`` (a named place, or the table surface) and no obstacle's
  centre lies in it.
- ``(fits t s)``: static: the screw's drive is among the tool's ``fits``.
"""

from __future__ import annotations

import math

import numpy as np

from tooluse.atoms import Atom
from tooluse.scene import TABLE_REGION_HEIGHT, HoleSpec, Scene, ScrewSpec, ToolSpec
from tooluse.scene.supports import RESTING_TOLERANCE, support_under
from tooluse.snapshot import Snapshot, T_world_hole, axis_angle, screw_alignment, stands_in

__all__ = [
    "Snapshot",
    "perceive",
    "screw_depth",
    "screw_alignment",
    "is_aligned",
    "T_world_hole",
    "tool_engagement",
    "ALIGN_ANGLE_TOL",
    "ALIGN_RADIAL_TOL",
    "ENTRY_MIN_DEPTH",
    "SEATED_TOL",
    "ENGAGE_DIST_TOL",
    "ENGAGE_ANGLE_TOL",
]

ALIGN_ANGLE_TOL = math.radians(1.0)  # rad: screw axis vs hole axis
ALIGN_RADIAL_TOL = 0.5e-3  # m: screw tip distance from the hole axis
ENTRY_MIN_DEPTH = 0.5e-3  # m: the tip must be at least this far inside the entry
SEATED_TOL = 0.5e-3  # m: seated when depth >= seated_depth - SEATED_TOL
ENGAGE_DIST_TOL = 1.0e-3  # m: tool tip to screw head socket
ENGAGE_ANGLE_TOL = math.radians(2.0)  # rad: tool axis vs screw axis
RESTING_TOL = RESTING_TOLERANCE  # m: a support top this far above an object's origin still carries it


def screw_depth(snap: Snapshot, screw: ScrewSpec, hole: HoleSpec) -> float:
    """Depth of the screw tip below the hole's entry, along the hole axis (m)."""
    T_h = T_world_hole(snap, hole)
    return float((snap.poses[screw.name][:3, 3] - T_h[:3, 3]) @ T_h[:3, 2])


def is_aligned(snap: Snapshot, screw: ScrewSpec, hole: HoleSpec) -> bool:
    return stands_in(snap, screw, hole, ALIGN_ANGLE_TOL, ALIGN_RADIAL_TOL, ENTRY_MIN_DEPTH, SEATED_TOL)


def tool_engagement(snap: Snapshot, tool: ToolSpec, screw: ScrewSpec) -> tuple[float, float]:
    """(distance m, axis angle rad) between the tool tip and the screw head socket."""
    T_tip = snap.poses[tool.name] @ tool.T_tool_tip()
    T_head = snap.poses[screw.name] @ screw.T_screw_head()
    dist = float(np.linalg.norm(T_tip[:3, 3] - T_head[:3, 3]))
    return dist, axis_angle(T_tip[:3, 2], -T_head[:3, 2])


def on_support(snap: Snapshot, scene: Scene, p: np.ndarray) -> bool:
    """Whether the point ``p`` lies on the top of a fixture (a stand, a shelf board) or a block
    (a screw left standing beside a hole), at most ``TABLE_REGION_HEIGHT`` above it: loose
    there, as on the table top. A block's top is taken where the block is now."""
    if not scene.fixtures and not scene.blocks:
        return False
    under = support_under(scene, float(p[0]), float(p[1]), float(p[2]) + RESTING_TOL, snap.blocks.__getitem__)
    return under is not None and float(p[2]) - under.z <= TABLE_REGION_HEIGHT


def perceive(snap: Snapshot, scene: Scene) -> frozenset[Atom]:
    """All true facts of the domain's predicates in this snapshot."""
    facts: set[Atom] = set()
    if snap.held is None:
        facts.add(("handempty",))
    else:
        facts.add(("holding", snap.held))
    in_hole: set[str] = set()
    for screw in scene.screws:
        for hole in scene.holes:
            if is_aligned(snap, screw, hole):
                facts.add(("aligned", screw.name, hole.name))
                facts.add(("occupied", hole.name))
                in_hole.add(screw.name)
                if snap.held == screw.name:
                    facts.add(("inserted", screw.name))
                if screw_depth(snap, screw, hole) >= hole.seated_depth - SEATED_TOL:
                    facts.add(("screwed", screw.name, hole.name))
    for tool in scene.tools:
        for screw in scene.screws:
            if screw.drive in tool.fits:
                facts.add(("fits", tool.name, screw.name))
            dist, angle = tool_engagement(snap, tool, screw)
            if dist <= ENGAGE_DIST_TOL and angle <= ENGAGE_ANGLE_TOL:
                facts.add(("engaged", tool.name, screw.name))
                facts.add(("in-use", tool.name))
    occupied_places: set[str] = set()
    for name, T in snap.poses.items():
        if name == snap.held or name in in_hole:
            continue
        inside = [p.name for p in scene.places if p.contains(T[:3, 3])]
        if not inside and (scene.table_place.contains(T[:3, 3]) or on_support(snap, scene, T[:3, 3])):
            inside = [scene.table_place.name]
        for place_name in inside:
            facts.add(("at", name, place_name))
            occupied_places.add(place_name)
    for place in (*scene.places, scene.table_place):  # (the table too: `pick` may clear it)
        if place.name in occupied_places:
            continue
        if not any(place.contains(c) for c in snap.obstacles.values()):
            facts.add(("clear", place.name))
    return frozenset(facts)
