"""Validation of the motion layer's parameter values (``ResolvedRateParams``, ``IKParams``, ...).

Every parameter dataclass checks its fields at construction with
:func:`check_fields`, so a bad value fails where it is made, with one message
form: ``<Class>.<field>: expected <what>, got <value>``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping

from tooluse.motion.exceptions import MotionInputError

__all__ = ["check_fields", "check_int", "check_number"]


def _describe(minimum: float, strict: bool, maximum: float | None) -> str:
    if maximum is not None:
        return f"a number in {'(' if strict else '['}{minimum:g}, {maximum:g}]"
    if minimum == 0.0:
        return "a positive number" if strict else "a non-negative number"
    return f"a number {'>' if strict else '>='} {minimum:g}"


def check_number(
    owner: str,
    name: str,
    value: object,
    minimum: float = 0.0,
    strict: bool = True,
    maximum: float | None = None,
) -> None:
    """Raise :class:`MotionInputError` unless ``value`` is a finite real number above
    ``minimum`` (or equal to it when not ``strict``) and at most ``maximum``."""
    ok = (
        isinstance(value, (int, float))
        and not isinstance(value, bool)
        and math.isfinite(value)
        and (value > minimum if strict else value >= minimum)
        and (maximum is None or value <= maximum)
    )
    if not ok:
        raise MotionInputError(
            f"{owner}.{name}: expected {_describe(minimum, strict, maximum)}, got {value!r}"
        )


def check_int(owner: str, name: str, value: object, minimum: int) -> None:
    """Raise :class:`MotionInputError` unless ``value`` is an ``int`` (not a bool) >= ``minimum``."""
    if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
        raise MotionInputError(f"{owner}.{name}: expected an int >= {minimum}, got {value!r}")


def check_fields(
    obj: object,
    positive: Iterable[str] = (),
    non_negative: Iterable[str] = (),
    ints: Mapping[str, int] | None = None,
) -> None:
    """Check the named fields of ``obj``: positive numbers, non-negative numbers, and
    ints with their smallest allowed value (``ints = {"max_iterations": 1, ...}``)."""
    owner = type(obj).__name__
    for name in positive:
        check_number(owner, name, getattr(obj, name))
    for name in non_negative:
        check_number(owner, name, getattr(obj, name), strict=False)
    for name, minimum in (ints or {}).items():
        check_int(owner, name, getattr(obj, name), minimum)
