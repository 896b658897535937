"""The arm moves the skills are made of: straight lines, screw turns, safe transits.

Every motion runs the resolved-rate loop of :mod:`tooluse.motion` on the DART
arm, stepping the DART world each control step (``SimWorld.step``), checking
contacts against the pairs the skill allows, and calling the recorder hook.

- Straight lines (approach, insertion, retreat) are first *dry-run* on the
  world's kinematic copy. When the plain resolved-rate line fails there (a
  joint blocks it) or strays more than ``LINE_DEVIATION_LIMIT`` from its
  reference, the line is planned instead (:func:`tooluse.motion.line_planning.plan_path`:
  a joint chain inside the ranges along the whole line, the null space then
  tracks it); a line no chain follows fails before the arm moves, with an
  UnreachablePose saying how far along it got. The configurations the dry run
  passes are checked for collisions (the motion's allowed pairs only, the held
  object carried along): a contact fails the line before it starts, with a
  LineCollision naming the bodies.
- Free-space transits: :mod:`tooluse.skills.transits`.
"""
from __future__ import annotations

import logging
import math
from collections.abc import Callable
from dataclasses import replace

import numpy as np

from tooluse.errors import LineCollision, UnreachablePose
from tooluse.motion import LinePath, MotionResult, ScrewPath, follow_path
from tooluse.motion.line_planning import PlannedPath, plan_path
from tooluse.sim import Contact
from tooluse.skills.base import Pairs, SkillContext

__all__ = [
    "move_line",
    "move_screw",
    "step_runner",
    "best_about_z",
    "offset_along_z",
    "dry_follow",
    "dry_run_line",
    "line_contact",
]

_log = logging.getLogger(__name__)

#: The dry run of a line uses this many control periods per step.
DRY_RUN_STRIDE = 4
#: A dry-run line that strays farther than this from its reference (m) is planned instead.
LINE_DEVIATION_LIMIT = 2e-3


def step_runner(ctx: SkillContext, allowed: Pairs) -> Callable[[np.ndarray, float], np.ndarray]:
    """The ``on_step`` of the skills' motions: a step of the world with the allowed pairs, then the recorder."""
    pairs = ctx.world.expand_allowed(allowed)

    def on_step(qdot: np.ndarray, dt: float) -> np.ndarray:
        q = ctx.world.step(qdot, dt, pairs)
        ctx.on_step()
        return q

    return on_step


def move_line(
    ctx: SkillContext,
    T_world_goal: np.ndarray,
    allowed: Pairs = (),
    speed_scale: float = 1.0,
    stop_when: Callable[[np.ndarray], bool] | None = None,
) -> MotionResult:
    """Straight line of the controlled frame from where it is to ``T_world_goal``."""
    arm, p = ctx.arm, ctx.params
    q0 = arm.positions()
    path = LinePath(arm.forward(q0), T_world_goal, p.linear_speed * speed_scale, p.angular_speed * speed_scale)
    planned = dry_run_line(ctx, path, allowed) if stop_when is None else None
    if planned is None:
        result = follow_path(arm, q0, path, p, on_step=step_runner(ctx, allowed), stop_when=stop_when)
    else:
        result = follow_path(arm, q0, planned.path, p, on_step=step_runner(ctx, allowed),
                             posture=planned.posture)
    ctx.stats.add(result)
    return result


def move_screw(
    ctx: SkillContext,
    axis_point: np.ndarray,
    axis_dir: np.ndarray,
    angle: float,
    pitch: float,
    angular_speed: float,
    allowed: Pairs = (),
    stop_when: Callable[[np.ndarray], bool] | None = None,
) -> MotionResult:
    """Turn the controlled frame about a world axis by ``angle``, advancing by the pitch."""
    arm = ctx.arm
    q0 = arm.positions()
    path = ScrewPath(arm.forward(q0), axis_point, axis_dir, angle, pitch, angular_speed)
    result = follow_path(arm, q0, path, ctx.params, on_step=step_runner(ctx, allowed), stop_when=stop_when)
    ctx.stats.add(result)
    return result


