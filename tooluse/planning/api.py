"""The convenience functions the executor and the CLI call: compose parse, ground, search."""

from __future__ import annotations

import time
from collections.abc import Iterable, Mapping
from typing import Any

from tooluse.errors import InputError, NoPlanFound, UnknownName
from tooluse.input_files import UnreadableFile, read_text_bounded

from .exceptions import PDDLFileError
from .frozen_dataclass import field, frozen, replace
from .grounding import ground
from .heuristics import ADMISSIBLE, HEURISTICS, reachable_facts
from .lazy_logger import get_logger
from .limits import Budget
from .relevance import without_irrelevant_facts
from .pddl.ast import Domain, Problem, format_atom
from .pddl.parser import parse_domain, parse_problem
from .search import SEARCHES, USES_HEURISTIC, Progress, SearchOptions, SearchStats
from .task import Operator, Task

__all__ = ["Plan", "plan", "solve_files", "solve_problem", "read_text", "explain_unreachable_goal", "CONFIGS",
           "Config", "DEFAULT_CONFIG", "resolve_config"]


@frozen
class Config:
    """A named search configuration: ``plan(task, config="lama-first")``."""

    search: str
    heuristic: str
    weight: float = 2.0
    preferred: bool = True
    description: str = ""
    #: Search over states canonical under the task's object symmetries (orbit search).
    symmetry: bool = False
    #: Expand only the operators of a strong stubborn set of each state.
    stubborn: bool = False

    @property
    def optimal(self) -> bool:
        """Whether plans are cost-optimal (A* with an admissible heuristic, or UCS)."""
        return self.search == "ucs" or (self.search == "astar" and self.heuristic in ADMISSIBLE)


#: Named configurations (the CLI's ``--config`` choices).
CONFIGS: dict[str, Config] = {
    "lama-first": Config("lazy-gbfs", "lama", description="lazy greedy search with h^FF and "
                         "the landmark count (LAMA's first iteration); boosted preferred "
                         "queues for the relaxed plan's applicable operators and for FF's "
                         "helpful actions"),
    "lama-fd": Config("lazy-gbfs", "lama-plan", description="lama-first with Fast Downward's "
                      "preferred operators only (the relaxed plan's applicable operators)"),
    "lazy-ff": Config("lazy-gbfs", "hff", description="lazy greedy search, h^FF, preferred "
                      "operators"),
    "ff": Config("gbfs", "hff", description="eager greedy search, h^FF, preferred operators"),
    "ehc": Config("ehc", "hff", description="FF: enforced hill-climbing with helpful actions, "
                  "then lazy greedy search"),
    "wastar": Config("wastar", "hff", 2.0, description="weighted A* (w=2), h^FF"),
    "optimal": Config("astar", "lmcut", symmetry=True, stubborn=True,
                      description="A* with LM-cut (h^max on tasks with conditional effects, "
                      "which LM-cut does not cover), strong stubborn sets, over states "
                      "canonical under the task's object symmetries: cost-optimal plans"),
    "ucs": Config("ucs", "blind", description="uniform-cost search: cost-optimal, blind"),
}

#: The configuration used when none is named: the best satisficing one on the benchmarks.
DEFAULT_CONFIG = "lama-first"

_log = get_logger(__name__)


def resolve_config(config: str | None, search: str | None, heuristic: str | None) -> Config:
    """The configuration a call asks for: ``config`` by name; else ``search``/``heuristic``
    with whatever is missing taken from :data:`DEFAULT_CONFIG` (and ``preferred`` kept);
    else :data:`DEFAULT_CONFIG` itself."""
    if config is not None:
        if config not in CONFIGS:
            raise UnknownName("configuration", config, CONFIGS)
        return CONFIGS[config]
    base = CONFIGS[DEFAULT_CONFIG]
    if search is None and heuristic is None:
        return base
    return Config(search or base.search, heuristic or base.heuristic)


@frozen
class Plan:
    """A plan found by :func:`plan`: its operators, total cost and search statistics."""

    actions: tuple[Operator, ...]
    cost: float
    stats: SearchStats
    search: str = ""
    heuristic: str = ""
    #: Seconds per phase: ``heuristic`` (building it), ``search``; :func:`solve_files`
    #: adds ``parse`` and ``ground``.
    times: Mapping[str, float] = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.actions)

    def summary(self) -> dict[str, object]:
        """Plan and statistics as a JSON-ready dict (for ``--stats`` / ``--json``)."""
        s = self.stats
        return {
            "search": self.search, "heuristic": self.heuristic, "length": len(self.actions),
            "cost": self.cost, "expanded": s.expanded, "generated": s.generated,
            "evaluated": s.evaluated, "reopened": s.reopened, "dead_ends": s.dead_ends,
            "initial_h": s.initial_h,
            "times_s": {k: round(v, 6) for k, v in self.times.items()},
            "plan": [op.name for op in self.actions],
        }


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


