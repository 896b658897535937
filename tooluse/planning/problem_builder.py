"""Build a :class:`~.pddl.ast.Problem` from Python values, checked like a parsed one."""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping

from tooluse.errors import UnknownName, format_choices

from .exceptions import ProblemDefinitionError
from .pddl.ast import (EQUALITY, And, Atom, AtomFormula, Domain, Exists, Forall, Formula, Not, Or, Problem,
                       format_atom)

__all__ = ["make_problem"]

_NAME = re.compile(r"^[a-z][a-z0-9_\-]*$")


def _check_name(name: str, what: str) -> str:
    lowered = name.lower()
    if not _NAME.match(lowered):
        raise ProblemDefinitionError(f"invalid {what} name {name!r}: a PDDL name starts with a "
                                     f"letter and has only letters, digits, '-' and '_'")
    return lowered


def _check_atom(domain: Domain, objects: Mapping[str, str], atom: Atom, where: str) -> Atom:
    if not atom:
        raise ProblemDefinitionError(f"{where}: empty atom")
    atom = tuple(a.lower() for a in atom)
    pred = domain.predicates.get(atom[0])
    if pred is None:
        raise UnknownName("predicate", atom[0], domain.predicates, where=f"{where} {format_atom(atom)}")
    args = atom[1:]
    if len(args) != pred.arity:
        raise ProblemDefinitionError(f"{where} {format_atom(atom)}: predicate '{pred.name}' takes "
                                     f"{pred.arity} arguments {pred.signature()} but got {len(args)}")
    for k, (param, arg) in enumerate(zip(pred.params, args)):
        if arg not in objects:
            raise UnknownName("object", arg, objects, where=f"{where} {format_atom(atom)}")
        if not domain.is_subtype(objects[arg], param.types):
            of_type = [o for o, t in objects.items() if domain.is_subtype(t, param.types)]
            raise ProblemDefinitionError(
                f"{where} {format_atom(atom)}: argument {k + 1} of {pred.signature()} must be of "
                f"type {param.type_text}, but '{arg}' is of type {objects[arg]} (objects of type "
                f"{param.type_text}: {format_choices(of_type)})")
    return atom


def _check_goal(domain: Domain, objects: Mapping[str, str], goal: Formula) -> None:
    """Check a goal's atoms against the objects; quantified variables (``forall``,
    ``exists``) are checked as objects of their declared type within their scope."""
    if isinstance(goal, (And, Or)):
        for part in goal.parts:
            _check_goal(domain, objects, part)
    elif isinstance(goal, Not):
        _check_goal(domain, objects, goal.arg)
    elif isinstance(goal, (Forall, Exists)):
        scope = dict(objects)
        for param in goal.params:
            if not param.types or param.types[0] not in domain.types:
                raise UnknownName("type", param.types[0] if param.types else "?", domain.types,
                                  where=f"goal variable {param.name}")
            scope[param.name] = param.types[0]
        _check_goal(domain, scope, goal.body)
    elif isinstance(goal, AtomFormula):
        if goal.predicate == EQUALITY:
            for arg in goal.args:
                if arg not in objects:
                    raise UnknownName("object", arg, objects, where="goal")
        else:
            _check_atom(domain, objects, (goal.predicate, *goal.args), "goal")
    else:
        text = goal.to_pddl() if hasattr(goal, "to_pddl") else type(goal).__name__
        raise ProblemDefinitionError(
            f"unsupported goal formula {text[:60]!r}: a goal may use and, or, not, forall, exists "
            "and atoms"
        )


def make_problem(domain: Domain, name: str, objects: Mapping[str, str], init: Iterable[Atom],
                 goal: Formula) -> Problem:
    """A problem of ``domain``: ``objects`` maps name -> type (domain constants are
    available too), ``init`` lists the true atoms, ``goal`` comes from
    :func:`~tooluse.planning.parse_goal`. Names are lowercased (PDDL is case-insensitive).
    """
    problem_name = _check_name(name, "problem")
    own: dict[str, str] = {}
    for obj, type_name in objects.items():
        obj_name = _check_name(obj, "object")
        t = type_name.lower()
        if t not in domain.types:
            raise UnknownName("type", type_name, domain.types, where=f"object '{obj_name}'")
        constant_type = domain.constants.get(obj_name)
        if constant_type is not None and constant_type != t:
            raise ProblemDefinitionError(f"object '{obj_name}' of type {t} clashes with the "
                                         f"domain constant of type {constant_type}")
        own[obj_name] = t
    everything = dict(domain.constants)
    everything.update(own)
    atoms = frozenset(_check_atom(domain, everything, tuple(a), "init atom") for a in init)
    _check_goal(domain, everything, goal)
    return Problem(problem_name, domain.name, own, atoms, goal, (), f"<problem {problem_name}>")
