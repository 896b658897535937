"""Replay a plan on atom sets, straight from the action schemas.

Validation never trusts grounding: a step is judged by instantiating its schema
with the given objects and checking the precondition against the current atoms
(static facts included), so an action pruned at grounding time is still
checked (and rejected for the right reason).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from tooluse.errors import format_choices

from .instantiate import apply_to_atoms, ground_effects, unsatisfied
from .pddl.ast import Atom, format_atom
from .task import Task

__all__ = ["ValidationResult", "validate_plan"]


@dataclass(frozen=True)
class ValidationResult:
    """``failed_step`` is 0-based (``None`` if every step applied); ``final_atoms`` are all
    atoms (static ones included) true after the last applied step."""

    valid: bool
    failed_step: int | None
    reason: str
    final_atoms: frozenset[Atom]


def _plural(items: list[str], one: str, many: str) -> str:
    return f"{one} {items[0]}" if len(items) == 1 else f"{many} {', '.join(items)}"


def validate_plan(task: Task, steps: Sequence[tuple[str, tuple[str, ...]]]) -> ValidationResult:
    """Check that ``steps`` apply in order from the initial state and reach the goal."""
    domain, problem = task.domain, task.problem
    objects = problem.all_objects(domain)
    atoms: frozenset[Atom] = frozenset(problem.init)
    for i, (name, args) in enumerate(steps):
        name = name.lower()
        args = tuple(a.lower() for a in args)
        text = format_atom((name, *args))
        action = domain.action_map.get(name)
        if action is None:
            return ValidationResult(False, i, f"step {i} {text}: unknown action '{name}'; valid "
                                    f"choices: {format_choices(domain.action_map)}", atoms)
        if len(args) != len(action.params):
            return ValidationResult(False, i, f"step {i} {text}: action '{name}' takes "
                                    f"{len(action.params)} arguments {action.signature()} but "
                                    f"got {len(args)}", atoms)
        for k, (param, arg) in enumerate(zip(action.params, args)):
            if arg not in objects:
                return ValidationResult(False, i, f"step {i} {text}: unknown object '{arg}'; "
                                        f"valid choices: {format_choices(objects)}", atoms)
            if not domain.is_subtype(objects[arg], param.types):
                return ValidationResult(
                    False, i, f"step {i} {text}: argument {k + 1} '{arg}' is of type "
                    f"{objects[arg]} but {param.name} must be of type {param.type_text}", atoms)
        binding = {p.name: a for p, a in zip(action.params, args)}
        missing = unsatisfied(action.precondition, binding, atoms)
        if missing:
            what = _plural(missing, "precondition", "preconditions")
            verb = "is" if len(missing) == 1 else "are"
            return ValidationResult(False, i, f"step {i} {text}: {what} {verb} not satisfied",
                                    atoms)
        adds, dels = ground_effects(action, binding)
        atoms = apply_to_atoms(atoms, adds, dels)
    unmet = unsatisfied(problem.goal, {}, atoms)
    if unmet or task.goal_contradictions:
        facts = unmet or list(task.goal_contradictions)
        return ValidationResult(False, None, f"after {len(steps)} steps the goal is not reached: "
                                f"unmet goal {_plural(facts, 'fact', 'facts')}", atoms)
    return ValidationResult(True, None, f"plan valid: {len(steps)} steps reach the goal", atoms)
