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

With ``RunOptions(plan_file=...)`` the first plan is read from an IPC plan file
instead of planned: it is validated against the perceived initial state (a plan
that does not apply or does not reach the goal is a
:class:`~tooluse.errors.PlanFileError`, exit code 2), then executed. A replan
(after a fault or a failed motion) is the planner's, as in a planned run.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from pathlib import Path

import numpy as np

from tooluse import planning
from tooluse.atoms import Atom
from tooluse.errors import (
    CollisionError,
    ExecutionError,
    Interrupted,
    MotionError,
    NoPlanFound,
    ToolUseError,
    UnknownName,
)
from tooluse.execution.faults import Fault, apply_fault
from tooluse.execution.metrics import final_metrics
from tooluse.execution.monitor import check_rest, expected_after, fact_diff
from tooluse.execution.outputs import RunFolder
from tooluse.execution.planner import PlannedTask, ScenePlanner
from tooluse.execution.recorder import Recorder
from tooluse.execution.report import RunReport, StepReport, object_poses
from tooluse.interrupts import Deferred
from tooluse.interrupts import exit_code as interrupt_exit_code
from tooluse.motion import ResolvedRateParams
from tooluse.perception import perceive
from tooluse.scene import Scene
from tooluse.sim import SimWorld
from tooluse.skills import SKILLS, MotionStats, SkillContext

__all__ = ["RunOptions", "plan_scene", "run_scene", "control_params"]

log = logging.getLogger(__name__)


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
    plan_file: str | Path | None = None  # an IPC plan to execute first (replans are planned)
    #: Action schema -> skill, added to (or replacing entries of) the ``SKILLS`` registry.
    skills: Mapping[str, Callable[..., None]] = field(default_factory=lambda: MappingProxyType({}))


def control_params(scene: Scene) -> ResolvedRateParams:
    ex = scene.execution
    return ResolvedRateParams(dt=ex.dt, linear_speed=ex.linear_speed, angular_speed=ex.angular_speed)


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


class _Execution:
    """One run's mutable state: the world, the current plan, the report."""

    def __init__(self, scene: Scene, goal: str | None, options: RunOptions, report: RunReport,
                 progress: Callable[[int, int, str, float], None] | None) -> None:
        self.scene, self.options, self.report, self.progress = scene, options, report, progress
        self.world = SimWorld(scene, physics=True) if options.physics else SimWorld(scene)
        self.planner = ScenePlanner(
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
        self.skills: dict[str, Callable[..., None]] = {**SKILLS, **options.skills}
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
            self.report.faults.append(
                {**applied.to_dict(), "applied": True, "sim_time_s": self.world.time, "effect": what}
            )
        return bool(due)

    def report_unapplied_faults(self, executed: int) -> None:
        """Faults due after the last executed action: a warning each, and in the report."""
        for fault in self.pending:
            what = f"not applied: the run executed {executed} action(s), the fault was due before action {fault.at}"
            log.warning("fault %s %s", fault.spec, what)
            self.report.faults.append({**fault.to_dict(), "applied": False, "sim_time_s": None, "effect": what})
        self.pending = []

    def run(self) -> None:
        report = self.report
        if self.options.plan_file is not None:
            planned = self.planner.read(self.perceive(), self.options.plan_file)
        else:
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
            skill = self.skills.get(op.schema)
            if skill is None:
                raise UnknownName("skill for action", op.schema, self.skills, where=str(self.scene.domain))
            if self.progress is not None:
                self.progress(executed + 1, executed + len(ops) - i, op.name, self.world.time)
            self.recorder.begin_action(op.name)
            ctx.stats = MotionStats()
            step = StepReport(action=op.name)
            report.steps.append(step)
            t_sim, t_wall = self.world.time, time.perf_counter()
            failure: MotionError | None = None
            try:
                self.world.update_controlled_frame()  # the held object may have slipped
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
    out_dir: str | Path | RunFolder | None = None,
    progress: Callable[[int, int, str, float], None] | None = None,
    options: RunOptions = RunOptions(),
    video: Callable[[Path, dict[str, np.ndarray]], str] | None = None,
) -> RunReport:
    """Plan and execute; write trajectory.npz, summary.png and, last, report.json to ``out_dir``.

    ``out_dir`` is a folder (created if only its last component is missing) or a
    :class:`RunFolder`, which tells the caller afterwards where it went and whether the
    report was written. The report is written also when planning or execution fails or
    the run is interrupted, with the error and everything done up to then; the error is
    then re-raised. Signals wait while the folder is made and while the outputs are
    written (:class:`tooluse.interrupts.Deferred`). ``video(folder, arrays)`` writes an
    animation before the report and returns its file name; an interrupt ends only it.
    """
    folder = out_dir if isinstance(out_dir, RunFolder) else RunFolder(out_dir) if out_dir is not None else None
    report = RunReport(scene=str(scene.file), goal=goal if goal is not None else scene.goal)
    report.options = {"max_replans": options.max_replans, "physics": options.physics,
                      "search": options.search, "heuristic": options.heuristic, "config": options.config,
                      "time_limit": options.time_limit, "memory_limit": options.memory_limit,
                      "plan_file": None if options.plan_file is None else str(options.plan_file)}
    run: _Execution | None = None
    wall0 = time.perf_counter()
    try:
        if folder is not None:
            with Deferred():  # made, locked and cleared in one piece: a signal waits for it
                folder.open()
        run = _Execution(scene, goal, options, report, progress)
        run.run()
        return report
    except ToolUseError as exc:
        report.error, report.error_type, report.exit_code = str(exc), type(exc).__name__, exc.exit_code
        exc.report = report  # what was done, for callers
        raise
    except KeyboardInterrupt as exc:
        report.error = f"interrupted by {exc}" if isinstance(exc, Interrupted) else "interrupted"
        report.error_type, report.exit_code = "Interrupted", interrupt_exit_code(exc)
        raise
    except BaseException as exc:
        report.error = f"{type(exc).__name__}: {exc}"
        report.error_type, report.exit_code = type(exc).__name__, 1
        raise
    finally:
        if run is not None:
            run.report_unapplied_faults(len(report.steps))
        _finish(report, run, scene, folder, wall0, video)


