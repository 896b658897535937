"""The arm's free-space transits (used by the skills to reach their approach poses).

- Free-space transits go in joint space: goal selection
  (:func:`tooluse.motion.solve_ik`, seeded at the current joints) gives several
  configurations, the cheapest first. When the straight joint path to the
  cheapest is free on the kinematic copy, a quintic joint move (speed-limited,
  zero velocity and acceleration at both ends) executes it. Otherwise OMPL's
  RRTConnect (:func:`tooluse.transit.plan_transit`) plans on the kinematic copy
  (arm, hand and held object, the skill's allowed pairs) to any of the
  configurations, shortcuts the path, and the arm follows it with a rest-to-rest
  time law within the speed and acceleration limits
  (:func:`tooluse.motion.follow_joint_reference`). Only when no configuration is
  found or OMPL finds no path does the transit lift to the safe height, cross
  over and go down in straight lines (the last resort). Each transit is recorded
  (:class:`tooluse.outputs.TransitRecord`: planner, planning time, length).
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import replace

import numpy as np

from tooluse.errors import NoTransitPath
from tooluse.motion import JointReference, follow_joint_reference, move_joints
from tooluse.motion.ik import IKParams, solve_ik
from tooluse.motion.joint_moves import PLAN_VELOCITY_FRACTION
from tooluse.skills.base import Pairs, SkillContext, TransitRecord
from tooluse.skills.moves import move_line, step_runner
from tooluse.transit import TransitPlan, plan_transit, time_parametrize
from tooluse.transit.ompl_planner import OMPL_SEED

__all__ = ["TRANSIT_IK", "TRANSIT_PADDING", "joint_transit", "transit_to", "within_padding"]

_log = logging.getLogger(__name__)


#: Joint-space transits are checked for collisions every this many radians (max norm).
TRANSIT_CHECK_STEP = 0.01
#: Goal selection for transits: up to 3 solutions, the cheapest (far from limits, near q).
TRANSIT_IK = IKParams(min_solutions=3, max_attempts=60)
#: OMPL transits: planning budget per try (s).
TRANSIT_TIME_LIMIT = 2.0
#: Independent RRTConnect runs per plan, the shortest shortcut path kept: one, and more
#: (up to this many) while the best is longer than ``TRANSIT_DETOUR`` × the straight distance.
TRANSIT_ATTEMPTS = 3
TRANSIT_DETOUR = 1.5
#: RRTConnect's longest edge (rad, L2): short edges keep the paths near the straight line.
TRANSIT_MAX_STEP = 0.25
#: Planned transits keep the arm's and hand's shapes this far (m) from everything else
#: (``path_collision(padding=...)``, kinematic worlds): the shortcut paths hug obstacles.
TRANSIT_PADDING = 0.01
#: (padding m, edge resolution rad L2) OMPL plans with, in order. Padded: between checked
#: states a body point moves at most ``resolution/2 · ‖R‖₂`` (R_j: its distance from joint
#: j's axis, ‖R‖₂ < 1.5 m for these arms), 7.5 mm at 0.01 rad, less than the padding, so
#: the true shapes stay clear between them too (pairs within the padding at the start or a
#: goal are checked unpadded). Unpadded (physics worlds, or no padded path found): the path
#: must also be free when checked every ``TRANSIT_FINE_CHECK``; when the 0.02 rad paths all
#: touch between their states (they hug obstacles), edges checked every 0.005 rad.
TRANSIT_TRIES = ((TRANSIT_PADDING, 0.01), (0.0, 0.02), (0.0, 0.005))
#: Unpadded plans are checked at states this far apart (rad, L2) before the arm moves (a
#: contact found nowhere is then at most ``TRANSIT_FINE_CHECK/2 · ‖R‖₂`` ≈ 1.5 mm deep).
TRANSIT_FINE_CHECK = 0.002
_MAX_NEAR_PAIRS = 20
#: A pair within the padding at the start or a goal is checked unpadded only within this
#: joint distance (rad, L2) of that end; such plans also get the fine check.
TRANSIT_END_RADIUS = 0.15
#: The arm models carry no acceleration limits (URDF has none): a planned transit lets
#: each joint reach its speed limit in this many seconds.
TRANSIT_RAMP_S = 0.25


def _path_free(ctx: SkillContext, waypoints: np.ndarray, pairs: frozenset[frozenset[str]], step: float) -> bool:
    """Every configuration on the straight segments, at most ``step`` apart (rad, L2), is free."""
    for a, b in zip(waypoints, waypoints[1:]):
        n = max(2, math.ceil(float(np.linalg.norm(b - a)) / step) + 1)
        if ctx.world.path_collision(a + np.linspace(0.0, 1.0, n)[:, None] * (b - a), pairs) is not None:
            return False
    return True


def _shortest_plan(q0: np.ndarray, goals: tuple[np.ndarray, ...], lower: np.ndarray, upper: np.ndarray,
                   is_valid: Callable[[np.ndarray], bool], resolution: float,
                   accept: Callable[[TransitPlan], bool]) -> TransitPlan:
    """One RRTConnect plan, and more while the best one detours (see ``TRANSIT_DETOUR``) or
    ``accept`` refuses it (a contact between its checked states): each run with its own seed,
    so a refused path is not planned again."""
    straight = min(float(np.linalg.norm(g - q0)) for g in goals)
    best: TransitPlan | None = None
    t0 = time.perf_counter()
    for attempt in range(TRANSIT_ATTEMPTS):
        try:
            plan = plan_transit(q0, list(goals), lower, upper, is_valid, time_limit=TRANSIT_TIME_LIMIT,
                                resolution=resolution, max_step=TRANSIT_MAX_STEP, seed=OMPL_SEED + attempt)
        except NoTransitPath:
            if best is None and attempt == 0:
                raise
            break
        if not accept(plan):
            _log.info("unpadded transit touches between its checked states")
            if plan.planner == "straight joint segment":  # (the same for every seed)
                break
            continue
        if best is None or plan.length < best.length:
            best = plan
        if best.length <= TRANSIT_DETOUR * straight:
            break
    if best is None:
        raise NoTransitPath("OMPL RRTConnect", "the unpadded path touches between its checked states",
                            TRANSIT_TIME_LIMIT)
    return replace(best, planning_time_s=time.perf_counter() - t0)


def within_padding(ctx: SkillContext, qs: list[np.ndarray], pairs: frozenset[frozenset[str]],
                    padding: float) -> frozenset[frozenset[str]]:
    """The body pairs whose padded shapes touch at any of ``qs`` (true contacts excluded)."""
    near: set[frozenset[str]] = set()
    for q in qs:
        for _ in range(_MAX_NEAR_PAIRS):
            c = ctx.world.path_collision([q], pairs, padding, frozenset(near))
            if c is None or c.depth > 0.0:
                break
            near.add(frozenset((c.body_a, c.body_b)))
    return frozenset(near)


def _plan_around(ctx: SkillContext, q0: np.ndarray, goals: tuple[np.ndarray, ...],
                 pairs: frozenset[frozenset[str]]) -> TransitPlan:
    """OMPL's plan from ``q0`` to one of ``goals``: padded if it can be, else fine-checked."""
    world = ctx.world
    copy = world.kinematic_copy()
    error: NoTransitPath | None = None
    for padding, resolution in TRANSIT_TRIES:
        if padding > 0.0 and not getattr(world, "can_pad", False):
            continue
        # pairs already within the padding at the start or a goal (the approach poses are
        # near what the skills touch) are checked unpadded near that end only
        ends = [(q, within_padding(ctx, [q], pairs, padding)) for q in (q0, *goals)] if padding > 0.0 else []
        ends = [(q, near) for q, near in ends if near]

        def is_valid(q: np.ndarray, padding: float = padding,
                     ends: list[tuple[np.ndarray, frozenset[frozenset[str]]]] = ends) -> bool:
            near = frozenset().union(*(n for e, n in ends if float(np.linalg.norm(q - e)) <= TRANSIT_END_RADIUS))
            return world.path_collision([q], pairs, padding, near) is None

        # the padding grows the arm and hand, not a held object: a plan carrying one is
        # fine-checked too (its far end sweeps more than the padding between checked states)
        # (and then at the control steps the arm will take: a graze can be thinner than the
        # fine check's spacing)
        def accept(plan: TransitPlan, fine: bool = padding == 0.0 or bool(ends) or world.held is not None) -> bool:
            return not fine or (_path_free(ctx, plan.waypoints, pairs, TRANSIT_FINE_CHECK) and world.path_collision(
                _dry_joint_move(ctx, q0, _timed(ctx, plan.waypoints)), pairs) is None)

        try:
            return _shortest_plan(q0, goals, copy.lower, copy.upper, is_valid, resolution, accept)
        except NoTransitPath as exc:
            _log.info("transit with %.3g m padding: %s", padding, exc.reason)
            error = exc
    raise error or NoTransitPath("OMPL RRTConnect", "no planning tried", TRANSIT_TIME_LIMIT)


