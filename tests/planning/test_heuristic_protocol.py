"""The heuristic protocol declares what searches call, and searches call exactly that."""

from __future__ import annotations

import pytest

from tooluse.planning import HEURISTICS, SEARCHES
from tooluse.planning.heuristics.base import (Heuristic, MultiHeuristic, PathDependentHeuristic,
                                               PreferredHeuristic, multi_valued, notifier,
                                               preferred_evaluator)
from tooluse.planning.search import SearchOptions

from .conftest import load_task


@pytest.fixture(scope="module")
def gripper():
    return load_task("gripper.pddl", "gripper-p2.pddl")


@pytest.mark.parametrize("name", sorted(HEURISTICS))
def test_every_heuristic_is_a_heuristic_and_declares_its_capabilities(name, gripper) -> None:
    h = HEURISTICS[name](gripper)
    assert isinstance(h, Heuristic)
    value = h(gripper.init)
    if isinstance(h, PreferredHeuristic):
        assert h.evaluate(gripper.init)[0] == value
    if isinstance(h, MultiHeuristic):
        values, preferred = h.evaluate_all(gripper.init)
        assert values[0] == value and h.preferred_kinds >= 1
        if h.preferred_kinds > 1:  # one collection of preferred operators per kind
            assert len(preferred) == h.preferred_kinds
    assert (multi_valued(h) is h) == isinstance(h, MultiHeuristic)
    assert (notifier(h) is not None) == isinstance(h, PathDependentHeuristic)


def test_lama_is_multi_valued_and_path_dependent(gripper) -> None:
    lama = HEURISTICS["lama"](gripper)
    assert multi_valued(lama) is lama and lama.preferred_kinds == 2
    assert notifier(lama) is not None


class Counting:
    """h = the number of unreached goal facts, path dependent: counts notifications."""

    def __init__(self, task) -> None:  # type: ignore[no-untyped-def]
        self.task, self.calls = task, 0

    def __call__(self, state) -> float:  # type: ignore[no-untyped-def]
        return float(len(self.task.goal - self.task.atoms(state)))

    def notify(self, parent, state) -> None:  # type: ignore[no-untyped-def]
        assert parent != state
        self.calls += 1


@pytest.mark.parametrize("search", ["lazy-gbfs", "ehc"])
def test_searches_notify_a_path_dependent_heuristic(search, gripper) -> None:
    h = Counting(gripper)
    assert isinstance(h, PathDependentHeuristic) and not isinstance(h, PreferredHeuristic)
    result = SEARCHES[search](gripper, h, SearchOptions())
    assert result.path is not None and h.calls > 0


def test_preferred_evaluator_only_uses_declared_preferred_operators(gripper) -> None:
    plain = Counting(gripper)
    evaluate, used = preferred_evaluator(plain, True)
    assert not used and evaluate(gripper.init) == (plain(gripper.init), frozenset())
    hff = HEURISTICS["hff"](gripper)
    evaluate, used = preferred_evaluator(hff, True)
    assert used and evaluate(gripper.init)[1]
    assert preferred_evaluator(hff, False)[1] is False
    assert preferred_evaluator(None, True)[0](gripper.init) == (0, frozenset())
