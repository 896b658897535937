"""PDDL text -> :class:`~.ast.Domain` and :class:`~.ast.Problem`.

Supported: every requirement of :data:`SUPPORTED_REQUIREMENTS` (``:adl`` with
quantifiers, disjunctions and conditional effects, ``:derived-predicates``,
``:action-costs`` with static cost functions and ``(:metric minimize
(total-cost))``), types with inheritance and ``either``, constants. Anything else
raises :class:`~tooluse.errors.PDDLSemanticError` at its position, naming the
requirement it needs.
"""

from __future__ import annotations

import math

from ..lazy_logger import get_logger
from ..frozen_dataclass import replace

from tooluse.errors import PDDLSyntaxError

from .ast import (ROOT_TYPE, TOTAL_COST, TRUE, Action, Atom, AtomFormula, Axiom, Domain, Loc,
                  Problem, TypedName)
from .declarations import SUPPORTED_REQUIREMENTS, check_types, err, name_token, sem, typed_list
from .declarations import functions as read_functions
from .declarations import objects as read_objects
from .declarations import predicates as read_predicates
from .declarations import requirements as read_requirements
from .declarations import types as read_types
from .formulas import Scope, parse_atom, parse_effect, parse_formula
from .lexer import Token
from .sexpr import SECTION_KEYWORDS, SExpr, SList, read_sexprs
from ..exceptions import UnknownPDDLName

__all__ = ["parse_domain", "parse_problem", "SUPPORTED_REQUIREMENTS"]

_log = get_logger(__name__)

_UNSUPPORTED_SECTIONS = {
    ":axiom": ":derived-predicates", ":durative-action": ":durative-actions",
    ":constraints": ":constraints",
}


def _action(file: str, section: SList, domain: Domain) -> Action:
    items = section.items
    name = name_token(file, items[1], "an action name").text if len(items) > 1 else None
    if name is None:
        raise err(file, section, "expected an action name after ':action'")
    fields: dict[str, SExpr] = {}
    i = 2
    while i < len(items):
        key = items[i]
        if isinstance(key, SList) and key.head in SECTION_KEYWORDS:
            raise err(file, key, f"expected ')' but found {key.describe()}")
        key = name_token(file, key, f"a keyword (:parameters, :precondition, :effect) in action '{name}'")
        if key.text not in (":parameters", ":precondition", ":effect"):
            raise sem(file, key, f"unknown keyword '{key.text}' in action '{name}'; valid "
                                  f"choices: :effect, :parameters, :precondition")
        if i + 1 >= len(items):
            raise err(file, key, f"expected a value after '{key.text}' in action '{name}'")
        fields[key.text] = items[i + 1]
        i += 2
    params_node = fields.get(":parameters")
    entries = []
    if params_node is not None:
        if not isinstance(params_node, SList):
            raise err(file, params_node, f"expected '(' after :parameters in action '{name}'")
        entries = typed_list(file, params_node.items, True, f"parameters of action '{name}'")
        check_types(file, domain, entries, f"parameters of action '{name}'")
    params = tuple(TypedName(t.text, types, Loc(file, t.line, t.column)) for t, types, _ in entries)
    if len({p.name for p in params}) != len(params):
        raise sem(file, section, f"action '{name}' has a repeated parameter")
    terms: dict[str, tuple[str, ...]] = {c: (t,) for c, t in domain.constants.items()}
    terms.update({p.name: p.types for p in params})
    pre_scope = Scope(file, domain, terms, f"precondition of action '{name}'")
    eff_scope = Scope(file, domain, terms, f"effect of action '{name}'")
    pre = parse_formula(fields[":precondition"], pre_scope) if ":precondition" in fields else None
    eff = parse_effect(fields[":effect"], eff_scope) if ":effect" in fields else None
    return Action(name, params, pre or TRUE, eff or TRUE, Loc(file, section.line, section.column))


