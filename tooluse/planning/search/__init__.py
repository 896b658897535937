"""Searches: functions ``(problem, heuristic, options) -> SearchResult``."""

from __future__ import annotations

from typing import Any

from .bfs import breadth_first_search
from .ehc import enforced_hill_climbing
from .gbfs import greedy_best_first_search
from .lazy import lazy_greedy_search
from .space import Progress, Search, SearchOptions, SearchProblem, SearchResult, SearchStats

__all__ = [
    "SEARCHES", "Progress", "Search", "SearchOptions", "SearchProblem", "SearchResult", "SearchStats",
    "astar_search", "weighted_astar_search", "breadth_first_search", "greedy_best_first_search",
    "lazy_greedy_search", "USES_HEURISTIC", "enforced_hill_climbing", "uniform_cost_search",
]



def _deferred(name: str) -> Search:
    """``astar.<name>``, imported on the first call (the satisficing searches and the
    planner's start-up do not need it)."""

    def run(*args: Any, **kwargs: Any) -> SearchResult:
        from . import astar
        return getattr(astar, name)(*args, **kwargs)

    run.__name__ = run.__qualname__ = name
    run.__doc__ = f"``tooluse.planning.search.astar.{name}``, imported when first called."
    return run


astar_search = _deferred("astar_search")
uniform_cost_search = _deferred("uniform_cost_search")
weighted_astar_search = _deferred("weighted_astar_search")

#: name -> search function. The CLI's ``--search`` choices.
SEARCHES: dict[str, Search] = {
    "bfs": breadth_first_search,
    "astar": astar_search,
    "wastar": weighted_astar_search,
    "gbfs": greedy_best_first_search,
    "lazy-gbfs": lazy_greedy_search,
    "ehc": enforced_hill_climbing,
    "ucs": uniform_cost_search,
}

#: Whether a search uses its heuristic (``bfs`` does not).
USES_HEURISTIC: dict[str, bool] = {name: name not in ("bfs", "ucs") for name in SEARCHES}
