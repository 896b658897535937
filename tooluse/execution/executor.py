"""Perceive -> plan -> act -> perceive -> (replan) ... until the goal is perceived.

The executor is where the layers meet: the scene becomes a DART world
(:mod:`tooluse.sim`), perception turns it into facts, the planner
(:mod:`tooluse.planning`) turns facts and goal into a plan, and each grounded
action is bound to its skill through the explicit ``SKILLS`` registry.

Monitoring: before every action the rest of the plan is replayed on the
perceived facts (:mod:`tooluse.execution.monitor`); after every action the
world is perceived and compared with the action's expected effects. When the
rest of the plan no longer works from what is perceived, or a motion fails
(unreachable pose, collision, no progress), the executor replans from the
perceived state, at most ``max_replans`` times; the report lists each replan
(when, why, which facts differed, the new plan). Faults
(:mod:`tooluse.execution.faults`) are injected before the actions they name.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tooluse import planning
from tooluse.errors import CollisionError, ExecutionError, MotionError, NoPlanFound, ToolUseError, UnknownName
from tooluse.execution.faults import Fault, apply_fault
from tooluse.execution.metrics import final_metrics
from tooluse.execution.monitor import check_rest, expected_after, fact_diff
from tooluse.execution.recorder import Recorder
from tooluse.execution.report import RunReport, StepReport, object_poses
from tooluse.motion import ResolvedRateParams
from tooluse.perception import perceive
from tooluse.scene import Scene
from tooluse.sim import SimWorld
from tooluse.skills import SKILLS, MotionStats, SkillContext
from tooluse.skills.grasping import object_frames
from tooluse.skills.motions import hold_frame

__all__ = ["PlannedTask", "RunOptions", "plan_scene", "run_scene", "control_params"]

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


@dataclass(frozen=True)
class RunOptions:
    """How a run monitors, recovers and is disturbed."""

    max_replans: int = 3
    faults: tuple[Fault, ...] = ()
    seed: int | None = None  # None: the scene's execution.seed
    physics: bool = False
    search: str | None = None  # None: the planner's default configuration (lama-first)
    heuristic: str | None = None
    config: str | None = None  # a planning.CONFIGS name; replaces search and heuristic
    time_limit: float | None = None  # seconds per planner call
    memory_limit: float | None = None  # MiB of peak memory per planner call


def control_params(scene: Scene) -> ResolvedRateParams:
    ex = scene.execution
    return ResolvedRateParams(dt=ex.dt, linear_speed=ex.linear_speed, angular_speed=ex.angular_speed)


class _Planner:
    """Parses the domain and goal once; plans from any perceived set of facts.

    ``limits`` are keyword arguments of :func:`tooluse.planning.plan`
    (``config``, ``time_limit``, ``memory_limit``, ``progress``).
    """

    def __init__(self, scene: Scene, goal: str | None, search: str | None, heuristic: str | None, **limits: object) -> None:
        self.scene, self.search, self.heuristic = scene, search, heuristic
        self.limits = {k: v for k, v in limits.items() if v is not None}
        self.domain = planning.parse_domain(scene.domain.read_text(encoding="utf-8"), str(scene.domain))
        self.goal_text = goal if goal is not None else scene.goal
        source = "--goal" if goal is not None else f"{scene.file}: goal"
        self.goal = planning.parse_goal(self.goal_text, self.domain, scene.pddl_objects(), source=source)

    def plan(self, facts: frozenset[Atom]) -> PlannedTask:
        objects = self.scene.pddl_objects()
        problem = planning.make_problem(self.domain, self.scene.name, objects, facts, self.goal)
        t0 = time.perf_counter()
        # the time and memory limits hold for grounding too
        task, plan = planning.solve_problem(self.domain, problem, self.search, self.heuristic, **self.limits)  # type: ignore[arg-type]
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
    return _Planner(scene, goal, search, heuristic, **limits).plan(perceive(world.snapshot(), scene))


def _refresh_grasp(ctx: SkillContext) -> None:
    """Control the held object's tip as it really sits in the hand (it may have slipped)."""
    name = ctx.world.held
    if name is None:
        ctx.arm.reset_controlled_frame()
        return
    T_tcp_object = np.linalg.inv(ctx.arm.T_world_tip()) @ ctx.world.T_world(name)
    hold_frame(ctx, name, object_frames(ctx.scene, name)[1], T_tcp_object)