def _axiom(file: str, section: SList, domain: Domain) -> Axiom:
    """``(:derived (head ?x - t ...) body)``; the head must be a declared predicate."""
    if len(section.items) != 3 or not isinstance(section.items[1], SList):
        raise err(file, section, "expected '(:derived (predicate ?x ...) formula)'")
    head = section.items[1]
    name = head.head
    pred = domain.predicates.get(name) if name is not None else None
    if name is None or pred is None:
        raise UnknownPDDLName(file, head.line, head.column, "predicate", name or "(",
                              domain.predicates, "a :derived head")
    entries = typed_list(file, head.items[1:], True, f"the head of derived predicate '{name}'")
    check_types(file, domain, entries, f"derived predicate '{name}'")
    if len(entries) != pred.arity:
        raise sem(file, head, f"derived predicate '{name}' takes {pred.arity} arguments "
                              f"{pred.signature()} but its head has {len(entries)}")
    params = tuple(TypedName(t.text, types if type_node is not None else declared.types,
                             Loc(file, t.line, t.column))
                   for (t, types, type_node), declared in zip(entries, pred.params))
    terms: dict[str, tuple[str, ...]] = {c: (t,) for c, t in domain.constants.items()}
    terms.update({p.name: p.types for p in params})
    body = parse_formula(section.items[2], Scope(file, domain, terms,
                                                   f"derived predicate '{name}'"))
    return Axiom(name, params, body, Loc(file, section.line, section.column))


def _root(file: str, text: str, kind: str) -> tuple[SList, str, list[SList]]:
    exprs = read_sexprs(text, file)
    if not exprs:
        raise PDDLSyntaxError(file, 1, 1, "expected '(define' but found end of file")
    root = exprs[0]
    if not isinstance(root, SList) or root.head != "define":
        raise err(file, root, f"expected '(define' but found {root.describe()}")
    if len(exprs) > 1:
        raise err(file, exprs[1], f"unexpected {exprs[1].describe()} after the end of the {kind}")
    if len(root.items) < 2 or not isinstance(root.items[1], SList) or root.items[1].head != kind:
        node = root.items[1] if len(root.items) > 1 else root
        raise err(file, node, f"expected '({kind} name)' after '(define'")
    header = root.items[1]
    name = name_token(file, header.items[1], f"a {kind} name").text if len(header.items) > 1 else ""
    if not name:
        raise err(file, header, f"expected a {kind} name")
    sections = []
    for item in root.items[2:]:
        if not isinstance(item, SList) or item.head is None or not item.head.startswith(":"):
            raise err(file, item, f"expected a section like '(:{'action' if kind == 'domain' else 'init'}' "
                                   f"but found {item.describe()}")
        sections.append(item)
    return root, name, sections


def parse_domain(text: str, filename: str = "<string>") -> Domain:
    """Read a domain; errors name ``filename:line:column``."""
    _, name, sections = _root(filename, text, "domain")
    domain = Domain(name, (), {ROOT_TYPE: None}, {}, {}, (), filename)
    allowed = (":requirements", ":types", ":constants", ":predicates", ":functions")
    seen: set[str] = set()
    actions: list[SList] = []
    derived: list[SList] = []
    for section in sections:
        key = section.head
        if key == ":action":
            actions.append(section)
            continue
        if key == ":derived":
            derived.append(section)
            continue
        if key in _UNSUPPORTED_SECTIONS:
            raise sem(filename, section, f"'{key}' needs the requirement "
                                          f"{_UNSUPPORTED_SECTIONS[key]}, which is not supported")
        if key not in allowed:
            raise sem(filename, section, f"unknown domain section '{key}'; valid choices: "
                                          f":action, :derived, {', '.join(allowed)}")
        if key in seen:
            raise sem(filename, section, f"section '{key}' appears twice")
        seen.add(key)
        if key == ":requirements":
            domain = replace(domain, requirements=read_requirements(filename, section))
        elif key == ":types":
            domain = replace(domain, types=read_types(filename, section))
        elif key == ":constants":
            domain = replace(domain, constants=read_objects(filename, section, domain, {}, ":constants"))
        elif key == ":functions":
            domain = replace(domain, functions=read_functions(filename, section, domain))
        else:
            domain = replace(domain, predicates=read_predicates(filename, section, domain))
    domain = replace(domain, axioms=tuple(_axiom(filename, d, domain) for d in derived))
    parsed = [_action(filename, a, domain) for a in actions]
    names = [a.name for a in parsed]
    for a, node in zip(parsed, actions):
        if names.count(a.name) > 1:
            raise sem(filename, node, f"action '{a.name}' is declared twice")
    domain = replace(domain, actions=tuple(parsed))
    _log.debug("parsed domain %s: %d types, %d predicates, %d actions", name,
               len(domain.types), len(domain.predicates), len(domain.actions))
    return domain


