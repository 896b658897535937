"""End-of-run metrics read off the world and the recorded trajectory.

- ``joint_limit_violations``: control steps at which some joint was outside its
  range by more than ``LIMIT_SLACK`` rad.
- ``screw_depth_m``: tip depth below the entry of the hole each screw sits in
  (``None`` for a screw in no hole); ``screw_axis_error_deg``: angle between
  the screw's axis and that hole's axis.
- ``tool_offset_from_place_m``: horizontal distance of each tool's tip from the
  centre of the place region it rests in (``None`` when it rests in none).
- ``real_time_factor``: simulated seconds per wall-clock second of execution.
"""

from __future__ import annotations

import math

from typing import TYPE_CHECKING

import numpy as np

from tooluse.perception import screw_alignment

if TYPE_CHECKING:
    from tooluse.execution.report import Metrics
    from tooluse.sim import SimWorld

__all__ = ["final_metrics", "LIMIT_SLACK"]

LIMIT_SLACK = 1e-6  # rad


def final_metrics(metrics: Metrics, world: SimWorld, arrays: dict[str, np.ndarray] | None) -> None:
    scene = world.scene
    snap = world.snapshot()
    for s in scene.screws:
        hole = world.seated_in.get(s.name)
        if hole is None:
            metrics.screw_depth_m[s.name] = None
            metrics.screw_axis_error_deg[s.name] = None
            continue
        angle, _, depth = screw_alignment(snap, s, scene.hole(hole))
        metrics.screw_depth_m[s.name] = depth
        metrics.screw_axis_error_deg[s.name] = math.degrees(angle)
    for t in scene.tools:
        tip = snap.poses[t.name][:3, 3]
        offset = None
        if t.name != snap.held:
            for p in scene.places:
                if p.contains(tip):
                    offset = float(np.hypot(tip[0] - p.center[0], tip[1] - p.center[1]))
        metrics.tool_offset_from_place_m[t.name] = offset
    if arrays is not None:
        q = arrays["q"]
        lo, hi = world.arm.lower, world.arm.upper
        bad = (q < lo - LIMIT_SLACK) | (q > hi + LIMIT_SLACK)
        metrics.joint_limit_violations = int(bad.any(axis=1).sum())
        metrics.control_steps = len(q) - 1
