"""The one exception hierarchy of tooluse.

Every error a user can cause is a :class:`ToolUseError`. Its ``exit_code`` is
the process exit code the CLI uses, and its message is one line that names
the offending value (file, line/column, key, name) and, where there is a
finite set, the valid choices.

Exit codes (documented in the README and docs/cli.md):

====  ==========================================================
0     success
1     execution failed (a motion or an action's effects failed)
2     bad input (scene file, goal, PDDL, plan file, arguments)
3     no plan exists for the goal
4     a resource limit was reached (time, memory, steps)
129   interrupted by SIGHUP; 130 by SIGINT (Ctrl-C); 143 by SIGTERM
====  ==========================================================

An output that cannot be written (disk full, permissions, a read-only file
system) is an :class:`OutputError`, exit code 1; an output path that is
unusable before any work starts is an :class:`InputError`, exit code 2.

This module imports nothing from tooluse and nothing outside the standard
library, so every layer may use it.
"""

from __future__ import annotations

import signal
from collections.abc import Iterable

__all__ = [
    "ToolUseError",
    "InputError",
    "SceneError",
    "PDDLError",
    "PDDLSyntaxError",
    "PDDLSemanticError",
    "UnknownName",
    "PlanFileError",
    "NoPlanFound",
    "LimitReached",
    "MotionError",
    "UnreachablePose",
    "JointLimitViolation",
    "CollisionError",
    "LineCollision",
    "ExecutionError",
    "NoTransitPath",
    "StaleMotion",
    "OutputError",
    "Interrupted",
    "format_choices",
]


def format_choices(choices: Iterable[str], limit: int = 12) -> str:
    """Render valid choices for an error message: ``a, b, c`` (sorted)."""
    items = sorted(set(choices))
    if not items:
        return "(none)"
    shown = ", ".join(items[:limit])
    if len(items) > limit:
        shown += f", ... ({len(items) - limit} more)"
    return shown


class ToolUseError(Exception):
    """Base of every tooluse error.

    ``report``: when the error ended a run (``tooluse.run``), the run's report with
    everything done up to the error; otherwise None.
    """

    exit_code = 1
    report: object | None = None


class InputError(ToolUseError):
    """The user gave a bad file, name or argument."""

    exit_code = 2


class SceneError(InputError):
    """A scene file is malformed: names the file and the key."""

    def __init__(self, file: str, key: str, message: str) -> None:
        self.file, self.key, self.detail = file, key, message
        super().__init__(f"{file}: {key}: {message}")


class PDDLError(InputError):
    """Base of PDDL reading errors."""


class PDDLSyntaxError(PDDLError):
    """A PDDL text cannot be read: names file, line, column and the token."""

    def __init__(self, file: str, line: int, column: int, message: str) -> None:
        self.file, self.line, self.column, self.detail = file, line, column, message
        super().__init__(f"{file}:{line}:{column}: {message}")


class PDDLSemanticError(PDDLSyntaxError):
    """A PDDL text reads but means nothing valid (unknown type, arity, ...)."""


class UnknownName(InputError):
    """A name (object, predicate, action, skill, ...) that does not exist."""

    def __init__(self, kind: str, name: str, available: Iterable[str], where: str = "") -> None:
        self.kind, self.name, self.available = kind, name, sorted(set(available))
        prefix = f"{where}: " if where else ""
        super().__init__(
            f"{prefix}unknown {kind} '{name}'; valid choices: {format_choices(self.available)}"
        )


class PlanFileError(InputError):
    """A plan file is malformed."""


class NoPlanFound(ToolUseError):
    """The planner proved that no plan reaches the goal."""

    exit_code = 3


class LimitReached(ToolUseError):
    """A time, memory or step limit was reached before an answer."""

    exit_code = 4


class MotionError(ToolUseError):
    """A motion primitive could not do what it was asked."""

    exit_code = 1


class UnreachablePose(MotionError):
    """The controlled frame did not reach its target within tolerance."""

    def __init__(self, frame: str, residual: float, tolerance: float, detail: str = "") -> None:
        self.frame, self.residual, self.tolerance = frame, residual, tolerance
        extra = f" ({detail})" if detail else ""
        super().__init__(
            f"unreachable pose for frame '{frame}': residual {residual:.4g} > tolerance "
            f"{tolerance:.4g}{extra}"
        )


class JointLimitViolation(MotionError):
    """A joint would leave (or left) its position range."""

    def __init__(self, joint: str, value: float, lower: float, upper: float) -> None:
        self.joint, self.value, self.lower, self.upper = joint, value, lower, upper
        super().__init__(
            f"joint '{joint}' at {value:.4f} rad is outside its limits [{lower:.4f}, {upper:.4f}]"
        )


class CollisionError(MotionError):
    """The arm (or what it holds) touched something it must not touch."""

    def __init__(self, body_a: str, body_b: str, depth: float = 0.0) -> None:
        self.body_a, self.body_b, self.depth = body_a, body_b, depth
        super().__init__(f"collision between '{body_a}' and '{body_b}' (depth {depth:.4g} m)")


class LineCollision(MotionError):
    """A dry run on the kinematic copy found that a motion would touch something, before it started."""

    def __init__(self, motion: str, body_a: str, body_b: str, depth: float = 0.0) -> None:
        self.motion, self.body_a, self.body_b, self.depth = motion, body_a, body_b, depth
        super().__init__(
            f"{motion} would collide: '{body_a}' touches '{body_b}' (depth {depth:.4g} m), found by its dry "
            "run on the kinematic copy before the motion started"
        )


class ExecutionError(ToolUseError):
    """An action ran but the world does not show its expected effects."""

    def __init__(self, action: str, message: str) -> None:
        self.action = action
        super().__init__(f"action {action} failed: {message}")


class NoTransitPath(MotionError):
    """A sampling-based planner found no collision-free joint path to any goal configuration."""

    def __init__(self, planner: str, reason: str, time_limit: float) -> None:
        self.planner, self.reason, self.time_limit = planner, reason, time_limit
        super().__init__(f"no transit path ({planner}, {time_limit:.3g} s budget): {reason}")


class StaleMotion(MotionError):
    """A logged motion cannot be replayed: the world is no longer in the state it was found from."""

    def __init__(self, action: str, reason: str) -> None:
        self.action, self.reason = action, reason
        super().__init__(
            f"the motion of {action or '(unnamed segment)'} is stale: {reason}; refine it again from the world as it is"
        )


class OutputError(ToolUseError):
    """An output file could not be written (disk full, permissions, read-only file system)."""

    def __init__(self, path: str, reason: object) -> None:
        self.path, self.reason = path, reason
        super().__init__(f"{path}: cannot write: {reason}")


class Interrupted(KeyboardInterrupt):
    """A signal (SIGINT, SIGTERM, SIGHUP) stopped the work; exit code 128 + the signal's number."""

    def __init__(self, signum: int) -> None:
        self.signum = signum
        self.exit_code = 128 + signum
        try:
            name = signal.Signals(signum).name
        except ValueError:
            name = f"signal {signum}"
        super().__init__(name)
