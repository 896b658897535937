"""The planner as a run uses it: the scene's domain and goal parsed once, then a plan
(or a plan file, validated) from any perceived set of facts."""

from __future__ import annotations

import time
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tooluse import planning
from tooluse.atoms import Atom
from tooluse.errors import InputError, PlanFileError
from tooluse.planning.api import read_text
from tooluse.scene import Scene
from tooluse.scene.checks import goal_misfit
from tooluse.perception import perceive
from tooluse.sim import SimWorld

__all__ = ["PlannedTask", "ScenePlanner", "plan_scene"]


@dataclass(frozen=True)
class PlannedTask:
    """A plan for a scene and what it was made from (what ``tooluse.plan`` returns): the PDDL
    problem of the perceived ``init_facts``, its grounded task, and the planner's result (or a
    plan file's, validated)."""

    domain: planning.Domain
    problem: planning.Problem  # its :init are the perceived facts
    task: planning.Task  # the grounded task
    plan: planning.Plan  # .actions (frozen ground operators), .cost, .stats
    init_facts: frozenset[Atom]  # the perceived facts
    goal: str  # the goal formula's text
    planning_time_s: float = 0.0


class ScenePlanner:
    """Parses the domain and goal once; plans from any perceived set of facts.

    ``limits`` are keyword arguments of :func:`tooluse.planning.plan`
    (``config``, ``time_limit``, ``memory_limit``, ``progress``).
    """

    def __init__(self, scene: Scene, goal: str | None, search: str | None, heuristic: str | None,
                 **limits: object) -> None:
        self.scene, self.search, self.heuristic = scene, search, heuristic
        self.limits: dict[str, Any] = {k: v for k, v in limits.items() if v is not None}
        self.domain = planning.parse_domain(read_text(str(scene.domain)), str(scene.domain))
        self.goal_text = goal if goal is not None else scene.goal
        source = "--goal" if goal is not None else f"{scene.file}: goal"
        misfit = goal_misfit(scene, self.goal_text) if goal is not None else None  # (the scene's: at load)
        if misfit is not None:
            raise InputError(f"--goal: {misfit[1]} ({scene.file}: {misfit[0]})")
        self.goal = planning.parse_goal(self.goal_text, self.domain, scene.pddl_objects(), source=source)

    def _ground(self, facts: frozenset[Atom]) -> tuple[planning.Problem, planning.Task]:
        objects = self.scene.pddl_objects()
        problem = planning.make_problem(self.domain, self.scene.name, objects, facts, self.goal)
        return problem, planning.ground(self.domain, problem)

    def plan(self, facts: frozenset[Atom], excluded: Iterable[str] = ()) -> PlannedTask:
        """A plan from ``facts`` without the ``excluded`` ground actions (``"(pick screw1 tray1)"``)."""
        objects = self.scene.pddl_objects()
        problem = planning.make_problem(self.domain, self.scene.name, objects, facts, self.goal)
        t0 = time.perf_counter()
        # the time and memory limits hold for grounding too
        task, plan = planning.solve_problem(self.domain, problem, self.search, self.heuristic,
                                            excluded=excluded, **self.limits)
        return PlannedTask(self.domain, problem, task, plan, facts, self.goal_text, time.perf_counter() - t0)

    def read(self, facts: frozenset[Atom], plan_file: str | Path) -> PlannedTask:
        """The plan of ``plan_file``, validated from ``facts``, as operators of their task."""
        path = str(plan_file)
        try:
            text = read_text(path)
        except planning.PDDLFileError as exc:
            raise PlanFileError(f"{path}: cannot read plan: {exc.reason}") from None
        steps = planning.read_plan(text, path)
        problem, task = self._ground(facts)
        t0 = time.perf_counter()
        result = planning.validate_plan(task, steps)
        if not result.valid:
            raise PlanFileError(f"{path}: {result.reason} (from the perceived state of {self.scene.file})")
        actions = planning.operators_of(task, steps)
        plan = planning.Plan(actions, sum(op.cost for op in actions), planning.SearchStats(), "plan file")
        return PlannedTask(self.domain, problem, task, plan, facts, self.goal_text, time.perf_counter() - t0)


def plan_scene(
    scene: Scene,
    goal: str | None = None,
    world: SimWorld | None = None,
    search: str | None = None,
    heuristic: str | None = None,
    **limits: object,
) -> PlannedTask:
    """Perceive the scene's world, build the PDDL problem, plan.

    ``limits``: ``config``, ``time_limit``, ``memory_limit``, ``progress`` for the planner.
    """
    world = world or SimWorld(scene)
    return ScenePlanner(scene, goal, search, heuristic, **limits).plan(perceive(world.snapshot(), scene))
