"""The PDDL abstract syntax tree: frozen values, names lowercased.

Formulas and effects share node classes (:class:`AtomFormula`, :class:`Not`,
:class:`And`); equality is an :class:`AtomFormula` whose predicate is ``"="``.
Positions (:class:`Loc`) are kept for error messages and never compared.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Union

__all__ = [
    "Atom", "format_atom", "Loc", "NOWHERE", "TypedName", "Predicate", "AtomFormula", "Not",
    "And", "Formula", "TRUE", "Action", "Domain", "Problem", "ROOT_TYPE", "EQUALITY",
]

Atom = tuple[str, ...]
ROOT_TYPE = "object"
EQUALITY = "="


def format_atom(atom: Atom) -> str:
    """``("holding", "screw1")`` -> ``"(holding screw1)"``; ``("handempty",)`` -> ``"(handempty)"``."""
    return "(" + " ".join(atom) + ")"


@dataclass(frozen=True, slots=True)
class Loc:
    """Where a node starts in its source."""

    file: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


NOWHERE = Loc("<generated>", 0, 0)


@dataclass(frozen=True, slots=True)
class TypedName:
    """A typed parameter or object: ``?s - screw``; ``types`` has several names for ``either``."""

    name: str
    types: tuple[str, ...] = (ROOT_TYPE,)
    loc: Loc = field(default=NOWHERE, compare=False)

    @property
    def type_text(self) -> str:
        """``screw`` or ``(either a b)`` as PDDL writes it."""
        if len(self.types) == 1:
            return self.types[0]
        return "(either " + " ".join(self.types) + ")"

    def to_pddl(self) -> str:
        return f"{self.name} - {self.type_text}"


@dataclass(frozen=True, slots=True)
class Predicate:
    """A predicate declaration ``(at ?m - movable ?p - place)``."""

    name: str
    params: tuple[TypedName, ...]
    loc: Loc = field(default=NOWHERE, compare=False)

    @property
    def arity(self) -> int:
        return len(self.params)

    def signature(self) -> str:
        """``(at ?m - movable ?p - place)`` for error messages."""
        inner = " ".join([self.name] + [p.to_pddl() for p in self.params])
        return f"({inner})"


@dataclass(frozen=True, slots=True)
class AtomFormula:
    """``(pred arg ...)``; an argument is a variable (``?x``) or an object/constant name."""

    predicate: str
    args: tuple[str, ...]
    loc: Loc = field(default=NOWHERE, compare=False)

    def to_pddl(self) -> str:
        return format_atom((self.predicate, *self.args))


@dataclass(frozen=True, slots=True)
class Not:
    """``(not arg)``."""

    arg: "Formula"
    loc: Loc = field(default=NOWHERE, compare=False)

    def to_pddl(self) -> str:
        return f"(not {self.arg.to_pddl()})"


@dataclass(frozen=True, slots=True)
class And:
    """``(and part ...)``; ``And(())`` is the empty (true) formula."""

    parts: tuple["Formula", ...]
    loc: Loc = field(default=NOWHERE, compare=False)

    def to_pddl(self) -> str:
        return "(and" + "".join(" " + p.to_pddl() for p in self.parts) + ")"


Formula = Union[AtomFormula, Not, And]
TRUE = And(())


@dataclass(frozen=True, slots=True)
class Action:
    """An action schema. ``effect`` uses the formula nodes (a conjunction of literals)."""

    name: str
    params: tuple[TypedName, ...]
    precondition: Formula
    effect: Formula
    loc: Loc = field(default=NOWHERE, compare=False)

    def signature(self) -> str:
        return "(" + " ".join([self.name] + [p.to_pddl() for p in self.params]) + ")"


@dataclass(frozen=True, eq=False)
class Domain:
    """A parsed domain. ``types`` maps every type to its parent (``object`` maps to ``None``)."""

    name: str
    requirements: tuple[str, ...]
    types: Mapping[str, str | None]
    constants: Mapping[str, str]
    predicates: Mapping[str, Predicate]
    actions: tuple[Action, ...]
    filename: str = "<string>"

    @cached_property
    def _ancestors(self) -> dict[str, tuple[str, ...]]:
        result: dict[str, tuple[str, ...]] = {}
        for name in self.types:
            chain, current = [], name
            while current is not None and current not in chain:
                chain.append(current)
                current = self.types.get(current)
            result[name] = tuple(chain)
        return result

    @cached_property
    def action_map(self) -> dict[str, Action]:
        return {a.name: a for a in self.actions}

    def ancestors(self, type_name: str) -> tuple[str, ...]:
        """``type_name`` and all its supertypes up to ``object``."""
        return self._ancestors.get(type_name, (type_name,))

    def is_subtype(self, sub: str, types: str | tuple[str, ...]) -> bool:
        """Whether ``sub`` is (a subtype of) ``types`` (one name or an ``either`` tuple)."""
        wanted = (types,) if isinstance(types, str) else types
        chain = self.ancestors(sub)
        return any(t in chain for t in wanted)

    def compatible(self, a: tuple[str, ...], b: tuple[str, ...]) -> bool:
        """Whether some object could have both types (one is a subtype of the other)."""
        return any(self.is_subtype(x, y) or self.is_subtype(y, x) for x in a for y in b)


@dataclass(frozen=True, eq=False)
class Problem:
    """A parsed (or built) problem. ``objects`` holds the problem's own objects only."""

    name: str
    domain_name: str
    objects: Mapping[str, str]
    init: frozenset[Atom]
    goal: Formula
    requirements: tuple[str, ...] = ()
    filename: str = "<string>"

    def all_objects(self, domain: Domain) -> dict[str, str]:
        """Domain constants and problem objects, name -> type."""
        merged = dict(domain.constants)
        merged.update(self.objects)
        return merged
