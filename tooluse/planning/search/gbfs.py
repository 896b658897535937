"""Eager greedy best-first search, ordered by h only, with preferred operators.

Successors are evaluated when generated; the goal test is done at generation.
If the heuristic offers ``evaluate(state) -> (h, preferred)`` (and
``options.preferred``), states reached by preferred operators also go into a
boosted second queue.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from ..heuristics.base import preferred_evaluator
from ..lazy_logger import get_logger
from .open_lists import AlternatingOpenList
from .space import Counters, SearchOptions, SearchProblem, SearchResult, extract_path

__all__ = ["greedy_best_first_search"]

_log = get_logger(__name__)


def greedy_best_first_search(problem: SearchProblem, heuristic: Callable[[Any], float] | None,
                             options: SearchOptions = SearchOptions()) -> SearchResult:
    """Eager GBFS; not optimal, usually fast."""
    counters = Counters("gbfs", options)
    evaluate, use_pref = preferred_evaluator(heuristic, options.preferred)
    init = problem.initial_state
    parents: dict[Any, tuple[Any, Any] | None] = {init: None}
    if problem.is_goal(init):
        return counters.result(())
    h0, pref0 = evaluate(init)
    counters.evaluated += 1
    counters.initial_h = h0
    if h0 == math.inf:
        counters.dead_ends += 1
        return counters.result(None)
    open_list = AlternatingOpenList(use_pref)
    open_list.report_h(h0)
    open_list.push(h0, (init, pref0))
    closed: set[Any] = set()
    is_goal, successors = problem.is_goal, problem.successors
    while open_list:
        _h, (state, preferred) = open_list.pop()
        if state in closed:
            continue
        closed.add(state)
        counters.tick()
        for op, succ in successors(state):
            counters.generated += 1
            if succ in parents:
                continue
            parents[succ] = (state, op)
            if is_goal(succ):
                _log.debug("gbfs: goal after %d expansions", counters.expanded)
                return counters.result(extract_path(parents, succ))
            hs, pref = evaluate(succ)
            counters.evaluated += 1
            if hs == math.inf:
                counters.dead_ends += 1
                continue
            open_list.report_h(hs)
            open_list.push(hs, (succ, pref), op in preferred)
    return counters.result(None)
