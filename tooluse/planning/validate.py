"""Replay a plan on atom sets, straight from the action schemas.

Validation never trusts grounding: a step is judged by instantiating its schema
with the given objects and checking the precondition against the current atoms
(static facts included), so an action pruned at grounding time is still
checked (and rejected for the right reason).
"""

from __future__ import annotations

from collections.abc import Sequence
from .values import frozen

from tooluse.errors import format_choices

from .instantiate import action_cost, apply_to_atoms, ground_effects, unsatisfied
from .pddl.ast import Atom, format_atom
from .task import Task

__all__ = ["ValidationResult", "validate_plan"]


@frozen
class ValidationResult:
    """``failed_step`` is 0-based (``None`` if every step applied); ``final_atoms`` are all
    atoms (static ones included) true after the last applied step."""

    valid: bool
    failed_step: int | None
    reason: str
    final_atoms: frozenset[Atom]
    cost: float = 0


def _plural(items: list[str], one: str, many: str) -> str:
    return f"{one} {items[0]}" if len(items) == 1 else f"{many} {', '.join(items)}"


def validate_plan(task: Task, steps: Sequence[tuple[str, tuple[str, ...]]]) -> ValidationResult:
    """Check that ``steps`` apply in order from the initial state and reach the goal."""
    domain, problem = task.domain, task.problem
    objects = problem.all_objects(domain)
    members: dict[str, list[str]] = {}
    for obj in sorted(objects):
        for t in domain.ancestors(objects[obj]):
            members.setdefault(t, []).append(obj)
    derive = _deriver(task)
    atoms: frozenset[Atom] = derive(frozenset(problem.init))
    cost: float = 0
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
        missing = unsatisfied(action.precondition, binding, atoms, members)
        if missing:
            what = _plural(missing, "precondition", "preconditions")
            verb = "is" if len(missing) == 1 else "are"
            return ValidationResult(False, i, f"step {i} {text}: {what} {verb} not satisfied",
                                    atoms)
        adds, dels = ground_effects(action, binding, atoms, members)
        atoms = derive(apply_to_atoms(atoms, adds, dels))
        cost += action_cost(action, binding, problem)
    unmet = unsatisfied(problem.goal, {}, atoms, members)
    if unmet or task.goal_contradictions:
        facts = unmet or list(task.goal_contradictions)
        return ValidationResult(False, None, f"after {len(steps)} steps the goal is not reached: "
                                f"unmet goal {_plural(facts, 'fact', 'facts')}", atoms, cost)
    return ValidationResult(True, None, f"plan valid: {len(steps)} steps (cost {cost:g}) reach "
                                        f"the goal", atoms, cost)


def _deriver(task: Task):
    """Atom set -> the same with its derived facts recomputed (by the task's ground rules,
    which cover every reachable state)."""
    if not task.axioms:
        return lambda atoms: atoms
    derived = {a[0] for a, _, _ in task.axioms}

    def derive(atoms: frozenset[Atom]) -> frozenset[Atom]:
        base = {a for a in atoms if a[0] not in derived}
        state = task.derive(task.state_from_atoms(a for a in base if a not in task.static_atoms
                                                  and task.fact_index(a) is not None))
        return frozenset(base | task.atoms(state))

    return derive