def _finish(report: RunReport, run: _Execution | None, scene: Scene, folder: RunFolder | None, wall0: float,
            video: Callable[[Path, dict[str, np.ndarray]], str] | None) -> None:
    """Fill the end-of-run fields and write the outputs, whatever happened; signals wait meanwhile.

    A signal that came just before the deferral took hold (it raised here, before anything
    was written) marks the run interrupted; the outputs are written all the same, then it
    propagates."""
    late: KeyboardInterrupt | None = None
    for _ in range(3):  # every signal after the first one is only counted, so this ends
        try:
            with Deferred() as signals:
                arrays = collect_end_of_run(report, run, wall0)
                if folder is not None and folder.started:
                    interrupted = report.error_type == "Interrupted"
                    folder.save(report, run.recorder if run is not None else None, arrays,
                                title=f"{scene.name}: {report.goal}", signals=signals,
                                video=None if interrupted else video)
            break
        except KeyboardInterrupt as exc:
            if folder is None or not folder.started or folder.report is not None:
                raise  # nothing to write, or it is written: the interrupt came after
            late = exc
            if report.error_type != "Interrupted":
                report.success = False
                report.error, report.error_type = "interrupted", "Interrupted"
                report.exit_code = interrupt_exit_code(exc)
    if late is not None:
        raise late


def collect_end_of_run(report: RunReport, run: _Execution | None,
                       wall0: float) -> dict[str, np.ndarray] | None:
    """The end-of-run fields of the report and the trajectory arrays (None before execution)."""
    report.wall_time_s = time.perf_counter() - wall0
    if run is None:
        return None
    world = run.world
    report.sim_time_s = world.time
    arrays = None
    try:
        report.final_facts = sorted(planning.format_atom(a) for a in run.perceive())
        report.objects = object_poses(world)
        if run.recorder is not None and run.recorder.last_time < world.time:
            run.recorder.record()  # the step an interrupt or error cut off before its record
        arrays = run.recorder.arrays() if run.recorder is not None else None
        final_metrics(report.metrics, world, arrays)
    except Exception as exc:  # the report must be written whatever state the world is in
        log.warning("end-of-run state incomplete: %s", exc)
        report.notes.append(f"end-of-run state incomplete: {type(exc).__name__}: {exc}")
    if world.time > 0 and report.wall_time_s > 0:
        report.metrics.real_time_factor = world.time / report.wall_time_s
    return arrays
