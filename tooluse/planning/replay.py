"""Replay ground actions on sets of atoms: the one place that says what a plan does to a state.

Search works on bit-set states (:meth:`Task.apply <tooluse.planning.task.Task.apply>`);
everything that judges a plan against facts from outside the search works here, on
atom sets: plan validation (:mod:`.validate`, from the problem's initial state) and
execution monitoring (:mod:`tooluse.execution.monitor`, from what perception saw).
Atoms the task does not know (facts perception found that grounding pruned) are
carried through unchanged.

Semantics (PDDL's): a step applies when its preconditions hold; its effects, the
``when`` effects whose conditions hold *before* the step included, delete first and
then add (an atom both added and deleted ends up true); derived predicates are
recomputed after every step (and once at the start).
"""

from __future__ import annotations

import weakref
from collections.abc import Callable, Iterable, Mapping
from typing import Protocol

from tooluse.errors import PlanFileError

from .pddl.ast import Atom, format_atom
from .task import Operator, Task
from .frozen_dataclass import frozen

__all__ = ["GroundAction", "Replay", "replay", "successor_atoms", "atom_deriver",
           "Branches", "branches", "operators_of", "AtomSet"]

AtomSet = frozenset[Atom]


class GroundAction(Protocol):
    """A step that can be replayed: a ground :class:`~.task.Operator`, or a schema
    instantiated by the plan validator."""

    @property
    def name(self) -> str:
        """``(pick screw1 spot1)``."""
        ...

    @property
    def cost(self) -> float: ...

    def unmet(self, atoms: AtomSet) -> list[str]:
        """The preconditions false in ``atoms``, as PDDL text (empty when it applies)."""
        ...

    def effects(self, atoms: AtomSet) -> tuple[AtomSet, AtomSet]:
        """``(adds, deletes)`` of the step taken in ``atoms``, conditional effects included;
        no atom is in both."""
        ...


@frozen
class Replay:
    """What a replay found.

    ``failed_step`` is the first step (0-based) whose preconditions were false, ``None``
    when every step applied; ``unmet`` lists those preconditions, or else the goal
    conditions still false after the last step. ``atoms`` hold after the last applied
    step; ``cost`` sums the applied steps' costs.
    """

    failed_step: int | None
    unmet: tuple[str, ...]
    atoms: AtomSet
    cost: float = 0

    @property
    def ok(self) -> bool:
        """Every step applied and the goal holds at the end."""
        return self.failed_step is None and not self.unmet


def successor_atoms(step: GroundAction, atoms: AtomSet) -> AtomSet:
    """The atoms after ``step`` is taken in ``atoms`` (its preconditions are not checked)."""
    adds, dels = step.effects(atoms)
    return (atoms - dels) | adds


def _same(atoms: AtomSet) -> AtomSet:
    return atoms


def replay(steps: Iterable[GroundAction], atoms: Iterable[Atom],
           goal_unmet: Callable[[AtomSet], list[str]] | None = None,
           derive: Callable[[AtomSet], AtomSet] = _same) -> Replay:
    """Take ``steps`` in order from ``atoms``; stop at the first one that does not apply.

    ``goal_unmet(atoms)`` lists the goal conditions false in the final atoms (``None``:
    no goal is checked); ``derive`` recomputes derived atoms (:func:`atom_deriver`).
    """
    state = derive(frozenset(atoms))
    cost: float = 0
    for i, step in enumerate(steps):
        missing = step.unmet(state)
        if missing:
            return Replay(i, tuple(missing), state, cost)
        state = derive(successor_atoms(step, state))
        cost += step.cost
    unmet = goal_unmet(state) if goal_unmet is not None else []
    return Replay(None, tuple(unmet), state, cost)


def atom_deriver(task: Task) -> Callable[[AtomSet], AtomSet]:
    """``atoms -> atoms`` with the derived facts recomputed by the task's ground rules
    (which cover every reachable state); the identity when the task has no axioms."""
    if not task.axioms:
        return _same
    derived = {a[0] for a, _, _ in task.axioms}

    def derive(atoms: AtomSet) -> AtomSet:
        base = {a for a in atoms if a[0] not in derived}
        state = task.derive(task.state_from_atoms(a for a in base if a not in task.static_atoms
                                                  and task.fact_index(a) is not None))
        return frozenset(base | task.atoms(state))

    return derive


@frozen(eq=False)
class Branches:
    """One plan step as the task's operators of its name: a disjunctive precondition is
    ground into one operator per branch, and the step applies when any branch does (a
    :class:`GroundAction`, taken by its first applicable branch)."""

    ops: tuple[Operator, ...]

    @property
    def name(self) -> str:
        return self.ops[0].name

    @property
    def cost(self) -> float:
        return self.ops[0].cost

    def branch(self, atoms: AtomSet) -> Operator | None:
        """The first operator that applies in ``atoms``, or ``None``."""
        return next((op for op in self.ops if not op.unmet(atoms)), None)

    def unmet(self, atoms: AtomSet) -> list[str]:
        """Nothing when a branch applies, else the first branch's false preconditions."""
        return [] if self.branch(atoms) is not None else self.ops[0].unmet(atoms)

    def effects(self, atoms: AtomSet) -> tuple[AtomSet, AtomSet]:
        return (self.branch(atoms) or self.ops[0]).effects(atoms)


_BRANCHES: weakref.WeakKeyDictionary[Task, dict[tuple[str, tuple[str, ...]], Branches]] = (
    weakref.WeakKeyDictionary())


def branches(task: Task) -> Mapping[tuple[str, tuple[str, ...]], Branches]:
    """``(schema, args) ->`` the :class:`Branches` of the task's operators (made once a task)."""
    table = _BRANCHES.get(task)
    if table is None:
        groups: dict[tuple[str, tuple[str, ...]], list[Operator]] = {}
        for op in task.operators:
            groups.setdefault((op.schema, op.args), []).append(op)
        table = _BRANCHES[task] = {k: Branches(tuple(v)) for k, v in groups.items()}
    return table


def operators_of(task: Task, steps: Iterable[tuple[str, tuple[str, ...]]]) -> tuple[Operator, ...]:
    """The task's operators for a plan's ``(action, args)`` steps, replayed from the initial
    state: at each step the branch (:class:`Branches`) that applies there. Raises
    :class:`PlanFileError` naming the first step that none applies to
    (:func:`~.validate.validate_plan` says why)."""
    table = branches(task)
    derive = atom_deriver(task)
    atoms = derive(task.atoms(task.init) | task.static_atoms)
    out: list[Operator] = []
    for i, (name, args) in enumerate(steps):
        key = (name.lower(), tuple(a.lower() for a in args))
        step = table.get(key)
        found = step.branch(atoms) if step is not None else None
        if found is None:
            raise PlanFileError(f"step {i} {format_atom((key[0], *key[1]))}: no action of the "
                                f"grounded task '{task.name}' applies")
        out.append(found)
        atoms = derive(successor_atoms(found, atoms))
    return tuple(out)
