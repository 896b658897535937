"""The PDDL abstract syntax tree: frozen values, names lowercased.

Formulas and effects share node classes (:class:`AtomFormula`, :class:`Not`,
:class:`And`); equality is an :class:`AtomFormula` whose predicate is ``"="``.
Positions (:class:`Loc`) are kept for error messages and never compared.
"""

from __future__ import annotations

from collections.abc import Mapping
from ..frozen_dataclass import field, frozen
from functools import cached_property
from typing import Union

from tooluse.atoms import Atom, format_atom

__all__ = [
    "Atom", "format_atom", "Loc", "NOWHERE", "TypedName", "Predicate", "AtomFormula", "Not",
    "And", "Or", "Exists", "Forall", "When", "Increase", "Axiom", "Formula", "TRUE", "Action",
    "Domain", "Problem", "ROOT_TYPE", "EQUALITY", "TOTAL_COST",
]

ROOT_TYPE = "object"
EQUALITY = "="
TOTAL_COST = "total-cost"


@frozen
class Loc:
    """Where a node starts in its source."""

    file: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


NOWHERE = Loc("<generated>", 0, 0)


@frozen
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


@frozen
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


@frozen
class AtomFormula:
    """``(pred arg ...)``; an argument is a variable (``?x``) or an object/constant name."""

    predicate: str
    args: tuple[str, ...]
    loc: Loc = field(default=NOWHERE, compare=False)

    def to_pddl(self) -> str:
        return format_atom((self.predicate, *self.args))


@frozen
class Not:
    """``(not arg)``."""

    arg: "Formula"
    loc: Loc = field(default=NOWHERE, compare=False)

    def to_pddl(self) -> str:
        return f"(not {self.arg.to_pddl()})"


@frozen
class And:
    """``(and part ...)``; ``And(())`` is the empty (true) formula."""

    parts: tuple["Formula", ...]
    loc: Loc = field(default=NOWHERE, compare=False)

    def to_pddl(self) -> str:
        return "(and" + "".join(" " + p.to_pddl() for p in self.parts) + ")"


@frozen
class Or:
    """``(or part ...)`` (``(imply a b)`` is read as ``(or (not a) b)``)."""

    parts: tuple["Formula", ...]
    loc: Loc = field(default=NOWHERE, compare=False)

    def to_pddl(self) -> str:
        return "(or" + "".join(" " + p.to_pddl() for p in self.parts) + ")"


@frozen
class Exists:
    """``(exists (?v - t ...) body)``."""

    params: tuple[TypedName, ...]
    body: "Formula"
    loc: Loc = field(default=NOWHERE, compare=False)

    def to_pddl(self) -> str:
        return (f"(exists ({' '.join(p.to_pddl() for p in self.params)}) "
                f"{self.body.to_pddl()})")


@frozen
class Forall:
    """``(forall (?v - t ...) body)``: a universal precondition or a universal effect."""

    params: tuple[TypedName, ...]
    body: "Formula"
    loc: Loc = field(default=NOWHERE, compare=False)

    def to_pddl(self) -> str:
        return (f"(forall ({' '.join(p.to_pddl() for p in self.params)}) "
                f"{self.body.to_pddl()})")


@frozen
class When:
    """A conditional effect ``(when condition effect)``."""

    condition: "Formula"
    effect: "Formula"
    loc: Loc = field(default=NOWHERE, compare=False)

    def to_pddl(self) -> str:
        return f"(when {self.condition.to_pddl()} {self.effect.to_pddl()})"


@frozen
class Increase:
    """``(increase (total-cost) value)``: ``value`` is a number or a function term
    ``(name arg ...)`` (a tuple) looked up in the problem's numeric :init."""

    value: float | tuple[str, ...]
    loc: Loc = field(default=NOWHERE, compare=False)

    def to_pddl(self) -> str:
        v = self.value
        text = format_atom(v) if isinstance(v, tuple) else f"{v:g}"
        return f"(increase (total-cost) {text})"


Formula = Union[AtomFormula, Not, And, Or, Exists, Forall, When, Increase]
TRUE = And(())


@frozen
class Axiom:
    """A derived predicate rule ``(:derived (head ?x ...) body)``."""

    predicate: str
    params: tuple[TypedName, ...]
    body: Formula
    loc: Loc = field(default=NOWHERE, compare=False)


@frozen
class Action:
    """An action schema. ``effect`` uses the formula nodes (a conjunction of literals)."""

    name: str
    params: tuple[TypedName, ...]
    precondition: Formula
    effect: Formula
    loc: Loc = field(default=NOWHERE, compare=False)

    def signature(self) -> str:
        return "(" + " ".join([self.name] + [p.to_pddl() for p in self.params]) + ")"


@frozen(eq=False)
class Domain:
    """A parsed domain. ``types`` maps every type to its parent (``object`` maps to ``None``)."""

    name: str
    requirements: tuple[str, ...]
    types: Mapping[str, str | None]
    constants: Mapping[str, str]
    predicates: Mapping[str, Predicate]
    actions: tuple[Action, ...]
    filename: str = "<string>"
    #: Declared functions (``total-cost`` and static cost functions), name -> Predicate.
    functions: Mapping[str, Predicate] = field(default_factory=dict)
    axioms: tuple[Axiom, ...] = ()

    @cached_property
    def derived_predicates(self) -> frozenset[str]:
        return frozenset(a.predicate for a in self.axioms)

    @cached_property
    def _ancestors(self) -> dict[str, tuple[str, ...]]:
        result: dict[str, tuple[str, ...]] = {}
        for name in self.types:
            chain: list[str] = []
            current: str | None = name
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

    @cached_property
    def _accepts_memo(self) -> dict[tuple[tuple[str, ...], str | tuple[str, ...]], bool]:
        return {}

    def accepts(self, have: tuple[str, ...], wanted: str | tuple[str, ...]) -> bool:
        """Whether an object of the type(s) ``have`` may stand where ``wanted`` is asked
        (some type of ``have`` is a subtype of ``wanted``); remembered, as parsing asks
        the same question once per atom argument."""
        memo = self._accepts_memo
        key = (have, wanted)
        ok = memo.get(key)
        if ok is None:
            ok = memo[key] = any(self.is_subtype(t, wanted) for t in have)
        return ok

    def compatible(self, a: tuple[str, ...], b: tuple[str, ...]) -> bool:
        """Whether some object could have both types (one is a subtype of the other)."""
        return any(self.is_subtype(x, y) or self.is_subtype(y, x) for x in a for y in b)


@frozen(eq=False)
class Problem:
    """A parsed (or built) problem. ``objects`` holds the problem's own objects only."""

    name: str
    domain_name: str
    objects: Mapping[str, str]
    init: frozenset[Atom]
    goal: Formula
    requirements: tuple[str, ...] = ()
    filename: str = "<string>"
    #: ``(= (f a b) 3)`` facts of :init, ``("f", "a", "b") -> 3``.
    numeric_init: Mapping[tuple[str, ...], float] = field(default_factory=dict)
    #: Whether the problem says ``(:metric minimize (total-cost))``: only then do
    #: action costs count (as in Fast Downward); otherwise every action costs 1.
    metric: bool = False

    def all_objects(self, domain: Domain) -> dict[str, str]:
        """Domain constants and problem objects, name -> type."""
        merged = dict(domain.constants)
        merged.update(self.objects)
        return merged
