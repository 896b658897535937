"""Enforced hill-climbing with helpful actions (Hoffmann & Nebel's FF), then greedy search.

From the current state, a breadth-first search over the successors reached by
helpful (preferred) operators looks for a state with a strictly smaller h and
commits to it; a goal ends the climb. When a breadth-first search exhausts its
space (helpful actions can miss the way out of a dead end), the whole task is
handed to lazy greedy best-first search, as FF does, so the search stays
complete.
"""

from __future__ import annotations

import math
from collections import deque
from ..heuristics.base import notifier, preferred_evaluator
from ..lazy_logger import get_logger
from ..frozen_dataclass import replace
from collections.abc import Callable
from typing import Any

from .lazy import lazy_greedy_search
from .space import Counters, SearchOptions, SearchProblem, SearchResult, SearchStats, extract_path

__all__ = ["enforced_hill_climbing"]

_log = get_logger(__name__)


def enforced_hill_climbing(problem: SearchProblem, heuristic: Callable[[Any], float] | None,
                           options: SearchOptions = SearchOptions()) -> SearchResult:
    """EHC with helpful actions; falls back to lazy GBFS if it gets stuck."""
    counters = Counters("ehc", options)
    evaluate, use_pref = preferred_evaluator(heuristic, True)
    notify = notifier(heuristic)
    state = problem.initial_state
    plan: list[Any] = []
    if problem.is_goal(state):
        return counters.result(())
    h, preferred = evaluate(state)
    counters.evaluated += 1
    counters.initial_h = h
    is_goal, successors = problem.is_goal, problem.successors
    visited_global = {state}
    while h != math.inf:
        parents: dict[Any, tuple[Any, Any] | None] = {state: None}
        queue = deque([(state, preferred)])
        improved = None
        while queue and improved is None:
            current, pref = queue.popleft()
            counters.tick()
            for op, succ in successors(current):
                counters.generated += 1
                if use_pref and op not in pref or succ in parents:
                    continue
                parents[succ] = (current, op)
                if notify is not None:
                    notify(current, succ)
                if is_goal(succ):
                    plan.extend(extract_path(parents, succ))
                    return counters.result(tuple(plan))
                hs, ps = evaluate(succ)
                counters.evaluated += 1
                if hs == math.inf:
                    counters.dead_ends += 1
                    continue
                if hs < h:
                    improved = (succ, hs, ps)
                    break
                queue.append((succ, ps))
        if improved is None:
            break
        succ, h, preferred = improved
        plan.extend(extract_path(parents, succ))
        state = succ
        visited_global.add(state)
    _log.info("ehc: stuck after %d expansions; falling back to lazy greedy search",
              counters.expanded)
    rest = options
    if options.time_limit is not None:
        used = counters.result(None).stats.search_time_s
        rest = replace(options, time_limit=max(options.time_limit - used, 1e-3))
    fallback = lazy_greedy_search(problem, heuristic, rest)
    s = fallback.stats
    used_total = counters.result(None).stats.search_time_s
    stats = SearchStats(s.expanded + counters.expanded, s.generated + counters.generated,
                        s.evaluated + counters.evaluated, s.reopened, s.dead_ends +
                        counters.dead_ends, used_total,
                        counters.initial_h)
    return SearchResult(fallback.path, stats)
