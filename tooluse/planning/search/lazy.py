"""Lazy greedy best-first search with preferred operators (Fast Downward's ``lazy_greedy``).

A successor is queued with its parent's h and evaluated only when popped, so a
state's children are never all evaluated; preferred operators of the parent go
into a boosted second queue.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from typing import Any

from .gbfs import evaluator
from .open_lists import AlternatingOpenList
from .space import Counters, SearchOptions, SearchProblem, SearchResult, extract_path

__all__ = ["lazy_greedy_search"]

_log = logging.getLogger(__name__)


def lazy_greedy_search(problem: SearchProblem, heuristic: Callable[[Any], float] | None,
                       options: SearchOptions = SearchOptions()) -> SearchResult:
    """Lazy GBFS; not optimal, few evaluations."""
    counters = Counters("lazy-gbfs", options)
    evaluate, use_pref = evaluator(heuristic, options.preferred)
    init = problem.initial_state
    parents: dict[Any, tuple[Any, Any] | None] = {init: None}
    open_list = AlternatingOpenList(use_pref)
    open_list.push(0, (None, None, init))
    is_goal, successors = problem.is_goal, problem.successors
    first = True
    while open_list:
        _h, (parent, op, state) = open_list.pop()
        if not first:
            if state in parents:
                continue
            parents[state] = (parent, op)
        if is_goal(state):
            _log.debug("lazy-gbfs: goal after %d expansions", counters.expanded)
            return counters.result(extract_path(parents, state))
        h, preferred = evaluate(state)
        counters.evaluated += 1
        if first:
            counters.initial_h = h
            first = False
        if h == math.inf:
            counters.dead_ends += 1
            continue
        open_list.report_h(h)
        counters.tick()
        for succ_op, succ in successors(state):
            counters.generated += 1
            if succ in parents:
                continue
            open_list.push(h, (state, succ_op, succ), succ_op in preferred)
    return counters.result(None)
