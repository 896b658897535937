"""Object symmetries of a task and canonical states (orbit search).

Two objects of the same type are *interchangeable* when swapping their names maps
the initial state (static facts and numeric values such as action costs included)
and the goal onto themselves, and neither is a domain constant: the swap is then
an automorphism of the lifted task, hence of its grounding (reachability and costs
are preserved). Swappability is an equivalence relation (``(a c) = (a b)(b c)(a b)``),
so the objects fall into classes whose symmetric groups are all symmetries; the
product of these groups is the group used here (Fox & Long 1999, "The detection and
exploitation of symmetry in planning problems"; orbit search as in Domshlak, Katz &
Shleyfman 2012, "Enhanced symmetry breaking in cost-optimal planning as forward
search").

:meth:`ObjectSymmetries.canonical` maps a state to a symmetric one: in each class,
the members are sorted by their signature in the state (the facts they occur in,
with every interchangeable object written as its class) and renamed to the class's
members in order. The result is a real group element applied to the state, so a
search over canonical states (:class:`~.pruned_space.ReducedProblem`) finds plans of
optimal cost; equivalent states may keep distinct canonical forms (signatures that
tie), which costs pruning only. :meth:`ObjectSymmetries.lift` turns a path found
over canonical states back into a plan from the real initial state.

Tasks whose goal is not a conjunction of literals (a derived ``__goal`` fact) get
no symmetries.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

from .grounding import GOAL_PREDICATE
from .lazy_logger import get_logger
from .pddl.ast import Atom
from .task import Operator, State, Task, bits

__all__ = ["ObjectSymmetries", "find_symmetries"]

_log = get_logger(__name__)


def _swap(atom: tuple[str, ...], a: str, b: str) -> tuple[str, ...]:
    """``atom`` (a name, then objects) with objects ``a`` and ``b`` swapped."""
    return (atom[0], *(b if x == a else a if x == b else x for x in atom[1:]))


def _invariant(atoms: frozenset[tuple[str, ...]], a: str, b: str) -> bool:
    """Whether swapping ``a`` and ``b`` maps ``atoms`` onto itself."""
    return all(_swap(x, a, b) in atoms for x in atoms if a in x[1:] or b in x[1:])


class ObjectSymmetries:
    """The classes of interchangeable objects of a task (each of two or more members,
    sorted), and canonical states under their symmetric groups."""

    def __init__(self, task: Task, classes: Sequence[tuple[str, ...]]) -> None:
        self.task = task
        self.classes: tuple[tuple[str, ...], ...] = tuple(classes)
        self._class_of = {o: i for i, c in enumerate(self.classes) for o in c}
        facts = task.facts
        # Per fact: the (position, object) pairs of interchangeable objects, and its
        # pattern (the fact with each interchangeable object replaced by its class).
        cls = self._class_of
        self._touch: list[tuple[tuple[int, str], ...]] = []
        self._pattern: list[tuple[Any, ...]] = []
        for atom in facts:
            args = atom[1:]
            self._touch.append(tuple((i, x) for i, x in enumerate(args) if x in cls))
            self._pattern.append((atom[0], *(f"\0{cls[x]}" if x in cls else x for x in args)))
        self._relevant = sum(1 << i for i, t in enumerate(self._touch) if t)
        self._index = {f: i for i, f in enumerate(facts)}

    def __bool__(self) -> bool:
        return bool(self.classes)

    def mapping(self, state: State) -> dict[str, str]:
        """The object renaming that takes ``state`` to its canonical form (objects not
        renamed are left out)."""
        touch, pattern = self._touch, self._pattern
        sigs: dict[str, list[tuple[Any, ...]]] = {}
        for f in bits(state & self._relevant):
            pat = pattern[f]
            for pos, obj in touch[f]:
                sigs.setdefault(obj, []).append((pos, pat))
        rename: dict[str, str] = {}
        empty: list[tuple[Any, ...]] = []
        for members in self.classes:
            keyed = sorted(members, key=lambda o: sorted(sigs.get(o, empty)))
            for new, old in zip(members, keyed):
                if new != old:
                    rename[old] = new
        return rename

    def rename_state(self, state: State, rename: dict[str, str]) -> State:
        """``state`` with its objects renamed (``rename`` must be a symmetry)."""
        if not rename:
            return state
        facts, index, touch = self.task.facts, self._index, self._touch
        out = 0
        for f in bits(state):
            if touch[f]:
                atom = facts[f]
                image = (atom[0], *(rename.get(x, x) for x in atom[1:]))
                out |= 1 << index[image]
            else:
                out |= 1 << f
        return State(out)

    def canonical(self, state: State) -> State:
        """A symmetric state, the same for states whose members' signatures differ."""
        return self.rename_state(state, self.mapping(state))

    def lift(self, path: Iterable[Operator]) -> tuple[Operator, ...]:
        """A plan from the real initial state for a ``path`` over canonical states (each
        operator applied to the canonical form of the previous state). Per step, the
        real successor is the canonical one renamed back; the real operator is the
        first applicable one of the same cost reaching it."""
        task = self.task
        real = task.init
        rename = self.mapping(real)
        inverse = {v: k for k, v in rename.items()}  # canonical -> real objects
        canon = self.rename_state(real, rename)
        plan = []
        for op in path:
            raw = task.apply(op, canon)
            target = self.rename_state(raw, inverse)
            for cand in task.applicable(real):
                if cand.cost == op.cost and task.apply(cand, real) == target:
                    break
            else:  # pragma: no cover - a symmetry maps operators to operators
                raise AssertionError(f"no operator maps to {op.name} under {inverse}")
            plan.append(cand)
            real = target
            step = self.mapping(raw)  # raw -> canonical of the next state
            canon = self.rename_state(raw, step)
            inv_step = {v: k for k, v in step.items()}
            # real -> canonical is step ∘ (real -> raw); keep its inverse
            inverse = {o: inverse.get(inv_step.get(o, o), inv_step.get(o, o))
                       for o in set(inverse) | set(inv_step)}
            inverse = {k: v for k, v in inverse.items() if k != v}
        return tuple(plan)


