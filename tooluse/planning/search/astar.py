"""A* and weighted A* (f = g + w·h), with reopening; ties: lower h, then FIFO.

With an admissible heuristic and ``weight=1`` the plan is optimal; with
``weight=w`` its cost is at most ``w`` times optimal.
"""

from __future__ import annotations

import heapq
import logging
import math
from collections.abc import Callable
from typing import Any

from tooluse.errors import InputError

from .space import Counters, SearchOptions, SearchProblem, SearchResult, extract_path

__all__ = ["astar_search", "weighted_astar_search", "uniform_cost_search"]

_log = logging.getLogger(__name__)


def _astar(problem: SearchProblem, heuristic: Callable[[Any], float] | None,
           options: SearchOptions, weight: float) -> SearchResult:
    if not weight >= 1:
        raise InputError(f"A* weight must be >= 1, got {weight!r}")
    name = "ucs" if heuristic is None else "astar" if weight == 1 else f"wastar(w={weight:g})"
    counters = Counters(name, options)
    h = heuristic if heuristic is not None else (lambda _s: 0)
    init = problem.initial_state
    h0 = h(init)
    counters.evaluated += 1
    counters.initial_h = h0
    if h0 == math.inf:
        counters.dead_ends += 1
        return counters.result(None)
    parents: dict[Any, tuple[Any, Any] | None] = {init: None}
    g_of: dict[Any, float] = {init: 0}
    h_of: dict[Any, float] = {init: h0}
    counter = 0
    heap: list[tuple[float, float, int, float, Any]] = [(weight * h0, h0, 0, 0, init)]
    is_goal, successors = problem.is_goal, problem.successors
    pop, push = heapq.heappop, heapq.heappush
    f_level = weight * h0
    while heap:
        f, _h, _c, g, state = pop(heap)
        if g > g_of[state]:
            continue
        if f > f_level:
            f_level = f
            _log.debug("%s: f = %s after %d expansions, %d evaluations", name, f,
                       counters.expanded, counters.evaluated)
        if is_goal(state):
            _log.debug("astar: goal at g=%s after %d expansions", g, counters.expanded)
            return counters.result(extract_path(parents, state))
        counters.tick()
        for op, succ in successors(state):
            counters.generated += 1
            new_g = g + op.cost
            old_g = g_of.get(succ)
            if old_g is not None and new_g >= old_g:
                continue
            hs = h_of.get(succ)
            if hs is None:
                hs = h(succ)
                counters.evaluated += 1
                h_of[succ] = hs
                if hs == math.inf:
                    counters.dead_ends += 1
            if hs == math.inf:
                continue
            if old_g is not None:
                counters.reopened += 1
            g_of[succ] = new_g
            parents[succ] = (state, op)
            counter += 1
            push(heap, (new_g + weight * hs, hs, counter, new_g, succ))
    return counters.result(None)


def astar_search(problem: SearchProblem, heuristic: Callable[[Any], float] | None,
                 options: SearchOptions = SearchOptions()) -> SearchResult:
    """Plain A* (``options.weight`` is ignored); ``heuristic=None`` is uniform-cost search."""
    return _astar(problem, heuristic, options, 1.0)


def uniform_cost_search(problem: SearchProblem, heuristic: Callable[[Any], float] | None = None,
                        options: SearchOptions = SearchOptions()) -> SearchResult:
    """Uniform-cost search (Dijkstra): cost-optimal, ``heuristic`` is ignored."""
    return _astar(problem, None, options, 1.0)


def weighted_astar_search(problem: SearchProblem, heuristic: Callable[[Any], float] | None,
                          options: SearchOptions = SearchOptions(weight=2.0)) -> SearchResult:
    """Weighted A* with ``f = g + options.weight * h``."""
    return _astar(problem, heuristic, options, options.weight)
