"""Breadth-first search: a shortest plan in number of actions (goal test at generation)."""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from typing import Any

from ..lazy_logger import get_logger
from .space import Counters, SearchOptions, SearchProblem, SearchResult, extract_path

__all__ = ["breadth_first_search"]

_log = get_logger(__name__)


def breadth_first_search(problem: SearchProblem, heuristic: Callable[[Any], float] | None = None,
                         options: SearchOptions = SearchOptions()) -> SearchResult:
    """Explore layer by layer; ``heuristic`` is ignored."""
    counters = Counters("bfs", options)
    init = problem.initial_state
    parents: dict[Any, tuple[Any, Any] | None] = {init: None}
    if problem.is_goal(init):
        return counters.result(())
    queue = deque([init])
    is_goal, successors = problem.is_goal, problem.successors
    while queue:
        state = queue.popleft()
        counters.tick()
        for op, succ in successors(state):
            counters.generated += 1
            if succ in parents:
                continue
            parents[succ] = (state, op)
            if is_goal(succ):
                _log.debug("bfs: goal after %d expansions", counters.expanded)
                return counters.result(extract_path(parents, succ))
            queue.append(succ)
    return counters.result(None)
