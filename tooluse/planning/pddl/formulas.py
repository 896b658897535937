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

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Literal

from tooluse.errors import PDDLSemanticError, PDDLSyntaxError, format_choices

from ..exceptions import UnknownPDDLName
from .ast import EQUALITY, And, AtomFormula, Domain, Formula, Loc, Not, Predicate, TRUE
from .lexer import Token
from .sexpr import SExpr, SList

__all__ = ["Scope", "parse_formula", "parse_effect", "parse_atom", "UNSUPPORTED_CONNECTIVES"]

#: Connectives we can read the name of but not handle yet -> the requirement they need.
UNSUPPORTED_CONNECTIVES: dict[str, str] = {
    "or": ":disjunctive-preconditions",
    "imply": ":disjunctive-preconditions",
    "exists": ":existential-preconditions",
    "forall": ":universal-preconditions",
    "when": ":conditional-effects",
    "increase": ":action-costs",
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


@dataclass(frozen=True)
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
    if name.startswith("?"):
        ok = scope.domain.compatible(have, wanted)
    else:
        ok = any(scope.domain.is_subtype(t, wanted) for t in have)
    if not ok:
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


def parse_formula(node: SExpr, scope: Scope) -> Formula:
    """A precondition or goal: a conjunction of (possibly negated) atoms and equalities."""
    lst = _expect_list(scope, node, "a formula")
    if not lst.items:
        return TRUE
    head = lst.head
    if head == "and":
        return And(tuple(parse_formula(p, scope) for p in lst.items[1:]), scope.loc(lst))
    if head == "not":
        if len(lst.items) != 2:
            raise scope.fail(lst, f"'not' takes 1 argument but got {len(lst.items) - 1}")
        inner = _expect_list(scope, lst.items[1], "the formula under 'not'")
        if inner.head in ("and", "not") or inner.head in UNSUPPORTED_CONNECTIVES:
            raise scope.fail(inner, "'not' of a compound formula needs the requirement "
                                    ":disjunctive-preconditions, which is not supported")
        return Not(parse_atom(inner, scope), scope.loc(lst))
    if head in UNSUPPORTED_CONNECTIVES:
        raise _unsupported(scope, lst, head)
    return parse_atom(lst, scope)


def parse_effect(node: SExpr, scope: Scope) -> Formula:
    """An effect: a conjunction of atoms (adds) and negated atoms (deletes)."""
    lst = _expect_list(scope, node, "an effect")
    if not lst.items:
        return TRUE
    head = lst.head
    if head == "and":
        return And(tuple(parse_effect(p, scope) for p in lst.items[1:]), scope.loc(lst))
    if head in UNSUPPORTED_CONNECTIVES:
        if head == "forall":
            raise scope.fail(lst, "'forall' effects need the requirement :conditional-effects, "
                                  "which is not supported")
        raise _unsupported(scope, lst, head)
    if head == EQUALITY:
        raise scope.fail(lst, "'=' cannot be an effect")
    if head == "not":
        if len(lst.items) != 2:
            raise scope.fail(lst, f"'not' takes 1 argument but got {len(lst.items) - 1}")
        inner = _expect_list(scope, lst.items[1], "the atom under 'not'")
        if inner.head == EQUALITY or inner.head in ("and", "not"):
            raise scope.fail(inner, "only an atom can be deleted by an effect")
        return Not(parse_atom(inner, scope), scope.loc(lst))
    return parse_atom(lst, scope)
