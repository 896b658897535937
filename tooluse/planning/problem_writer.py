"""A :class:`~.pddl.ast.Problem` -> PDDL problem text that any planner reads."""

from __future__ import annotations

from .pddl.ast import ROOT_TYPE, And, Problem, format_atom

__all__ = ["write_problem"]


def write_problem(problem: Problem) -> str:
    """Deterministic text: objects grouped by type, atoms sorted, one per line."""
    lines = [f"(define (problem {problem.name})", f"  (:domain {problem.domain_name})"]
    if problem.requirements:
        lines.append(f"  (:requirements {' '.join(problem.requirements)})")
    by_type: dict[str, list[str]] = {}
    for obj, type_name in problem.objects.items():
        by_type.setdefault(type_name, []).append(obj)
    lines.append("  (:objects")
    for type_name in sorted(by_type):
        names = " ".join(sorted(by_type[type_name]))
        if type_name == ROOT_TYPE and set(by_type) == {ROOT_TYPE}:
            lines.append(f"    {names}")
        else:
            lines.append(f"    {names} - {type_name}")
    lines.append("  )")
    lines.append("  (:init")
    lines.extend(f"    {format_atom(a)}" for a in sorted(problem.init))
    lines.append("  )")
    goal = problem.goal
    if isinstance(goal, And):
        lines.append("  (:goal (and")
        lines.extend(f"    {part.to_pddl()}" for part in goal.parts)
        lines.append("  ))")
    else:
        lines.append(f"  (:goal {goal.to_pddl()})")
    lines.append(")")
    return "\n".join(lines) + "\n"