def find_symmetries(task: Task) -> ObjectSymmetries:
    """The classes of interchangeable objects of ``task`` (see the module docstring)."""
    problem, domain = task.problem, task.domain
    if any(g[0] == GOAL_PREDICATE for g in task.goal | task.negative_goal):
        return ObjectSymmetries(task, ())
    goal: frozenset[tuple[str, ...]] = frozenset(
        {(f"+{g[0]}", *g[1:]) for g in task.goal}
        | {(f"-{g[0]}", *g[1:]) for g in task.negative_goal})
    init = frozenset(problem.init)
    numeric = frozenset((f"{key[0]}={value!r}", *key[1:])
                        for key, value in problem.numeric_init.items())
    # A cheap necessary condition first: the same (predicate, position) occurrences.
    profile: dict[str, list[tuple[str, int]]] = {}
    for atoms in (init, numeric, goal):
        for atom in atoms:
            for i, x in enumerate(atom[1:], 1):
                profile.setdefault(x, []).append((atom[0], i))
    groups: dict[tuple[Any, ...], list[str]] = {}
    for obj in sorted(problem.objects):
        if obj in domain.constants:
            continue
        key = (problem.objects[obj], tuple(sorted(profile.get(obj, []))))
        groups.setdefault(key, []).append(obj)
    classes: list[tuple[str, ...]] = []
    for members in groups.values():
        pending = members
        while len(pending) > 1:
            first, rest = pending[0], pending[1:]
            same = [first]
            left = []
            for o in rest:
                if all(_invariant(atoms, first, o) for atoms in (init, numeric, goal)):
                    same.append(o)
                else:
                    left.append(o)
            if len(same) > 1:
                classes.append(tuple(same))
            pending = left
    classes.sort()
    if classes and not _closed(task, classes):
        _log.warning("symmetry: the grounded task is not closed under the object swaps "
                     "found; symmetry reduction disabled")
        classes = []
    if classes:
        _log.info("symmetry: %d classes of interchangeable objects (%s)", len(classes),
                  ", ".join(f"{len(c)}" for c in classes))
    return ObjectSymmetries(task, classes)


def _closed(task: Task, classes: list[tuple[str, ...]]) -> bool:
    """Whether the facts and the operators (with their costs) are closed under each
    generating swap ``(c[0] c[j])`` of each class."""
    facts: frozenset[Atom] = frozenset(task.facts)
    ops = frozenset((f"{op.schema}={op.cost!r}", *op.args) for op in task.operators)
    for members in classes:
        a = members[0]
        for b in members[1:]:
            if not _invariant(facts, a, b) or not _invariant(ops, a, b):
                return False
    return True