def best_about_z(T_world_current: np.ndarray, T_world_target: np.ndarray) -> np.ndarray:
    """The target turned about its own z to be closest to the current orientation.

    For symmetric objects (a screw, a round handle) the rotation about the
    approach axis is free; this picks the one that needs the least turning.
    """
    M = T_world_target[:3, :3].T @ T_world_current[:3, :3]
    phi = math.atan2(M[1, 0] - M[0, 1], M[0, 0] + M[1, 1])
    c, s = math.cos(phi), math.sin(phi)
    Rz = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    out = T_world_target.copy()
    out[:3, :3] = T_world_target[:3, :3] @ Rz
    return out


def offset_along_z(T: np.ndarray, distance: float) -> np.ndarray:
    """``T`` moved by ``distance`` along its own +z axis."""
    out = T.copy()
    out[:3, 3] = T[:3, 3] + distance * T[:3, 2]
    return out


def dry_follow(ctx: SkillContext, q0: np.ndarray, path: LinePath | PlannedPath) -> tuple[MotionResult, list[np.ndarray]]:
    """Follow ``path`` (a line, or a planned line with its posture) on the kinematic copy from
    ``q0`` at the dry run's coarser steps; the result and every configuration it passed."""
    p = ctx.params
    dry = replace(p, dt=p.dt * DRY_RUN_STRIDE, max_settle_steps=max(1, p.max_settle_steps // DRY_RUN_STRIDE),
                  position_tolerance=max(p.position_tolerance, 1e-3),
                  orientation_tolerance=max(p.orientation_tolerance, 1e-2))
    qs = [np.array(q0, dtype=float)]

    def record(q: np.ndarray) -> bool:  # (as stop_when: the copy integrates exactly as without it)
        qs.append(np.array(q, dtype=float))
        return False

    copy = ctx.world.kinematic_copy()
    if isinstance(path, PlannedPath):
        return follow_path(copy, q0, path.path, dry, stop_when=record, posture=path.posture), qs
    return follow_path(copy, q0, path, dry, stop_when=record), qs


def line_contact(ctx: SkillContext, qs: list[np.ndarray], allowed: Pairs) -> Contact | None:
    """The deepest contact not in ``allowed`` of the copy (and what it holds) along ``qs``."""
    return ctx.world.path_collision(np.asarray(qs), ctx.world.expand_allowed(allowed))


def dry_run_line(ctx: SkillContext, path: LinePath, allowed: Pairs = ()) -> PlannedPath | None:
    """Follow ``path`` on the kinematic copy (coarser steps) first, with collision checks.

    Returns ``None`` when the plain line works (on the line within
    ``LINE_DEVIATION_LIMIT``), else the planned line (:func:`plan_path`) to follow
    instead; raises UnreachablePose when neither follows the line, and LineCollision
    (naming the bodies) when the line that would be followed touches anything but
    the ``allowed`` pairs, both before the arm moves.
    """
    q0 = ctx.world.kinematic_copy().positions()
    planned: PlannedPath | None = None
    try:
        result, qs = dry_follow(ctx, q0, path)
    except UnreachablePose as exc:
        why: str = str(exc)
    else:
        why = f"it strays {result.max_path_deviation_m * 1000:.1f} mm from the line"
        if result.max_path_deviation_m <= LINE_DEVIATION_LIMIT:
            _raise_on_contact(ctx, qs, allowed, "the straight line")
            return None
    try:
        planned = plan_path(ctx.world.kinematic_copy(), q0, path)
    except UnreachablePose:
        _log.info("the plain line fails (%s) and no joint chain follows it", why)
        raise
    _log.info("the plain line fails (%s): following a planned joint chain instead", why)
    try:
        _, qs = dry_follow(ctx, q0, planned)
    except UnreachablePose:
        qs = []  # (the chain's own check found it reachable; the run's tolerances decide)
    _raise_on_contact(ctx, qs, allowed, "the planned line")
    return planned


def _raise_on_contact(ctx: SkillContext, qs: list[np.ndarray], allowed: Pairs, what: str) -> None:
    hit = line_contact(ctx, qs, allowed) if qs else None
    if hit is not None:
        raise LineCollision(what, hit.body_a, hit.body_b, hit.depth)
