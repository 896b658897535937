"""param_checks: one message form for every bad parameter value."""

from __future__ import annotations

import math

import pytest

from tooluse.motion import IKParams, MotionInputError, ResolvedRateParams
from tooluse.motion.line_planning import RedundancyParams
from tooluse.motion.param_checks import check_int, check_number


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({}, None),
        ({"value": 0.0}, r"P.x: expected a positive number, got 0.0"),
        ({"value": math.nan}, r"P.x: expected a positive number, got nan"),
        ({"value": True}, r"P.x: expected a positive number, got True"),
        ({"value": "1"}, r"P.x: expected a positive number, got '1'"),
        ({"value": -1e-9, "strict": False}, r"P.x: expected a non-negative number, got -1e-09"),
        ({"value": 0.5, "minimum": 1.0, "strict": False}, r"P.x: expected a number >= 1, got 0.5"),
        ({"value": 1.5, "maximum": 1.0}, r"P.x: expected a number in \(0, 1\], got 1.5"),
    ],
)
def test_check_number(kwargs: dict, message: str | None) -> None:
    args = {"value": 1.0, **kwargs}
    if message is None:
        check_number("P", "x", **args)
        return
    with pytest.raises(MotionInputError, match=message):
        check_number("P", "x", **args)


@pytest.mark.parametrize("value", [0, 2.0, True, None])
def test_check_int_refuses(value: object) -> None:
    with pytest.raises(MotionInputError, match=rf"P.n: expected an int >= 1, got {value!r}"):
        check_int("P", "n", value, 1)


@pytest.mark.parametrize(
    ("cls", "field", "value"),
    [
        (ResolvedRateParams, "max_settle_steps", 0),
        (IKParams, "near_attempts", -1),
        (RedundancyParams, "beam_width", 0),
    ],
)
def test_every_params_class_uses_the_same_message(cls: type, field: str, value: int) -> None:
    least = 0 if field == "near_attempts" else 1
    with pytest.raises(MotionInputError, match=rf"^{cls.__name__}.{field}: expected an int >= {least}, got {value}$"):
        cls(**{field: value})
