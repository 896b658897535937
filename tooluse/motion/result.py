"""The outcome of a motion (:func:`follow_path`, :func:`move_joints`)."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from tooluse.errors import MotionError

__all__ = ["MotionResult", "too_long"]


def too_long(frame: str, steps: int, limit: int) -> MotionError:
    """The error of a motion whose step budget exceeds ``max_motion_steps`` (raised before it starts)."""
    return MotionError(
        f"motion of frame '{frame}' would take up to {steps} control steps; the limit is {limit} "
        "(slower speeds or a finer dt than the bound allows)"
    )


class MotionResult(NamedTuple):
    """What a motion did. Residuals are those of the controlled frame at the end."""

    q: NDArray[np.float64]
    """Final joint positions."""
    steps: int
    """Control steps taken."""
    sim_time_s: float
    """Simulated time ``steps * dt`` (s)."""
    position_error_m: float
    """Final distance to the target position (m)."""
    orientation_error_rad: float
    """Final angle to the target orientation (rad)."""
    max_path_deviation_m: float
    """Largest distance between the frame and the reference position along the way (m)."""
    stopped_early: bool
    """``True`` when ``stop_when`` ended the motion."""
    blocked_joint: str | None
    """The last joint whose range shortened a step, if any."""