def _timed(ctx: SkillContext, waypoints: np.ndarray) -> JointReference:
    """The planned path's time law (rest to rest per segment, within the speed limits)."""
    vmax = np.asarray(ctx.world.kinematic_copy().velocity_limits, dtype=float)
    return time_parametrize(waypoints, vmax, vmax / TRANSIT_RAMP_S, fraction=PLAN_VELOCITY_FRACTION)


def _dry_joint_move(ctx: SkillContext, q0: np.ndarray, goal: np.ndarray | JointReference) -> list[np.ndarray]:
    """The configurations the joint move from ``q0`` passes (the quintic to the configuration
    ``goal``, or the timed reference ``goal``), one per control step, found on the kinematic
    copy (in a kinematic world the executed ones, bit for bit)."""
    qs = [np.array(q0, dtype=float)]

    def record(q: np.ndarray) -> bool:
        qs.append(np.array(q, dtype=float))
        return False

    copy = ctx.world.kinematic_copy()
    if isinstance(goal, np.ndarray):
        move_joints(copy, q0, goal, ctx.params, stop_when=record)
    else:
        follow_joint_reference(copy, q0, goal, ctx.params, stop_when=record)
    return qs


def joint_transit(ctx: SkillContext, T_world_goal: np.ndarray, allowed: Pairs = ()) -> TransitRecord | None:
    """Go to ``T_world_goal`` in joint space along a collision-free joint path (None: none found).

    The straight joint path to the cheapest IK solution when it is free (a quintic
    move), else an OMPL path to any of the solutions, followed with a rest-to-rest
    time law within the speed and acceleration limits.
    """
    world = ctx.world
    t0 = time.perf_counter()
    copy = world.kinematic_copy()
    q0 = ctx.q()
    ik = solve_ik(copy, T_world_goal, q0, TRANSIT_IK)
    if not ik.success:
        _log.info("joint transit: no IK solution (closest %.3g m, %.3g rad off)", ik.position_error_m,
                  ik.orientation_error_rad)
        return None
    delta = ik.q - q0
    n = max(2, math.ceil(float(np.abs(delta).max()) / TRANSIT_CHECK_STEP) + 1)
    qs = q0 + np.linspace(0.0, 1.0, n)[:, None] * delta
    pairs = world.expand_allowed(allowed)
    goals = len(ik.solutions)
    # a coarse check first, then the joint move's own control steps on the copy (a held
    # object grazing an edge can touch within less than the coarse checks' spacing)
    if world.path_collision(qs, pairs) is None and world.path_collision(_dry_joint_move(ctx, q0, ik.q), pairs) is None:
        planning = time.perf_counter() - t0
        # the executing arm is asked only at the measured joints (its pose is already known
        # there after each step); the reference configurations go to the kinematic copy
        result = move_joints(ctx.arm, q0, ik.q, ctx.params, on_step=step_runner(ctx, allowed),
                             reference=world.kinematic_copy())
        record = TransitRecord("straight joint segment", planning, 0.0, float(np.linalg.norm(delta)), goals, 2)
    else:
        try:
            plan = _plan_around(ctx, q0, ik.solutions, pairs)
        except NoTransitPath as exc:
            _log.info("joint transit: %s", exc)
            return None
        planning = time.perf_counter() - t0
        timed = _timed(ctx, plan.waypoints)
        _log.info("transit: %s, %d waypoints, %.3f rad, %.2f s planning", plan.planner, len(plan.waypoints),
                  plan.length, planning)
        result = follow_joint_reference(ctx.arm, q0, timed, ctx.params, on_step=step_runner(ctx, allowed),
                                        reference=world.kinematic_copy())
        record = TransitRecord(plan.planner, planning, 0.0, plan.length, goals, len(plan.waypoints))
    ctx.stats.add(result)
    # finish on the exact pose (the joint move ends within its joint tolerance)
    move_line(ctx, T_world_goal, allowed)
    return record


