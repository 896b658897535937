"""Validate a plan on atom sets, straight from the action schemas.

Validation never trusts grounding: a step is judged by instantiating its schema
with the given objects and checking the precondition against the current atoms
(static facts included), so an action pruned at grounding time is still
checked (and rejected for the right reason). The steps are replayed by
:func:`.replay.replay`, the replay execution monitoring uses too.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from tooluse.errors import format_choices

from .instantiate import Members, action_cost, ground_effects, unsatisfied
from .pddl.ast import Action, Atom, Problem, format_atom
from .replay import AtomSet, atom_deriver, replay
from .task import Task
from .frozen_dataclass import frozen

__all__ = ["ValidationResult", "validate_plan", "SchemaStep"]


@frozen
class ValidationResult:
    """``failed_step`` is 0-based (``None`` if every step applied); ``final_atoms`` are all
    atoms (static ones included) true after the last applied step."""

    valid: bool
    failed_step: int | None
    reason: str
    final_atoms: frozenset[Atom]
    cost: float = 0


@frozen(eq=False)
class SchemaStep:
    """An action schema bound to objects: a :class:`~.replay.GroundAction` judged on the
    schema's own formulas (quantifiers over ``members``, the objects of each type)."""

    action: Action
    binding: Mapping[str, str]
    members: Members
    problem: Problem

    @property
    def name(self) -> str:
        return format_atom((self.action.name, *self.binding.values()))

    @property
    def cost(self) -> float:
        return action_cost(self.action, self.binding, self.problem)

    def unmet(self, atoms: AtomSet) -> list[str]:
        return unsatisfied(self.action.precondition, self.binding, atoms, self.members)

    def effects(self, atoms: AtomSet) -> tuple[AtomSet, AtomSet]:
        adds, dels = ground_effects(self.action, self.binding, atoms, self.members)
        return frozenset(adds), frozenset(dels)


def _plural(items: Sequence[str], one: str, many: str) -> str:
    return f"{one} {items[0]}" if len(items) == 1 else f"{many} {', '.join(items)}"


def _bind(task: Task, name: str, args: tuple[str, ...], objects: Mapping[str, str],
          members: Members) -> SchemaStep | str:
    """The step ``(name args...)`` bound to its schema, or why it cannot be."""
    domain = task.domain
    action = domain.action_map.get(name)
    if action is None:
        return f"unknown action '{name}'; valid choices: {format_choices(domain.action_map)}"
    if len(args) != len(action.params):
        return (f"action '{name}' takes {len(action.params)} arguments {action.signature()} "
                f"but got {len(args)}")
    for k, (param, arg) in enumerate(zip(action.params, args)):
        if arg not in objects:
            return f"unknown object '{arg}'; valid choices: {format_choices(objects)}"
        if not domain.is_subtype(objects[arg], param.types):
            return (f"argument {k + 1} '{arg}' is of type {objects[arg]} but {param.name} must "
                    f"be of type {param.type_text}")
    binding = {p.name: a for p, a in zip(action.params, args)}
    return SchemaStep(action, binding, members, task.problem)


def validate_plan(task: Task, steps: Sequence[tuple[str, tuple[str, ...]]]) -> ValidationResult:
    """Check that ``steps`` apply in order from the initial state and reach the goal."""
    domain, problem = task.domain, task.problem
    objects = problem.all_objects(domain)
    members: dict[str, list[str]] = {}
    for obj in sorted(objects):
        for t in domain.ancestors(objects[obj]):
            members.setdefault(t, []).append(obj)
    bound: list[SchemaStep] = []
    malformed: tuple[int, str] | None = None  # the first step that names no valid action
    for i, (name, args) in enumerate(steps):
        step = _bind(task, name.lower(), tuple(a.lower() for a in args), objects, members)
        if isinstance(step, str):
            malformed = (i, step)
            break
        bound.append(step)

    def goal_unmet(atoms: AtomSet) -> list[str]:
        return unsatisfied(problem.goal, {}, atoms, members) or list(task.goal_contradictions)

    result = replay(bound, problem.init, None if malformed else goal_unmet, atom_deriver(task))
    atoms = result.atoms
    if result.failed_step is not None:
        i = result.failed_step
        what = _plural(result.unmet, "precondition", "preconditions")
        verb = "is" if len(result.unmet) == 1 else "are"
        return ValidationResult(False, i, f"step {i} {bound[i].name}: {what} {verb} not "
                                f"satisfied", atoms)
    if malformed is not None:
        i, why = malformed
        name, args = steps[i]
        text = format_atom((name.lower(), *(a.lower() for a in args)))
        return ValidationResult(False, i, f"step {i} {text}: {why}", atoms)
    if result.unmet:
        return ValidationResult(False, None, f"after {len(steps)} steps the goal is not reached: "
                                f"unmet goal {_plural(result.unmet, 'fact', 'facts')}", atoms,
                                result.cost)
    return ValidationResult(True, None, f"plan valid: {len(steps)} steps (cost "
                                        f"{result.cost:g}) reach the goal", atoms, result.cost)
