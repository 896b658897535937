"""PDDL reading: lexer (tokens with positions), s-expressions, AST, parser."""

from .ast import Action, And, Atom, AtomFormula, Domain, Formula, Not, Predicate, Problem, TypedName, format_atom
from .parser import SUPPORTED_REQUIREMENTS, parse_domain, parse_problem

__all__ = [
    "Action", "And", "Atom", "AtomFormula", "Domain", "Formula", "Not", "Predicate", "Problem",
    "TypedName", "format_atom", "parse_domain", "parse_problem", "SUPPORTED_REQUIREMENTS",
]