@contextmanager
def _metered(ctx: SkillContext) -> Iterator[list[float]]:
    """Sum the joint path length (L2 per control step) the arm travels inside the block."""
    inner, last, total = ctx.on_step, [ctx.q()], [0.0]

    def on_step() -> None:
        q = ctx.q()
        total[0] += float(np.linalg.norm(q - last[0]))
        last[0] = q
        inner()

    ctx.on_step = on_step
    try:
        yield total
    finally:
        ctx.on_step = inner


def transit_to(ctx: SkillContext, T_world_goal: np.ndarray, allowed: Pairs = ()) -> None:
    """Go to ``T_world_goal`` through free space: in joint space (:func:`joint_transit`),
    else, as a last resort, lift straight up to the safe height, cross over, then go down.

    The safe height is ``lift_height`` above the table plus the goal's own
    height above the table, so held objects clear the blocks and the rack.
    The transit is appended to ``ctx.stats.transits``.
    """
    t0 = time.perf_counter()
    with _metered(ctx) as travelled:
        record = joint_transit(ctx, T_world_goal, allowed)
        if record is None:
            planning = time.perf_counter() - t0
            _lift_cross_lower(ctx, T_world_goal, allowed)
            record = TransitRecord("lift / cross / lower", planning, 0.0, None, 0, 0)
    ctx.stats.transits.append(replace(record, length_rad=travelled[0]))


def _lift_cross_lower(ctx: SkillContext, T_world_goal: np.ndarray, allowed: Pairs) -> None:
    ex = ctx.scene.execution
    T_now = ctx.arm.forward(ctx.arm.positions())
    safe_z = max(T_now[2, 3], T_world_goal[2, 3], ctx.scene.table.top_z + ex.lift_height)
    up = T_now.copy()
    up[2, 3] = safe_z
    if np.linalg.norm(up[:3, 3] - T_now[:3, 3]) > 1e-4:
        # contacts present before the lift (e.g. after a fault) are left behind by it
        touching = [(c.body_a, c.body_b) for c in ctx.world.collisions_now(ctx.world.expand_allowed(allowed))]
        move_line(ctx, up, [*allowed, *touching])
    over = T_world_goal.copy()
    over[2, 3] = safe_z
    move_line(ctx, over, allowed)
    move_line(ctx, T_world_goal, allowed)
