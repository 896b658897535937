"""Symbolic planning (standard library only): PDDL -> grounded task -> plan.

Typical use::

    domain = parse_domain(text, "tooluse.pddl")
    goal = parse_goal("(and (screwed screw1 hole1) (handempty))", domain, objects)
    problem = make_problem(domain, "p1", objects, init_atoms, goal)
    task = ground(domain, problem)
    result = plan(task)  # lama-first; or config="optimal", or search=..., heuristic=...
    text = write_plan(result.actions)
"""

from __future__ import annotations

from .api import CONFIGS, DEFAULT_CONFIG, Config, Plan, plan, solve_files, solve_problem
from .exceptions import PDDLFileError, ProblemDefinitionError, UnknownPDDLName
from .grounding import ground
from .heuristics import HEURISTICS
from .pddl.ast import Atom, Domain, Formula, Problem, format_atom
from .pddl.parser import SUPPORTED_REQUIREMENTS, parse_domain, parse_problem
from .plan_io import read_plan, write_plan
from .search import SEARCHES, SearchStats
from .task import Operator, State, Task

TYPE_CHECKING = False
if TYPE_CHECKING:  # the lazily imported names below, for type checkers
    from .goals import parse_goal
    from .problem_builder import make_problem
    from .problem_writer import write_problem
    from .replay import operators_of
    from .validate import ValidationResult, validate_plan

__all__ = [
    "Atom", "format_atom", "Domain", "Problem", "Formula",
    "parse_domain", "parse_problem", "parse_goal", "make_problem", "write_problem",
    "SUPPORTED_REQUIREMENTS",
    "ground", "Task", "Operator", "State",
    "SEARCHES", "HEURISTICS", "CONFIGS", "DEFAULT_CONFIG", "Config", "plan", "solve_problem", "Plan", "SearchStats",
    "write_plan", "read_plan", "validate_plan", "ValidationResult", "solve_files",
    "operators_of",
    "UnknownPDDLName", "PDDLFileError", "ProblemDefinitionError",
]

if TYPE_CHECKING:  # the lazy names below, for the type checker
    from .goals import parse_goal
    from .problem_builder import make_problem
    from .problem_writer import write_problem
    from .validate import ValidationResult, validate_plan

#: Names imported on first use (PEP 562), so ``python -m tooluse.planning`` starts fast.
_LAZY = {
    "parse_goal": ".goals", "make_problem": ".problem_builder",
    "write_problem": ".problem_writer", "validate_plan": ".validate",
    "ValidationResult": ".validate", "operators_of": ".replay",
}


def __getattr__(name: str) -> object:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'tooluse.planning' has no attribute '{name}'")
    import importlib
    value = getattr(importlib.import_module(module, __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))
