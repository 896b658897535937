"""S-expressions -> formulas and effects, with every name and type checked.

One :class:`Scope` says which predicates, variables and objects may appear and
names the place (``precondition of action 'pick'``, ``goal``) for messages.
Objects are checked strictly (an object must be of the parameter's type);
variables loosely (their type must be compatible: one a subtype of the other),
because domains routinely test ``(in-use ?m)`` for a ``?m - movable``.
Constructs of a requirement we do not support raise a
:class:`~tooluse.errors.PDDLSemanticError` naming the requirement.
"""

from __future__ import annotations

import math

from collections.abc import Mapping
from ..frozen_dataclass import frozen
from typing import Literal

from tooluse.errors import PDDLSemanticError, PDDLSyntaxError, format_choices

from ..exceptions import UnknownPDDLName
from .ast import (EQUALITY, TOTAL_COST, TRUE, And, AtomFormula, Domain, Exists, Forall, Formula,
                  Increase, Loc, Not, Or, Predicate, TypedName, When)
from .declarations import typed_list
from .lexer import Token
from .sexpr import SExpr, SList

__all__ = ["Scope", "parse_formula", "parse_effect", "parse_atom", "UNSUPPORTED_CONNECTIVES"]

#: Connectives we can read the name of but do not handle -> the requirement they need
#: (``or``/``exists``/``imply`` are listed for effects, where they are never allowed).
UNSUPPORTED_CONNECTIVES: dict[str, str] = {
    "or": ":disjunctive-preconditions",
    "exists": ":existential-preconditions",
    "imply": ":disjunctive-preconditions",
    "decrease": ":numeric-fluents",
    "assign": ":numeric-fluents",
    "scale-up": ":numeric-fluents",
    "scale-down": ":numeric-fluents",
    "<": ":numeric-fluents",
    ">": ":numeric-fluents",
    "<=": ":numeric-fluents",
    ">=": ":numeric-fluents",
    "preference": ":preferences",
}

Part = Literal["precondition", "effect", "goal", "init"]


@frozen
class Scope:
    """What a formula may mention. ``terms`` maps variables and objects to their types."""

    file: str
    domain: Domain
    terms: Mapping[str, tuple[str, ...]]
    context: str

    def loc(self, node: SExpr) -> Loc:
        return Loc(self.file, node.line, node.column)

    def fail(self, node: SExpr, message: str) -> PDDLSemanticError:
        return PDDLSemanticError(self.file, node.line, node.column, f"{message} in {self.context}")

    def objects_of(self, types: tuple[str, ...]) -> list[str]:
        return sorted(
            n for n, t in self.terms.items()
            if not n.startswith("?") and any(self.domain.is_subtype(x, types) for x in t)
        )


def _unsupported(scope: Scope, node: SList, keyword: str) -> PDDLSemanticError:
    requirement = UNSUPPORTED_CONNECTIVES[keyword]
    return scope.fail(node, f"'{keyword}' needs the requirement {requirement}, which is not supported")


def _expect_list(scope: Scope, node: SExpr, what: str) -> SList:
    if not isinstance(node, SList):
        raise PDDLSyntaxError(scope.file, node.line, node.column,
                              f"expected '(' starting {what} but found {node.describe()}")
    return node


def _check_term(scope: Scope, token: SExpr, position: int, pred: Predicate | None) -> str:
    if not isinstance(token, Token):
        raise scope.fail(token, "expected an object or a variable but found '('")
    name = token.text
    if name not in scope.terms:
        kind = "variable" if name.startswith("?") else "object"
        choices = [n for n in scope.terms if n.startswith("?") == (kind == "variable")]
        raise UnknownPDDLName(scope.file, token.line, token.column, kind, name, choices,
                              scope.context)
    if pred is None:  # equality: any two terms
        return name
    wanted = pred.params[position].types
    have = scope.terms[name]
    # strict, as PDDL readers such as Unified Planning are: every type the term may have
    # must be a subtype of the parameter's type (a variable of a supertype is an error)
    if not all(scope.domain.is_subtype(t, wanted) for t in have):
        expected = pred.params[position].type_text
        have_text = have[0] if len(have) == 1 else "(either " + " ".join(have) + ")"
        raise scope.fail(
            token,
            f"argument {position + 1} of {pred.signature()} must be of type {expected}, but "
            f"'{name}' is of type {have_text} (objects of type {expected}: "
            f"{format_choices(scope.objects_of(wanted))})",
        )
    return name


