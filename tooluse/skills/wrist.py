"""The wrist roll joint (the chain's last joint) and its range, for ratcheting.

Driving turns the tool about the screw axis; on a 7-DOF arm whose last joint
rolls about the tool axis that turn is almost all last-joint motion, so the
last joint's range sets the length of one stroke.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tooluse.skills.base import SkillContext

__all__ = ["WristRange", "wrist_range", "unwind", "UNWIND_OVERSHOOT"]

UNWIND_OVERSHOOT = 2.0


@dataclass(frozen=True)
class WristRange:
    index: int  # index of the roll joint in the arm's joint vector
    sign: float  # +1 when turning +angle about the drive axis raises the joint
    start: float  # where a stroke starts (one end of the range, minus the margin)
    end: float  # where a stroke must stop (the other end, minus the margin)

    def at_end(self, q: np.ndarray) -> bool:
        return (float(q[self.index]) - self.end) * self.sign >= 0.0

    def at_start(self, q: np.ndarray) -> bool:
        return (float(q[self.index]) - self.start) * self.sign <= 0.0

    def unwind_angle(self, q: np.ndarray) -> float:
        """Turn about the drive axis that brings the joint back to ``start``."""
        return float((self.start - q[self.index]) * self.sign)


def unwind(ctx: SkillContext, wrist: WristRange, axis: np.ndarray, allowed=()) -> None:  # type: ignore[no-untyped-def]
    """Turn the controlled frame about ``axis`` (through its origin, no advance) until
    the roll joint is back at the start of its range.

    The other joints share the turn (redundancy), so the commanded angle is
    ``UNWIND_OVERSHOOT`` times the roll joint's travel and the motion stops
    as soon as the joint reaches the start.
    """
    from tooluse.skills.moves import move_screw

    angle = wrist.unwind_angle(ctx.q())
    if abs(angle) < 1e-3:
        return
    origin = ctx.arm.forward(ctx.q())[:3, 3]
    move_screw(
        ctx,
        origin,
        axis,
        UNWIND_OVERSHOOT * angle,
        0.0,
        ctx.scene.execution.drive_speed,
        allowed,
        stop_when=wrist.at_start,
    )


def wrist_range(ctx: SkillContext, axis: np.ndarray) -> WristRange:
    arm = ctx.arm
    q = ctx.q()
    idx = arm.n_dofs - 1
    J = arm.jacobian(q)
    sign = 1.0 if float(J[3:, idx] @ axis) >= 0 else -1.0
    margin = ctx.scene.execution.ratchet_margin
    lo, hi = float(arm.lower[idx]) + margin, float(arm.upper[idx]) - margin
    start, end = (lo, hi) if sign > 0 else (hi, lo)
    return WristRange(idx, sign, start, end)
