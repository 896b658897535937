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

__all__ = ["GeometryError", "describe_array", "finite_array"]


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


def finite_array(value: object, shape: tuple[int, ...], kind: str, name: str) -> np.ndarray:
    """``value`` as a float array of ``shape`` with finite entries, or a GeometryError
    ("Expected {kind} {name} with shape ..., got ...") echoing what was received."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise GeometryError(
            f"Expected {kind} {name} with shape {shape}, got {describe_array(value)} ({exc})"
        ) from None
    if arr.shape != shape:
        raise GeometryError(f"Expected {kind} {name} with shape {shape}, got {describe_array(arr)}")
    if not np.all(np.isfinite(arr)):
        raise GeometryError(f"Expected {kind} {name} with finite entries, got {describe_array(arr)}")
    return arr