def parse_atom(node: SList, scope: Scope) -> AtomFormula:
    """``(pred t1 ... tn)`` or ``(= t1 t2)`` with its names, arity and types checked."""
    head = node.items[0] if node.items else None
    if not isinstance(head, Token):
        raise scope.fail(node, "expected a predicate name after '('")
    name = head.text
    args = node.items[1:]
    if name == EQUALITY:
        if len(args) != 2:
            raise scope.fail(node, f"'=' takes 2 arguments but got {len(args)}")
        if any(isinstance(a, SList) for a in args):
            raise scope.fail(node, "'=' on numeric expressions needs :numeric-fluents, "
                                   "which is not supported")
        return AtomFormula(EQUALITY, tuple(_check_term(scope, a, i, None)
                                           for i, a in enumerate(args)), scope.loc(node))
    pred = scope.domain.predicates.get(name)
    if pred is None:
        raise UnknownPDDLName(scope.file, head.line, head.column, "predicate", name,
                              scope.domain.predicates, scope.context)
    if len(args) != pred.arity:
        raise scope.fail(node, f"predicate '{name}' takes {pred.arity} argument"
                               f"{'' if pred.arity == 1 else 's'} {pred.signature()} but got "
                               f"{len(args)}")
    terms = tuple(_check_term(scope, a, i, pred) for i, a in enumerate(args))
    return AtomFormula(name, terms, scope.loc(node))


def _quantifier_scope(lst: SList, scope: Scope, keyword: str) -> tuple[tuple[TypedName, ...], Scope]:
    if len(lst.items) != 3:
        raise scope.fail(lst, f"'{keyword}' takes a variable list and a formula but got "
                              f"{len(lst.items) - 1} arguments")
    var_node = _expect_list(scope, lst.items[1], f"the variables of '{keyword}'")
    entries = typed_list(scope.file, var_node.items, True, f"the variables of '{keyword}'")
    for token, types, type_node in entries:
        for t in types:
            if t not in scope.domain.types:
                node = type_node if type_node is not None else token
                raise UnknownPDDLName(scope.file, node.line, node.column, "type", t,
                                      scope.domain.types, scope.context)
    params = tuple(TypedName(t.text, types, Loc(scope.file, t.line, t.column))
                   for t, types, _ in entries)
    terms = dict(scope.terms)
    terms.update({p.name: p.types for p in params})
    return params, Scope(scope.file, scope.domain, terms, scope.context)


def parse_formula(node: SExpr, scope: Scope) -> Formula:
    """A precondition, goal or axiom body: ``and or not imply exists forall``, atoms, ``=``."""
    lst = _expect_list(scope, node, "a formula")
    if not lst.items:
        return TRUE
    head = lst.head
    loc = scope.loc(lst)
    if head == "and":
        return And(tuple(parse_formula(p, scope) for p in lst.items[1:]), loc)
    if head == "or":
        return Or(tuple(parse_formula(p, scope) for p in lst.items[1:]), loc)
    if head == "not":
        if len(lst.items) != 2:
            raise scope.fail(lst, f"'not' takes 1 argument but got {len(lst.items) - 1}")
        return Not(parse_formula(lst.items[1], scope), loc)
    if head == "imply":
        if len(lst.items) != 3:
            raise scope.fail(lst, f"'imply' takes 2 arguments but got {len(lst.items) - 1}")
        return Or((Not(parse_formula(lst.items[1], scope), loc),
                   parse_formula(lst.items[2], scope)), loc)
    if head in ("exists", "forall"):
        params, inner = _quantifier_scope(lst, scope, head)
        body = parse_formula(lst.items[2], inner)
        return (Exists if head == "exists" else Forall)(params, body, loc)
    if head in UNSUPPORTED_CONNECTIVES:
        raise _unsupported(scope, lst, head)
    return parse_atom(lst, scope)


