"""``@frozen`` value classes: construction, defaults, errors, equality."""

from __future__ import annotations

import pytest

from tooluse.planning.frozen_dataclass import FrozenInstanceError, field, frozen, replace


@frozen
class Point:
    x: int
    y: int = 0
    tags: list[str] = field(default_factory=list, compare=False)


def test_positional_keyword_and_default_construction_agree() -> None:
    assert Point(1, 2, []) == Point(1, y=2) == Point(x=1, y=2, tags=["a"])
    assert Point(1).y == 0 and Point(1).tags == [] and Point(1).tags is not Point(2).tags
    assert hash(Point(1, 2, ["a"])) == hash(Point(1, 2))
    assert Point(1, 2) != Point(2, 1)


@pytest.mark.parametrize("call, message", [
    (lambda: Point(1, 2, [], 4), "takes 3 arguments but 4 were given"),
    (lambda: Point(), "missing argument 'x'"),
    (lambda: Point(1, 2, [], y=3), "unexpected arguments y"),
    (lambda: Point(1, x=3), "unexpected arguments x"),
    (lambda: Point(1, z=3), "unexpected arguments z"),
])
def test_bad_arguments_are_reported(call, message: str) -> None:
    with pytest.raises(TypeError, match=message):
        call()


def test_values_are_frozen_and_replace_copies() -> None:
    p = Point(1, 2)
    with pytest.raises(FrozenInstanceError, match="cannot assign to field 'x'"):
        p.x = 5  # type: ignore[misc]
    assert replace(p, y=7) == Point(1, 7) and p.y == 2


@frozen
class One:
    x: int
    note: str = field(default="", compare=False)


@frozen
class NoKey:
    note: str = field(default="", compare=False)


def test_equality_and_hash_with_one_or_no_compared_field() -> None:
    assert One(1, "a") == One(1, "b") and hash(One(1, "a")) == hash((1,))
    assert One(1) != One(2) and One(1) != Point(1)
    assert NoKey("a") == NoKey("b") and hash(NoKey()) == hash(())
    assert hash(Point(1, 2)) == hash((1, 2))