def plan(task: Task, search: str | None = None, heuristic: str | None = None,
         time_limit: float | None = None, weight: float = 2.0, *,
         config: str | None = None, memory_limit: float | None = None,
         progress: Progress | None = None, progress_every: int = 1000,
         preferred: bool = True, symmetry: bool = False, stubborn: bool = False) -> Plan:
    """Find a plan for ``task``.

    ``config`` (a name of :data:`CONFIGS`) replaces ``search``, ``heuristic``, ``weight``
    and ``preferred``; with neither ``config`` nor ``search``/``heuristic`` the plan is
    found with :data:`DEFAULT_CONFIG` (lama-first), and a missing one of
    ``search``/``heuristic`` is taken from it. Raises :class:`~tooluse.errors.UnknownName` for a bad
    ``search``/``heuristic``/``config``, :class:`~tooluse.errors.NoPlanFound` (saying
    why) when no plan exists, and :class:`~tooluse.errors.LimitReached` when
    ``time_limit`` (seconds) or ``memory_limit`` (MiB of peak resident memory) is
    reached. ``weight`` is used by ``wastar`` only. ``progress(expanded, generated)`` is
    called every ``progress_every`` expansions. ``symmetry`` searches over states made
    canonical under the task's interchangeable objects (:mod:`.symmetry`; the plan is
    mapped back to the real states) and ``stubborn`` expands only the operators of a
    strong stubborn set (:mod:`.stubborn`); both keep plans optimal.
    """
    chosen = resolve_config(config, search, heuristic)
    search, heuristic = chosen.search, chosen.heuristic
    if config is not None or chosen is CONFIGS[DEFAULT_CONFIG]:
        weight, preferred, symmetry, stubborn = (
            chosen.weight, chosen.preferred, chosen.symmetry, chosen.stubborn)
    if config is not None and heuristic == "lmcut" and task.has_conditional_effects:
        heuristic = "hmax"  # a named configuration: LM-cut does not cover conditional effects
        _log.info("%s: h^max instead of LM-cut (the task has conditional effects)", config)
    if search not in SEARCHES:
        raise UnknownName("search", search, SEARCHES)
    if heuristic not in HEURISTICS:
        raise UnknownName("heuristic", heuristic, HEURISTICS)
    budget = Budget(time_limit, memory_limit)
    if not weight >= 1:
        raise InputError(f"weight must be >= 1, got {weight!r}")
    reason = explain_unreachable_goal(task)
    if reason is not None:
        raise NoPlanFound(f"no plan for problem '{task.name}': {reason}")
    start = time.perf_counter()
    h = HEURISTICS[heuristic](task) if USES_HEURISTIC[search] else None
    built = time.perf_counter()
    budget.check(f"building the heuristic {heuristic}")
    time_limit = budget.remaining()
    options = SearchOptions(weight=weight, time_limit=time_limit, preferred=preferred,
                            memory_limit=memory_limit, progress=progress,
                            progress_every=progress_every)
    if symmetry or stubborn:
        from .pruned_space import ReducedProblem
        from .stubborn import stubborn_sets
        from .symmetry import find_symmetries
        reduced = ReducedProblem(task, stubborn_sets(task) if stubborn else None,
                                 find_symmetries(task) if symmetry else None)
        result = SEARCHES[search](reduced, h, options)
        if result.path is not None:
            result = replace(result, path=reduced.lift(result.path))
    else:
        result = SEARCHES[search](without_irrelevant_facts(task), h, options)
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
    times = {"heuristic": built - start, "search": time.perf_counter() - built}
    return Plan(actions, cost, result.stats, search, heuristic, times)


MAX_PDDL_BYTES = 64 * 1024 * 1024  # a PDDL file larger than this is refused before reading


def read_text(path: str) -> str:
    """A file's text; a missing, non-regular (FIFO, device), non-UTF-8 file or one over
    ``MAX_PDDL_BYTES`` becomes :class:`PDDLFileError` naming it (never blocks)."""
    try:
        return read_text_bounded(path, MAX_PDDL_BYTES)
    except UnreadableFile as exc:
        raise PDDLFileError(path, exc.reason) from None


def solve_problem(domain: Domain, problem: Problem, search: str | None = None,
                  heuristic: str | None = None, time_limit: float | None = None,
                  budget: Budget | None = None, excluded: Iterable[str] = (),
                  **options: object) -> tuple[Task, Plan]:
    """Ground and solve a parsed problem without the ``excluded`` ground actions (names
    such as ``"(pick screw1 tray1)"``); ``options`` go to :func:`plan`. ``time_limit``
    and ``options["memory_limit"]`` (or an already running ``budget``) hold for grounding,
    building the task and the heuristic, and the search. The plan's ``times`` add
    ``ground``."""
    if budget is None:
        budget = Budget(time_limit, options.get("memory_limit"))  # type: ignore[arg-type]
    start = time.perf_counter()
    task = ground(domain, problem, budget=budget, excluded=excluded)
    grounded = time.perf_counter()
    budget.check("grounding")
    result = plan(task, search, heuristic, budget.remaining(), **options)  # type: ignore[arg-type]
    return task, replace(result, times={"ground": grounded - start, **result.times})


def solve_files(domain_path: str, problem_path: str, search: str | None = None,
                heuristic: str | None = None, time_limit: float | None = None,
                **options: Any) -> tuple[Task, Plan]:
    """Read, ground and solve a domain/problem file pair; ``options`` go to :func:`plan`
    (``config``, ``memory_limit``, ``progress`` ...). The plan's ``times`` include
    ``parse`` and ``ground``; ``time_limit`` and ``memory_limit`` hold for every phase
    (parsing, normalizing, grounding, building the task and the heuristic, search)."""
    budget = Budget(time_limit, options.get("memory_limit"))  # type: ignore[arg-type]
    domain = parse_domain(read_text(domain_path), domain_path)
    budget.check("parsing the domain")
    problem = parse_problem(read_text(problem_path), problem_path, domain)
    budget.check("parsing the problem")
    parsed = time.perf_counter()
    task, result = solve_problem(domain, problem, search, heuristic, budget=budget, **options)
    return task, replace(result, times={"parse": parsed - budget.start, **result.times})
