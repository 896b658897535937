"""The convenience functions the executor and the CLI call: compose parse, ground, search."""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass

from tooluse.errors import InputError, NoPlanFound, UnknownName

from .exceptions import PDDLFileError
from .grounding import ground
from .heuristics import HEURISTICS, reachable_facts
from .pddl.ast import format_atom
from .pddl.parser import parse_domain, parse_problem
from .search import SEARCHES, USES_HEURISTIC, SearchOptions, SearchStats
from .task import Operator, Task

__all__ = ["Plan", "plan", "solve_files", "read_text", "explain_unreachable_goal"]

_log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Plan:
    """A plan found by :func:`plan`: its operators, total cost and search statistics."""

    actions: tuple[Operator, ...]
    cost: int
    stats: SearchStats
    search: str = ""
    heuristic: str = ""

    def __len__(self) -> int:
        return len(self.actions)


def explain_unreachable_goal(task: Task) -> str | None:
    """Why the goal can never hold, found by relaxed reachability (``None`` if it may)."""
    if task.goal_contradictions:
        return "; ".join(task.goal_contradictions)
    reachable = reachable_facts(task)
    missing = [g for g in sorted(task.goal)
               if (i := task.fact_index(g)) is None or i not in reachable]
    if not missing:
        return None
    listed = ", ".join(format_atom(g) for g in missing)
    if len(missing) == 1:
        return f"goal fact {listed} is unreachable even ignoring delete effects"
    return f"goal facts {listed} are unreachable even ignoring delete effects"


def plan(task: Task, search: str = "gbfs", heuristic: str = "hff",
         time_limit: float | None = None, weight: float = 2.0) -> Plan:
    """Find a plan for ``task``.

    Raises :class:`~tooluse.errors.UnknownName` for a bad ``search``/``heuristic``,
    :class:`~tooluse.errors.NoPlanFound` (saying why) when no plan exists, and
    :class:`~tooluse.errors.LimitReached` when ``time_limit`` (seconds) runs out.
    ``weight`` is used by ``wastar`` only.
    """
    if search not in SEARCHES:
        raise UnknownName("search", search, SEARCHES)
    if heuristic not in HEURISTICS:
        raise UnknownName("heuristic", heuristic, HEURISTICS)
    if time_limit is not None and not time_limit > 0:
        raise InputError(f"time limit must be a positive number of seconds, got {time_limit!r}")
    if not weight >= 1:
        raise InputError(f"weight must be >= 1, got {weight!r}")
    reason = explain_unreachable_goal(task)
    if reason is not None:
        raise NoPlanFound(f"no plan for problem '{task.name}': {reason}")
    start = time.perf_counter()
    h = HEURISTICS[heuristic](task) if USES_HEURISTIC[search] else None
    options = SearchOptions(weight=weight, time_limit=time_limit)
    result = SEARCHES[search](task, h, options)
    if result.path is None:
        raise NoPlanFound(
            f"no plan for problem '{task.name}': {search} explored all "
            f"{result.stats.expanded} reachable states without reaching the goal (every goal "
            f"fact is reachable ignoring delete effects, so deletes or negative preconditions "
            f"block it)")
    actions = tuple(result.path)
    cost = sum(op.cost for op in actions)
    _log.info("%s/%s: plan of %d actions (cost %d) in %.3fs, %d expanded", search, heuristic,
              len(actions), cost, time.perf_counter() - start, result.stats.expanded)
    return Plan(actions, cost, result.stats, search, heuristic)


def read_text(path: str) -> str:
    """A file's text; an OSError or bad encoding becomes :class:`PDDLFileError` naming it."""
    try:
        with open(path, encoding="utf-8") as handle:
            return handle.read()
    except OSError as exc:
        raise PDDLFileError(path, exc.strerror or str(exc)) from exc
    except UnicodeDecodeError as exc:
        raise PDDLFileError(path, f"not UTF-8 text ({exc.reason})") from exc


def solve_files(domain_path: str, problem_path: str, search: str = "gbfs",
                heuristic: str = "hff", time_limit: float | None = None) -> tuple[Task, Plan]:
    """Read, ground and solve a domain/problem file pair."""
    domain = parse_domain(read_text(domain_path), domain_path)
    problem = parse_problem(read_text(problem_path), problem_path, domain)
    task = ground(domain, problem)
    return task, plan(task, search, heuristic, time_limit)