def parse_problem(text: str, filename: str, domain: Domain) -> Problem:
    """Read a problem of ``domain``; errors name ``filename:line:column``."""
    root, name, sections = _root(filename, text, "problem")
    domain_name: str | None = None
    reqs: tuple[str, ...] = ()
    objects: dict[str, str] = {}
    init: set[Atom] = set()
    goal = None
    seen: set[str] = set()
    allowed = (":domain", ":requirements", ":objects", ":init", ":goal", ":metric")
    numeric: dict[tuple[str, ...], float] = {}
    metric = False
    for section in sections:
        key = section.head
        if key in _UNSUPPORTED_SECTIONS:
            raise sem(filename, section, f"'{key}' needs the requirement "
                                          f"{_UNSUPPORTED_SECTIONS[key]}, which is not supported")
        if key not in allowed:
            raise sem(filename, section, f"unknown problem section '{key}'; valid choices: "
                                          f"{', '.join(allowed)}")
        if key in seen:
            raise sem(filename, section, f"section '{key}' appears twice")
        seen.add(key)
        if key == ":domain":
            token = name_token(filename, section.items[1] if len(section.items) > 1 else section,
                          "a domain name")
            if token.text != domain.name:
                raise sem(filename, token, f"problem is for domain '{token.text}' but the "
                                            f"domain is '{domain.name}'")
            domain_name = token.text
        elif key == ":requirements":
            reqs = read_requirements(filename, section)
        elif key == ":objects":
            objects = read_objects(filename, section, domain, dict(domain.constants), ":objects")
        elif key == ":metric":
            metric = _metric(filename, section)
        else:
            terms = {c: (t,) for c, t in domain.constants.items()}
            terms.update({o: (t,) for o, t in objects.items()})
            if key == ":init":
                scope = Scope(filename, domain, terms, ":init")
                for item in section.items[1:]:
                    if isinstance(item, SList) and item.head == "=":
                        fluent, value = _numeric_init(filename, item, scope)
                        numeric[fluent] = value
                    else:
                        init.add(_init_atom(filename, item, scope))
            else:
                if len(section.items) != 2:
                    raise err(filename, section, "expected exactly one formula in :goal")
                goal = parse_formula(section.items[1], Scope(filename, domain, terms, "goal"))
    if domain_name is None:
        raise err(filename, root, "the problem has no '(:domain name)'")
    if goal is None:
        raise err(filename, root, "the problem has no ':goal'")
    return Problem(name, domain_name, objects, frozenset(init), goal, reqs, filename, numeric,
                   metric)


def _metric(file: str, section: SList) -> bool:
    items = section.items[1:]
    if (len(items) == 2 and isinstance(items[0], Token) and items[0].text == "minimize"
            and isinstance(items[1], SList) and items[1].head == TOTAL_COST
            and len(items[1].items) == 1):
        return True
    raise sem(file, section, "only '(:metric minimize (total-cost))' is supported (other "
                              "metrics need the requirement :numeric-fluents, which is not "
                              "supported)")


def _numeric_init(file: str, item: SList, scope: Scope) -> tuple[tuple[str, ...], float]:
    """``(= (road-length a b) 7)`` or ``(= (total-cost) 0)`` in :init."""
    if len(item.items) != 3 or not isinstance(item.items[1], SList) \
            or not isinstance(item.items[2], Token):
        raise sem(file, item, "expected '(= (function obj ...) number)' in :init")
    fterm, value = item.items[1], item.items[2]
    fname = fterm.head
    if fname is None or (fname != TOTAL_COST and fname not in scope.domain.functions):
        raise UnknownPDDLName(file, fterm.line, fterm.column, "function", fname or "(",
                              scope.domain.functions, ":init")
    args = []
    for a in fterm.items[1:]:
        tok = name_token(file, a, "an object")
        if tok.text not in scope.terms:
            raise UnknownPDDLName(file, tok.line, tok.column, "object", tok.text,
                                  scope.terms, ":init")
        args.append(tok.text)
    try:
        number = float(value.text)
    except ValueError:
        raise sem(file, value, f"expected a number but found '{value.text[:60]}'") from None
    if not math.isfinite(number):
        raise sem(file, value, f"expected a finite number but found '{value.text[:60]}'")
    return (fname, *args), number


def _init_atom(file: str, item: SExpr, scope: Scope) -> Atom:
    head = item.head if isinstance(item, SList) else None
    if head is None or not isinstance(item, SList):
        raise err(file, item, f"expected an atom like '(pred obj ...)' in :init but found "
                               f"{item.describe()}")
    if head in SECTION_KEYWORDS:
        raise err(file, item, f"expected ')' but found {item.describe()}")
    if head == "not":
        raise sem(file, item, "':init' lists true atoms only; 'not' is not allowed there")
    if head == "=":
        raise sem(file, item, "'=' in ':init' needs the requirement :numeric-fluents, "
                               "which is not supported")
    atom: AtomFormula = parse_atom(item, scope)
    return (atom.predicate, *atom.args)
