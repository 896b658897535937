"""Symbolic planning (standard library only): PDDL -> grounded task -> plan.

Typical use::

    domain = parse_domain(text, "tooluse.pddl")
    goal = parse_goal("(and (screwed screw1 hole1) (handempty))", domain, objects)
    problem = make_problem(domain, "p1", objects, init_atoms, goal)
    task = ground(domain, problem)
    result = plan(task, search="gbfs", heuristic="hff")
    text = write_plan(result.actions)
"""

from __future__ import annotations

from .api import Plan, plan, solve_files
from .exceptions import PDDLFileError, ProblemDefinitionError, UnknownPDDLName
from .goals import parse_goal
from .grounding import ground
from .heuristics import HEURISTICS
from .pddl.ast import Atom, Domain, Formula, Problem, format_atom
from .pddl.parser import SUPPORTED_REQUIREMENTS, parse_domain, parse_problem
from .plan_io import read_plan, write_plan
from .problem_builder import make_problem
from .problem_writer import write_problem
from .search import SEARCHES, SearchStats
from .task import Operator, State, Task
from .validate import ValidationResult, validate_plan

__all__ = [
    "Atom", "format_atom", "Domain", "Problem", "Formula",
    "parse_domain", "parse_problem", "parse_goal", "make_problem", "write_problem",
    "SUPPORTED_REQUIREMENTS",
    "ground", "Task", "Operator", "State",
    "SEARCHES", "HEURISTICS", "plan", "Plan", "SearchStats",
    "write_plan", "read_plan", "validate_plan", "ValidationResult", "solve_files",
    "UnknownPDDLName", "PDDLFileError", "ProblemDefinitionError",
]
