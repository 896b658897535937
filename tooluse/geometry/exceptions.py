"""The geometry layer's exception: a bad rotation, transform or vector was given.

:class:`GeometryError` is an :class:`tooluse.errors.InputError` (exit code 2): a
caller handed the geometry layer a value that is not what it claims to be (wrong
shape, not finite, not orthonormal, ...). Messages echo what was received, in the
style of pytransform3d's checkers: ``Expected rotation matrix with shape (3, 3),
got array with shape (4, 4)``.
"""

from __future__ import annotations

import numpy as np

from tooluse.errors import InputError

__all__ = ["GeometryError", "describe_array"]


class GeometryError(InputError):
    """A geometric input (rotation, transform, vector, parameter) is invalid."""


def describe_array(value: object, limit: int = 120) -> str:
    """Describe a received value for an error message: shape and a short repr."""
    try:
        arr = np.asarray(value)
    except Exception:  # pragma: no cover - exotic objects
        return f"{type(value).__name__} {value!r:.{limit}}"
    text = np.array2string(arr, precision=4, threshold=20, separator=", ")
    text = " ".join(text.split())
    if len(text) > limit:
        text = text[: limit - 3] + "..."
    return f"array with shape {arr.shape}: {text}"
