"""The free turn about a symmetric axis, chosen for clearance.

A screw's shaft when it is picked or put down, a round handle when the tool is
grasped, a hole's axis when a screw goes in: the target frame may turn freely
about its own z. Each candidate turn is *dry-run* on the kinematic copy before
the arm moves: goal selection for the approach pose (``approach`` back along
z, seeded at the current joints, as the transit does), that configuration free
of contact, and the stroke from it along z to ``depth`` past the target
(coarse resolved-rate steps, with the held object carried along), free of
every contact but the stroke's ``allowed`` pairs.

- The least-turn candidate (:func:`tooluse.skills.moves.best_about_z`) is tried
  first, with the ``MARGIN_SAMPLES`` sampled turns on either side of it (30°
  apart), and kept when none of their dry runs finds a contact: a scene where
  the least turn is clear with that margin keeps its motion exactly. (A
  candidate whose dry run cannot be judged, no configuration found or a line the
  plain loop does not follow, does not count as blocked here: execution then has
  its lift-cross-lower transit and its planned lines, as before.) The margin
  guards against what the dry run does not see: its steps are four control
  periods apart, and an object may stand turned a little from where it is
  perceived.
- Otherwise all ``TURN_SAMPLES`` turns evenly spaced from it are dry-run, and of
  those found clear the one with the largest *turn margin* wins: the angle to
  the nearest sampled turn that is not clear, i.e. how far the turn (a hand
  that slips, an object that stands turned) may be off and still clear the
  obstacle; ties go to the least turning. The margin is measured with the same
  collision checks the choice needs anyway; a metric one (an FCL distance, or
  the largest growth of the robot side that finds no contact) would cost a
  distance query with the allowed pairs filtered out at every configuration of
  every candidate.
- When no sampled turn is clear, the spacing is halved, up to ``REFINE_LEVELS`` times
  (15°, then 7.5°): only the new turns midway between the old ones are dry-run, and the
  widest clear one of the finer ring wins as above. A clear window narrower than the
  coarse spacing (clutter on both sides of the object) is found this way, and a scene
  with a clear coarse sample never pays for it.
- When no turn is clear at the finest spacing either, the least turn is kept and the motion's own
  dry run (:func:`tooluse.skills.moves.dry_run_line`) names the bodies before it
  starts.
"""

from __future__ import annotations

import logging
import math

import numpy as np

from tooluse.errors import UnreachablePose
from tooluse.motion import LinePath
from tooluse.motion.ik import solve_ik
from tooluse.skills.base import Pairs, SkillContext
from tooluse.skills.moves import best_about_z, dry_follow, line_contact, offset_along_z
from tooluse.skills.transits import TRANSIT_IK

__all__ = ["clear_about_z", "turn_verdict", "turned_about_z", "widest_clear", "TURN_SAMPLES", "MARGIN_SAMPLES", "REFINE_LEVELS"]

_log = logging.getLogger(__name__)

#: Candidate turns about the symmetric axis when the least turn is not clear (evenly spaced).
TURN_SAMPLES = 12
#: The least turn is kept when it and this many samples on either side of it are clear.
MARGIN_SAMPLES = 1
#: When no sampled turn is clear, the spacing is halved (the new turns midway between the
#: old) up to this many times: 30° apart, then 15°, then 7.5°.
REFINE_LEVELS = 2


def turned_about_z(T: np.ndarray, angle: float) -> np.ndarray:
    """``T`` turned by ``angle`` about its own z axis."""
    c, s = math.cos(angle), math.sin(angle)
    out = T.copy()
    out[:3, :3] = T[:3, :3] @ np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return out