class _Execution:
    """One run's mutable state: the world, the current plan, the report."""

    def __init__(self, scene: Scene, goal: str | None, options: RunOptions, report: RunReport, progress) -> None:  # type: ignore[no-untyped-def]
        self.scene, self.options, self.report, self.progress = scene, options, report, progress
        self.world = SimWorld(scene, physics=True) if options.physics else SimWorld(scene)
        self.planner = _Planner(
            scene,
            goal,
            options.search,
            options.heuristic,
            config=options.config,
            time_limit=options.time_limit,
            memory_limit=options.memory_limit,
        )
        self.recorder: Recorder | None = None
        seed = options.seed if options.seed is not None else scene.execution.seed
        self.rng = np.random.default_rng(seed)
        report.seed = seed
        self.pending = sorted(options.faults, key=lambda f: f.at)
        self.replans = 0

    def perceive(self) -> frozenset[Atom]:
        return perceive(self.world.snapshot(), self.scene)

    def replan(self, facts: frozenset[Atom], predicted: frozenset[Atom], reason: str, executed: int) -> PlannedTask:
        self.replans += 1
        if self.replans > self.options.max_replans:
            raise ExecutionError(
                f"(step {executed + 1})",
                f"gave up after {self.options.max_replans} replan(s); last problem: {reason}",
            )
        log.warning("replanning (%d/%d) before step %d: %s", self.replans, self.options.max_replans, executed + 1, reason)
        missing, unexpected = fact_diff(predicted, facts)
        entry = {
            "at_step": executed,
            "sim_time_s": self.world.time,
            "reason": reason,
            "facts_missing": missing,
            "facts_unexpected": unexpected,
            "plan": [],
        }
        self.report.replans.append(entry)
        try:
            planned = self.planner.plan(facts)
        except NoPlanFound as exc:
            raise ExecutionError(f"(step {executed + 1})", f"cannot recover: {reason}; {exc}") from None
        entry["plan"] = [op.name for op in planned.plan.actions]
        return planned

    def apply_faults(self, executed: int) -> bool:
        due = [f for f in self.pending if f.at == executed + 1]
        for fault in due:
            self.pending.remove(fault)
            applied, what = apply_fault(self.world, fault, self.rng)
            log.warning("fault before step %d: %s", executed + 1, what)
            self.report.faults.append({**applied.to_dict(), "sim_time_s": self.world.time, "effect": what})
        return bool(due)

    def run(self) -> None:
        report = self.report
        planned = self.planner.plan(self.perceive())
        task, ops, i = planned.task, list(planned.plan.actions), 0
        report.plan = [op.name for op in ops]
        report.initial_facts = sorted(planning.format_atom(a) for a in planned.init_facts)
        report.planning_time_s = planned.planning_time_s
        self.recorder = Recorder(self.world)
        ctx = SkillContext(self.world, self.scene, control_params(self.scene), on_step=self.recorder.record)
        facts = planned.init_facts
        predicted = facts
        executed = 0
        while True:
            if self.apply_faults(executed):
                facts = self.perceive()
            check = check_rest(task, ops[i:], facts)
            if not check.ok:
                planned = self.replan(facts, predicted, check.reason, executed)
                task, ops, i, predicted = planned.task, list(planned.plan.actions), 0, facts
                report.planning_time_s += planned.planning_time_s
                continue
            if i == len(ops):
                report.success = True
                return
            op = ops[i]
            skill = SKILLS.get(op.schema)
            if skill is None:
                raise UnknownName("skill for action", op.schema, SKILLS, where=str(self.scene.domain))
            if self.progress is not None:
                self.progress(executed + 1, executed + len(ops) - i, op.name, self.world.time)
            self.recorder.begin_action(op.name)
            ctx.stats = MotionStats()
            step = StepReport(action=op.name)
            report.steps.append(step)
            t_sim, t_wall = self.world.time, time.perf_counter()
            failure: MotionError | None = None
            try:
                _refresh_grasp(ctx)
                skill(ctx, *op.args)
            except MotionError as exc:
                failure = exc
                step.error = str(exc)
                if isinstance(exc, CollisionError):
                    report.metrics.collisions += 1
            finally:
                step.fill(ctx.stats, self.world.time - t_sim, time.perf_counter() - t_wall)
                report.metrics.ratchet_strokes += ctx.stats.ratchet_strokes
                report.metrics.max_path_deviation_m = max(
                    report.metrics.max_path_deviation_m, ctx.stats.max_path_deviation_m
                )
            executed += 1
            predicted = expected_after(op, facts)
            facts = self.perceive()
            missing, unexpected = fact_diff(predicted, facts)
            step.facts_missing, step.facts_unexpected = missing, unexpected
            step.ok = failure is None and not missing and not unexpected
            if failure is not None:
                planned = self.replan(facts, predicted, f"{op.name} failed: {failure}", executed)
                task, ops, i, predicted = planned.task, list(planned.plan.actions), 0, facts
                report.planning_time_s += planned.planning_time_s
                continue
            i += 1


