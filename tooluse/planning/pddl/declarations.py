"""Declarations of a domain or problem: requirements, types, objects, predicates.

Each helper reads one section's s-expression and names ``file:line:column``
in its errors.
"""

from __future__ import annotations

from tooluse.errors import PDDLSemanticError, PDDLSyntaxError

from ..exceptions import UnknownPDDLName
from .ast import ROOT_TYPE, Domain, Loc, Predicate, TypedName
from .lexer import Token
from .sexpr import SECTION_KEYWORDS, SExpr, SList

__all__ = ["SUPPORTED_REQUIREMENTS", "err", "sem", "name_token", "typed_list", "check_types",
           "requirements", "types", "objects", "predicates", "functions"]

SUPPORTED_REQUIREMENTS = (
    ":strips", ":typing", ":negative-preconditions", ":equality", ":disjunctive-preconditions",
    ":existential-preconditions", ":universal-preconditions", ":quantified-preconditions",
    ":conditional-effects", ":adl", ":derived-predicates", ":action-costs",
)


def err(file: str, node: SExpr, message: str) -> PDDLSyntaxError:
    return PDDLSyntaxError(file, node.line, node.column, message)


def sem(file: str, node: SExpr, message: str) -> PDDLSemanticError:
    return PDDLSemanticError(file, node.line, node.column, message)


def name_token(file: str, node: SExpr, what: str) -> Token:
    if not isinstance(node, Token):
        raise err(file, node, f"expected {what} but found {node.describe()}")
    return node


def typed_list(file: str, items: tuple[SExpr, ...], variables: bool, what: str
                ) -> list[tuple[Token, tuple[str, ...], SExpr | None]]:
    """``a b - t ?x - (either u v)`` -> ``[(token, types, type_node)]``; untyped -> ``object``."""
    result: list[tuple[Token, tuple[str, ...], SExpr | None]] = []
    pending: list[Token] = []
    i = 0
    while i < len(items):
        item = items[i]
        if isinstance(item, Token) and item.text == "-":
            if not pending:
                raise err(file, item, f"expected a name before '-' in {what}")
            if i + 1 >= len(items):
                raise err(file, item, f"expected a type after '-' in {what}")
            type_node = items[i + 1]
            if isinstance(type_node, SList):
                if type_node.head != "either" or len(type_node.items) < 2:
                    raise err(file, type_node, f"expected a type or '(either' in {what} "
                                                f"but found {type_node.describe()}")
                types = tuple(name_token(file, t, "a type name", ).text for t in type_node.items[1:])
            else:
                types = (type_node.text,)
            result.extend((tok, types, type_node) for tok in pending)
            pending = []
            i += 2
            continue
        token = _section_safe_name(file, item, what)
        if token.text.startswith("?") != variables:
            expected = "a variable (?name)" if variables else "a name"
            raise err(file, token, f"expected {expected} in {what} but found '{token.text}'")
        pending.append(token)
        i += 1
    result.extend((tok, (ROOT_TYPE,), None) for tok in pending)
    return result


def _section_safe_name(file: str, node: SExpr, what: str) -> Token:
    if isinstance(node, SList) and node.head in SECTION_KEYWORDS:
        raise err(file, node, f"expected ')' but found {node.describe()}")
    return name_token(file, node, f"a name in {what}")


def check_types(file: str, domain: Domain, entries, context: str) -> None:
    for token, types, type_node in entries:
        for t in types:
            if t not in domain.types:
                node = type_node if type_node is not None else token
                raise UnknownPDDLName(file, node.line, node.column, "type", t, domain.types,
                                      context)


def requirements(file: str, section: SList) -> tuple[str, ...]:
    reqs = []
    for item in section.items[1:]:
        token = name_token(file, item, "a requirement")
        if token.text not in SUPPORTED_REQUIREMENTS:
            raise sem(file, token, f"requirement '{token.text}' is not supported (supported: "
                                    f"{', '.join(SUPPORTED_REQUIREMENTS)})")
        reqs.append(token.text)
    return tuple(reqs)