def turn_verdict(ctx: SkillContext, T_world_target: np.ndarray, approach: float, depth: float,
                 allowed: Pairs) -> tuple[bool | None, str]:
    """Dry-run one candidate: ``(True, "")`` clear, ``(False, why)`` a contact, ``(None, why)``
    not judged (no configuration at the approach pose, or the stroke not followed)."""
    T_above = offset_along_z(T_world_target, -approach)
    copy = ctx.world.kinematic_copy()
    ik = solve_ik(copy, T_above, ctx.q(), TRANSIT_IK)
    if not ik.success:
        return None, "no configuration at the approach pose"
    hit = line_contact(ctx, [ik.q], ())
    if hit is not None:
        return False, f"at the approach pose '{hit.body_a}' touches '{hit.body_b}'"
    p = ctx.params
    path = LinePath(copy.forward(ik.q), offset_along_z(T_world_target, depth), p.linear_speed, p.angular_speed)
    try:
        _, qs = dry_follow(ctx, ik.q, path)
    except UnreachablePose as exc:
        return None, f"the stroke is not followed ({exc})"
    hit = line_contact(ctx, qs, allowed)
    if hit is not None:
        return False, f"on the stroke '{hit.body_a}' touches '{hit.body_b}'"
    return True, ""


def widest_clear(ok: list[bool]) -> tuple[int, int]:
    """Of samples evenly spaced on a circle (``ok[k]``: sample k is clear; at least one is and
    one is not), the clear one farthest from any that is not, and that distance in samples;
    ties go to the one nearest sample 0."""
    n = len(ok)

    def ring(i: int, j: int) -> int:  # samples between i and j around the circle
        return min(abs(i - j), n - abs(i - j))

    blocked = [j for j in range(n) if not ok[j]]
    margin = {k: min(ring(k, j) for j in blocked) for k in range(n) if ok[k]}
    best = max(margin, key=lambda k: (margin[k], -ring(k, 0)))
    return best, margin[best]


def clear_about_z(ctx: SkillContext, T_world_current: np.ndarray, T_world_target: np.ndarray,
                  approach: float, depth: float = 0.0, allowed: Pairs = ()) -> np.ndarray:
    """``T_world_target`` turned about its own z so that the approach from ``approach`` back
    along z and the stroke to ``depth`` past it are clear (the module docstring's rule)."""
    allowed, fine = tuple(allowed), 2 ** REFINE_LEVELS
    least = best_about_z(T_world_current, T_world_target)
    verdicts: dict[int, tuple[bool | None, str]] = {}  # keyed in steps of the finest level

    def verdict(k: int) -> bool | None:  # the least turn turned by k finest steps
        if k not in verdicts:
            verdicts[k] = turn_verdict(ctx, turned_about_z(least, k * 2 * math.pi / (TURN_SAMPLES * fine)) if k
                                       else least, approach, depth, allowed)
        return verdicts[k][0]

    n, scale = TURN_SAMPLES, fine
    step = 2 * math.pi / n
    near = [0] + [k for j in range(1, MARGIN_SAMPLES + 1) for k in (j, n - j)]
    if all(verdict(k * scale) is not False for k in near):
        return least
    ok = [verdict(k * scale) is True or (k == 0 and verdict(0) is None) for k in range(n)]
    while not any(ok) and scale > 1:  # halve the spacing: a narrow clear window between samples
        n, scale = 2 * n, scale // 2
        step = 2 * math.pi / n
        ok = [verdict(k * scale) is True or (k == 0 and verdict(0) is None) for k in range(n)]
    if not any(ok):
        _log.info("no turn about the axis is clear (least turn: %s); keeping the least turn", verdicts[0][1])
        return least

    best, margin = widest_clear(ok)
    turn = (best if best <= n // 2 else best - n) * step
    why = next(w for k in near for c, w in [verdicts[k * fine]] if c is False)
    _log.info("the least turn is not clear by %.0f deg (%s): turned %+.1f deg more (nearest turn not "
              "clear: %.1f deg away)", math.degrees(MARGIN_SAMPLES * 2 * math.pi / TURN_SAMPLES), why,
              math.degrees(turn), math.degrees(margin * step))
    return turned_about_z(least, turn)