def run_scene(
    scene: Scene,
    goal: str | None = None,
    out_dir: str | Path | None = None,
    progress: Callable[[int, int, str, float], None] | None = None,
    options: RunOptions = RunOptions(),
) -> RunReport:
    """Plan and execute; write report.json, trajectory.npz and summary.png to ``out_dir``.

    The report is written also when planning or execution fails or the run is
    interrupted, with the error and everything done up to then; the error is
    then re-raised.
    """
    out = Path(out_dir) if out_dir is not None else None
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
    report = RunReport(scene=str(scene.file), goal=goal if goal is not None else scene.goal)
    report.options = {"max_replans": options.max_replans, "physics": options.physics,
                      "search": options.search, "heuristic": options.heuristic, "config": options.config,
                      "time_limit": options.time_limit, "memory_limit": options.memory_limit}
    run: _Execution | None = None
    wall0 = time.perf_counter()
    try:
        run = _Execution(scene, goal, options, report, progress)
        run.run()
        return report
    except ToolUseError as exc:
        report.error, report.error_type, report.exit_code = str(exc), type(exc).__name__, exc.exit_code
        exc.report = report  # type: ignore[attr-defined]  # what was done, for callers
        raise
    except KeyboardInterrupt:
        report.error, report.error_type, report.exit_code = "interrupted", "KeyboardInterrupt", 130
        raise
    except BaseException as exc:
        report.error = f"{type(exc).__name__}: {exc}"
        report.error_type, report.exit_code = type(exc).__name__, 1
        raise
    finally:
        _finish(report, run, scene, out, wall0)


def _finish(report: RunReport, run: _Execution | None, scene: Scene, out: Path | None, wall0: float) -> None:
    """Fill the end-of-run fields and write the outputs (atomically), whatever happened."""
    report.wall_time_s = time.perf_counter() - wall0
    arrays = None
    if run is not None:
        world = run.world
        report.sim_time_s = world.time
        report.final_facts = sorted(planning.format_atom(a) for a in run.perceive())
        report.objects = object_poses(world)
        if run.recorder is not None and run.recorder.last_time < world.time:
            run.recorder.record()  # the step an interrupt or error cut off before its record
        arrays = run.recorder.arrays() if run.recorder is not None else None
        final_metrics(report.metrics, world, arrays)
        if world.time > 0 and report.wall_time_s > 0:
            report.metrics.real_time_factor = world.time / report.wall_time_s
    if out is None:
        return
    report.write(out / "report.json")
    if run is not None and run.recorder is not None and arrays is not None:
        run.recorder.save(out / "trajectory.npz", arrays)
        try:
            from tooluse.execution.plot import plot_summary

            plot_summary(arrays, out / "summary.png", title=f"{scene.name}: {report.goal}")
        except Exception as exc:  # a plot must never hide the run's outcome
            log.warning("summary.png not written: %s", exc)
