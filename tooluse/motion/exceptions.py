"""The motion layer's input error: bad parameters, paths or joint vectors.

Failures of a motion itself are the project-wide :class:`tooluse.errors.MotionError`
family (:class:`~tooluse.errors.UnreachablePose`,
:class:`~tooluse.errors.JointLimitViolation`); a caller passing nonsense (a
negative time step, a weight vector of the wrong length) gets a
:class:`MotionInputError`, an :class:`~tooluse.errors.InputError` (exit code 2).
"""

from __future__ import annotations

from tooluse.errors import InputError

__all__ = ["MotionInputError"]


class MotionInputError(InputError):
    """A motion parameter, path or joint vector is invalid (the message echoes it)."""
