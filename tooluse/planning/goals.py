"""User goals: ``"(and (screwed screw1 hole1) (handempty))"`` -> a checked formula."""

from __future__ import annotations

from collections.abc import Mapping

from tooluse.errors import PDDLSyntaxError, UnknownName

from .pddl.ast import Domain, Formula
from .pddl.formulas import Scope, parse_formula
from .pddl.sexpr import read_sexprs

__all__ = ["parse_goal"]


def parse_goal(text: str, domain: Domain, objects: Mapping[str, str], source: str = "goal"
               ) -> Formula:
    """Parse a goal over ``objects`` (name -> type) and the domain's constants.

    Errors carry ``source:line:column``: :class:`~tooluse.errors.PDDLSyntaxError` for
    bad text, :class:`~tooluse.planning.exceptions.UnknownPDDLName` (an
    :class:`~tooluse.errors.UnknownName`) for unknown predicates or objects, and
    :class:`~tooluse.errors.PDDLSemanticError` for a wrong arity or argument type
    (naming the expected type and the objects of that type).
    """
    terms: dict[str, tuple[str, ...]] = {c: (t,) for c, t in domain.constants.items()}
    for name, type_name in objects.items():
        if type_name.lower() not in domain.types:
            raise UnknownName("type", type_name, domain.types, where=f"{source}: object '{name}'")
        terms[name.lower()] = (type_name.lower(),)
    exprs = read_sexprs(text, source)
    if not exprs:
        raise PDDLSyntaxError(source, 1, 1, "expected a goal like '(and (pred obj ...) ...)' but "
                                            "found nothing")
    if len(exprs) > 1:
        extra = exprs[1]
        raise PDDLSyntaxError(source, extra.line, extra.column,
                              f"expected one goal formula but found another one starting with "
                              f"{extra.describe()} (wrap several facts in '(and ...)')")
    return parse_formula(exprs[0], Scope(source, domain, terms, "goal"))
