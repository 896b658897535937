"""Perceive -> plan -> for each action: run its skill, perceive, check its effects.

The executor is where the layers meet: the scene becomes a DART world
(:mod:`tooluse.sim`), perception turns it into facts, the planner
(:mod:`tooluse.planning`) turns facts and goal into a plan, and each grounded
action is bound to its skill through the explicit ``SKILLS`` registry. After
every action the world is perceived again and the action's add effects must
hold and its delete effects must not; a mismatch stops the run with an
:class:`~tooluse.errors.ExecutionError` naming the action and the facts.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from tooluse import planning
from tooluse.errors import CollisionError, ExecutionError, ToolUseError, UnknownName
from tooluse.execution.metrics import final_metrics
from tooluse.execution.recorder import Recorder
from tooluse.execution.report import RunReport, StepReport, object_poses
from tooluse.motion import ResolvedRateParams
from tooluse.perception import perceive
from tooluse.scene import Scene
from tooluse.sim import SimWorld
from tooluse.skills import SKILLS, MotionStats, SkillContext

__all__ = ["PlannedTask", "plan_scene", "run_scene", "control_params"]

log = logging.getLogger(__name__)

Atom = tuple[str, ...]


@dataclass(frozen=True)
class PlannedTask:
    domain: object
    problem: object
    task: object
    plan: object
    init_facts: frozenset[Atom]
    goal: str
    planning_time_s: float = 0.0


def control_params(scene: Scene) -> ResolvedRateParams:
    ex = scene.execution
    return ResolvedRateParams(dt=ex.dt, linear_speed=ex.linear_speed, angular_speed=ex.angular_speed)


def plan_scene(
    scene: Scene,
    goal: str | None = None,
    world: SimWorld | None = None,
    search: str = "gbfs",
    heuristic: str = "hff",
) -> PlannedTask:
    """Perceive the scene's world, build the PDDL problem, plan."""
    world = world or SimWorld(scene)
    facts = perceive(world.snapshot(), scene)
    domain = planning.parse_domain(scene.domain.read_text(encoding="utf-8"), str(scene.domain))
    goal_text = goal if goal is not None else scene.goal
    source = "--goal" if goal is not None else f"{scene.file}: goal"
    goal_formula = planning.parse_goal(goal_text, domain, scene.pddl_objects(), source=source)
    problem = planning.make_problem(domain, scene.name, scene.pddl_objects(), facts, goal_formula)
    task = planning.ground(domain, problem)
    t0 = time.perf_counter()
    plan = planning.plan(task, search=search, heuristic=heuristic)
    return PlannedTask(domain, problem, task, plan, facts, goal_text, time.perf_counter() - t0)


def _check_effects(op, facts: frozenset[Atom]) -> None:  # type: ignore[no-untyped-def]
    missing = sorted(a for a in op.add_effects if a not in facts)
    still = sorted(a for a in op.del_effects if a in facts and a not in op.add_effects)
    if missing or still:
        parts = []
        if missing:
            parts.append("expected but not perceived: " + " ".join(planning.format_atom(a) for a in missing))
        if still:
            parts.append("still perceived: " + " ".join(planning.format_atom(a) for a in still))
        raise ExecutionError(op.name, "; ".join(parts))


def run_scene(
    scene: Scene,
    goal: str | None = None,
    out_dir: str | Path | None = None,
    progress: Callable[[int, int, str, float], None] | None = None,
) -> RunReport:
    """Plan and execute; write report.json, trajectory.npz and summary.png to ``out_dir``.

    The report is written also when planning or execution fails, with the
    error and everything done up to then; the error is then re-raised.
    """
    out = Path(out_dir) if out_dir is not None else None
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
    report = RunReport(scene=str(scene.file), goal=goal if goal is not None else scene.goal)
    world: SimWorld | None = None
    recorder: Recorder | None = None
    exec_wall0: float | None = None
    arrays = None
    wall0 = time.perf_counter()
    try:
        world = SimWorld(scene)
        planned = plan_scene(scene, goal, world)
        report.plan = [op.name for op in planned.plan.actions]
        report.initial_facts = sorted(planning.format_atom(a) for a in planned.init_facts)
        report.planning_time_s = planned.planning_time_s
        recorder = Recorder(world)
        exec_wall0 = time.perf_counter()
        ctx = SkillContext(world, scene, control_params(scene), on_step=recorder.record)
        total = len(planned.plan.actions)
        for i, op in enumerate(planned.plan.actions):
            if progress is not None:
                progress(i + 1, total, op.name, world.time)
            skill = SKILLS.get(op.schema)
            if skill is None:
                raise UnknownName("skill for action", op.schema, SKILLS, where=str(scene.domain))
            recorder.begin_action(op.name)
            ctx.stats = MotionStats()
            t_sim, t_wall = world.time, time.perf_counter()
            step = StepReport(action=op.name)
            report.steps.append(step)
            try:
                skill(ctx, *op.args)
                facts = perceive(world.snapshot(), scene)
                _check_effects(op, facts)
                step.ok = True
            finally:
                outcome = ctx.stats
                step.fill(outcome, world.time - t_sim, time.perf_counter() - t_wall)
                report.metrics.ratchet_strokes += outcome.ratchet_strokes
                report.metrics.max_path_deviation_m = max(
                    report.metrics.max_path_deviation_m, outcome.max_path_deviation_m
                )
        final = perceive(world.snapshot(), scene)
        report.success = planned.task.is_goal(planned.task.state_from_atoms(final))
        if not report.success:
            raise ExecutionError("(end of plan)", "the goal does not hold in the perceived final state")
        return report
    except ToolUseError as exc:
        if isinstance(exc, CollisionError):
            report.metrics.collisions += 1
        report.error = str(exc)
        report.error_type = type(exc).__name__
        report.exit_code = exc.exit_code
        raise
    except BaseException as exc:
        report.error = f"{type(exc).__name__}: {exc}"
        report.error_type = type(exc).__name__
        report.exit_code = 1
        raise
    finally:
        report.wall_time_s = time.perf_counter() - wall0
        if world is not None:
            report.sim_time_s = world.time
            report.final_facts = sorted(
                planning.format_atom(a) for a in perceive(world.snapshot(), scene)
            )
            report.objects = object_poses(world)
            arrays = recorder.arrays() if recorder is not None else None
            final_metrics(report.metrics, world, arrays)
            if exec_wall0 is not None and world.time > 0:
                report.metrics.real_time_factor = world.time / (time.perf_counter() - exec_wall0)
        if out is not None:
            report.write(out / "report.json")
            if recorder is not None:
                recorder.save(out / "trajectory.npz", arrays)
                try:
                    from tooluse.execution.plot import plot_summary

                    plot_summary(arrays, out / "summary.png", title=f"{scene.name}: {report.goal}")
                except Exception as exc:  # a plot must never hide the run's outcome
                    log.warning("summary.png not written: %s", exc)