def _cost_value(lst: SList, scope: Scope) -> Increase:
    if len(lst.items) != 3:
        raise scope.fail(lst, f"'increase' takes 2 arguments but got {len(lst.items) - 1}")
    target = lst.items[1]
    if not isinstance(target, SList) or target.head != TOTAL_COST or len(target.items) != 1:
        raise scope.fail(target, "only '(increase (total-cost) ...)' is supported (other "
                                 "numeric effects need the requirement :numeric-fluents, which "
                                 "is not supported)")
    value = lst.items[2]
    if isinstance(value, Token):
        try:
            number = float(value.text)
        except ValueError:
            raise scope.fail(value, f"expected a number or a function term as the cost but "
                                    f"found '{value.text}'") from None
        if not math.isfinite(number):
            raise scope.fail(value, f"an action cost must be a finite number, got {value.text[:60]}")
        if number < 0:
            raise scope.fail(value, f"an action cost must not be negative, got {value.text}")
        return Increase(number, scope.loc(lst))
    fname = value.head
    func = scope.domain.functions.get(fname) if fname is not None else None
    if fname is None or func is None:
        raise UnknownPDDLName(scope.file, value.line, value.column, "function", fname or "(",
                              scope.domain.functions, scope.context)
    args = value.items[1:]
    if len(args) != func.arity:
        raise scope.fail(value, f"function '{fname}' takes {func.arity} arguments but got "
                                f"{len(args)}")
    terms = tuple(_check_term(scope, a, i, func) for i, a in enumerate(args))
    return Increase((fname, *terms), scope.loc(lst))


def parse_effect(node: SExpr, scope: Scope) -> Formula:
    """An effect: ``and``, atoms (adds), ``not`` atoms (deletes), ``forall``, ``when`` and
    ``(increase (total-cost) ...)``."""
    lst = _expect_list(scope, node, "an effect")
    if not lst.items:
        return TRUE
    head = lst.head
    loc = scope.loc(lst)
    if head == "and":
        return And(tuple(parse_effect(p, scope) for p in lst.items[1:]), loc)
    if head == "forall":
        params, inner = _quantifier_scope(lst, scope, head)
        return Forall(params, parse_effect(lst.items[2], inner), loc)
    if head == "when":
        if len(lst.items) != 3:
            raise scope.fail(lst, f"'when' takes 2 arguments but got {len(lst.items) - 1}")
        cond = parse_formula(lst.items[1], scope)
        effect = parse_effect(lst.items[2], scope)
        if _has_nested_when(effect):
            raise scope.fail(lst, "a 'when' inside a 'when' is not allowed")
        return When(cond, effect, loc)
    if head == "increase":
        return _cost_value(lst, scope)
    if head in UNSUPPORTED_CONNECTIVES:
        if head in ("or", "exists", "imply"):
            raise scope.fail(lst, f"'{head}' cannot be an effect")
        raise _unsupported(scope, lst, head)
    if head == EQUALITY:
        raise scope.fail(lst, "'=' cannot be an effect")
    if head == "not":
        if len(lst.items) != 2:
            raise scope.fail(lst, f"'not' takes 1 argument but got {len(lst.items) - 1}")
        deleted = _expect_list(scope, lst.items[1], "the atom under 'not'")
        if deleted.head == EQUALITY or deleted.head in ("and", "not", "or", "forall", "when"):
            raise scope.fail(deleted, "only an atom can be deleted by an effect")
        return Not(parse_atom(deleted, scope), loc)
    atom = parse_atom(lst, scope)
    if atom.predicate in scope.domain.derived_predicates:
        raise scope.fail(lst, f"derived predicate '{atom.predicate}' cannot be an effect")
    return atom


def _has_nested_when(effect: Formula) -> bool:
    if isinstance(effect, When):
        return True
    if isinstance(effect, And):
        return any(_has_nested_when(p) for p in effect.parts)
    if isinstance(effect, Forall):
        return _has_nested_when(effect.body)
    return False