def types(file: str, section: SList) -> dict[str, str | None]:
    types: dict[str, str | None] = {ROOT_TYPE: None}
    entries = typed_list(file, section.items[1:], False, ":types")
    for token, parents, node in entries:
        if len(parents) != 1:
            raise sem(file, node or token, "a type cannot have an '(either' parent")
        if token.text == ROOT_TYPE:
            raise sem(file, token, "type 'object' is the root and cannot have a parent")
        old = types.get(token.text)
        if old is not None and old != parents[0] and old != ROOT_TYPE:
            raise sem(file, token, f"type '{token.text}' declared with parents '{old}' and "
                                    f"'{parents[0]}'")
        if old is None or old == ROOT_TYPE:
            types[token.text] = parents[0]
        types.setdefault(parents[0], ROOT_TYPE)  # a parent used before it is declared
    for token, _, _ in entries:  # cycles
        seen: set[str] = set()
        current: str | None = token.text
        while current is not None:
            if current in seen:
                raise sem(file, token, f"type '{token.text}' is its own ancestor")
            seen.add(current)
            current = types.get(current)
    return types


def objects(file: str, section: SList, domain: Domain, known: dict[str, str], what: str
             ) -> dict[str, str]:
    entries = typed_list(file, section.items[1:], False, what)
    check_types(file, domain, entries, what)
    result: dict[str, str] = {}
    for token, types, node in entries:
        if len(types) != 1:
            raise sem(file, node or token, f"an object's type cannot be '(either' in {what}")
        previous = result.get(token.text, known.get(token.text))
        if previous is not None and previous != types[0]:
            raise sem(file, token, f"object '{token.text}' declared with types '{previous}' "
                                    f"and '{types[0]}'")
        result[token.text] = types[0]
    return result


def predicates(file: str, section: SList, domain: Domain) -> dict[str, Predicate]:
    preds: dict[str, Predicate] = {}
    for item in section.items[1:]:
        if not isinstance(item, SList) or item.head is None:
            raise err(file, item, f"expected '(' and a predicate name in :predicates but found "
                                   f"{item.describe()}")
        if item.head in SECTION_KEYWORDS:
            raise err(file, item, f"expected ')' but found {item.describe()}")
        name = item.head
        if name in preds:
            raise sem(file, item, f"predicate '{name}' is declared twice")
        entries = typed_list(file, item.items[1:], True, f"predicate '{name}'")
        check_types(file, domain, entries, f"predicate '{name}'")
        params = tuple(TypedName(t.text, types, Loc(file, t.line, t.column)) for t, types, _ in entries)
        preds[name] = Predicate(name, params, Loc(file, item.line, item.column))
    return preds


def functions(file: str, section: SList, domain: Domain) -> dict[str, Predicate]:
    """``(:functions (total-cost) - number (road-length ?a ?b - place) - number)``: only
    costs (numbers) are supported; ``- number`` after a function is optional."""
    funcs: dict[str, Predicate] = {}
    items = section.items[1:]
    i = 0
    while i < len(items):
        item = items[i]
        if isinstance(item, Token):
            raise err(file, item, f"expected '(' and a function name in :functions but found "
                                   f"{item.describe()}")
        if item.head is None:
            raise err(file, item, "expected a function name after '(' in :functions")
        name = item.head
        entries = typed_list(file, item.items[1:], True, f"function '{name}'")
        check_types(file, domain, entries, f"function '{name}'")
        params = tuple(TypedName(t.text, types, Loc(file, t.line, t.column)) for t, types, _ in entries)
        funcs[name] = Predicate(name, params, Loc(file, item.line, item.column))
        i += 1
        dash = items[i] if i < len(items) else None
        if isinstance(dash, Token) and dash.text == "-":
            kind = items[i + 1] if i + 1 < len(items) else None
            if not isinstance(kind, Token):
                raise err(file, dash, "expected 'number' after '-' in :functions")
            if kind.text != "number":
                raise sem(file, kind, f"function type '{kind.text}' needs the "
                                               f"requirement :object-fluents, which is not "
                                               f"supported (use 'number')")
            i += 2
    return funcs
