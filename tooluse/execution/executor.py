"""Perceive -> plan -> refine -> act -> perceive -> (replan) ... until the goal is perceived.

The executor is where the layers meet: the scene becomes a DART world (:mod:`tooluse.sim`),
perception turns it into facts, the planner (:mod:`tooluse.planning`) turns facts and goal into
a plan, and each grounded action is bound to its skill through the ``SKILLS`` registry.

Refinement (:mod:`.refinement`, docs/refinement.md): before the arm moves, every action of the
plan gets its motions on a kinematic fork of the world; an action that cannot be refined (or
fails while executing) becomes planner knowledge (:mod:`.knowledge`) and the planner is called
again. A kinematic run then replays the fork's motions; a physics run runs the skills live.

Monitoring: before every action the rest of the plan is replayed on the perceived facts
(:mod:`.monitor`); after every action the world is perceived and compared with the action's
expected effects. When the rest no longer works from what is perceived, or a motion fails, the
executor replans from the perceived state, at most ``max_replans`` times, and refines the new
plan. Faults (:mod:`.faults`) are injected before the actions they name; they make the refined
motions stale, so the rest of the plan is refined again from the state they leave.

With ``RunOptions(plan_file=...)`` the first plan is read from an IPC plan file, validated
against the perceived initial state (:class:`~tooluse.errors.PlanFileError`, exit code 2).
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from tooluse import planning
from tooluse.atoms import Atom
from tooluse.errors import (ExecutionError, Interrupted, LimitReached, MotionError, NoPlanFound, StaleMotion,
                            ToolUseError)
from tooluse.execution.acting import execute_action
from tooluse.execution.faults import FaultSchedule
from tooluse.execution.knowledge import Knowledge
from tooluse.execution.metrics import final_metrics
from tooluse.execution.options import RunOptions, control_params
from tooluse.execution.monitor import check_rest, expected_after, fact_diff, replan_entry
from tooluse.execution.outputs import RunFolder
from tooluse.execution.planner import PlannedTask, ScenePlanner, plan_scene
from tooluse.execution.recorder import Recorder
from tooluse.execution.refinement import MAX_ROUNDS, Refinement, refine, skill_for
from tooluse.execution.report import RunReport, object_poses
from tooluse.interrupts import Deferred
from tooluse.interrupts import exit_code as interrupt_exit_code
from tooluse.perception import perceive
from tooluse.scene import Scene
from tooluse.sim import SimWorld
from tooluse.sim.command_log import Segment
from tooluse.sim.replay import check_state
from tooluse.skills import SKILLS, SkillContext

__all__ = ["RunOptions", "plan_scene", "refine_scene", "run_scene", "control_params"]

log = logging.getLogger(__name__)


class _Execution:
    """One run's mutable state: the world, the current plan and its refinement, the knowledge, the report."""

    def __init__(self, scene: Scene, goal: str | None, options: RunOptions, report: RunReport,
                 progress: Callable[[int, int, str, float], None] | None) -> None:
        self.scene, self.options, self.report, self.progress = scene, options, report, progress
        self.world = SimWorld(scene, physics=True) if options.physics else SimWorld(scene)
        self.planner = ScenePlanner(scene, goal, options.search, options.heuristic, config=options.config,
                                    time_limit=options.time_limit, memory_limit=options.memory_limit)
        self.recorder: Recorder | None = None
        report.seed = seed = options.seed if options.seed is not None else scene.execution.seed
        self.faults = FaultSchedule(options.faults, np.random.default_rng(seed), report.faults)
        self.skills: dict[str, Callable[..., None]] = {**SKILLS, **options.skills}
        self.replans, self.knowledge = 0, Knowledge(scene, self.planner.domain)
        report.knowledge = self.knowledge.items
        self.refined: Refinement | None = None  # the motions of self.ops, found from the world's state
        self.fresh = False  # self.refined was found from the world's state now (nothing executed since)
        self.task: planning.Task | None = None
        self.ops: list[planning.Operator] = []

    def perceive(self) -> frozenset[Atom]:
        return perceive(self.world.snapshot(), self.scene)

    def plan(self, facts: frozenset[Atom]) -> PlannedTask:
        """A plan from perceived ``facts`` and what the run has learnt."""
        planned = self.planner.plan(facts | self.knowledge.facts(self.world), excluded=self.knowledge.excluded)
        self.report.planning_time_s += planned.planning_time_s
        return planned

    def adopt(self, planned: PlannedTask) -> None:
        self.task, self.ops, self.refined = planned.task, list(planned.plan.actions), None

    def replan(self, facts: frozenset[Atom], predicted: frozenset[Atom], reason: str, executed: int,
               counted: bool = True) -> None:
        """Plan again from ``facts``; ``counted`` replans (recoveries) are limited by ``max_replans``,
        the replans of refinement by the knowledge they add (docs/refinement.md)."""
        if counted:
            self.replans += 1
            if self.replans > self.options.max_replans:
                raise ExecutionError(
                    f"(step {executed + 1})",
                    f"gave up after {self.options.max_replans} replan(s); last problem: {reason}",
                )
            log.warning("replanning (%d/%d) before step %d: %s", self.replans, self.options.max_replans,
                        executed + 1, reason)
        entry = replan_entry(executed, self.world.time, reason, predicted, facts)
        self.report.replans.append(entry)
        try:
            planned = self.plan(facts)
        except NoPlanFound as exc:
            learnt = f"; ruled out by what failed motions taught: {self.knowledge.explain()}" if self.knowledge.items else ""
            if executed == 0 and learnt and not self.report.faults:  # undisturbed, before the arm moved (exit 3)
                raise NoPlanFound(f"{exc}{learnt}") from None
            raise ExecutionError(f"(step {executed + 1})", f"cannot recover: {reason}; {exc}{learnt}") from None
        entry["plan"] = [op.name for op in planned.plan.actions]
        self.adopt(planned)

    def refine(self, facts: frozenset[Atom], executed: int) -> None:
        """Refine the rest of the plan from the world's state; while an action cannot be refined,
        learn why and plan again (bounded: MAX_ROUNDS, and each round adds knowledge)."""
        info = self.report.refinement
        for _ in range(MAX_ROUNDS):
            refined = refine(self.world, self.scene, self.ops, self.skills, control_params(self.scene))
            info["rounds"] += 1
            info["time_s"] += refined.wall_time_s
            info["ok"] = refined.ok
            info["actions"] = [a.to_dict() for a in refined.actions]
            if refined.ok:
                self.refined, self.fresh = refined, True
                if self.progress is not None:
                    self.progress(executed, executed + len(self.ops),
                                  f"refined {len(self.ops)} action(s): {refined.motion_time_s:.1f} s of motion, "
                                  f"found in {refined.wall_time_s:.2f} s", self.world.time)
                return
            op, error = refined.failed, refined.error
            assert op is not None and error is not None
            at = executed + len(refined.actions) + 1
            item = self.knowledge.learn(op, error, "refinement", at, refined.fork, self.world)
            reason = f"refinement: {op.name} cannot be done ({error}); learnt {item['fact'] or 'to exclude it'}"
            try:
                self.replan(facts, facts, reason, executed, counted=False)
            except (NoPlanFound, ExecutionError):
                if item["kind"] != "obstructs":
                    raise
                self.knowledge.demote(item)
                self.replan(facts, facts, f"refinement: {op.name} excluded ({item['reason']})", executed, counted=False)
        raise LimitReached(f"refinement: no plan refined in {MAX_ROUNDS} rounds (the refinement limit); "
                           f"learnt: {self.knowledge.explain()}")

    def start(self) -> frozenset[Atom]:
        """Perceive and plan (or read the plan file); the perceived facts."""
        facts = self.perceive()
        if self.options.plan_file is not None:
            planned = self.planner.read(facts, self.options.plan_file)
            self.report.planning_time_s += planned.planning_time_s
        else:
            planned = self.plan(facts)
        self.adopt(planned)
        self.report.plan = [op.name for op in self.ops]
        self.report.initial_facts = sorted(planning.format_atom(a) for a in planned.init_facts)
        return facts

    def run(self) -> None:
        report, facts = self.report, self.start()
        self.recorder = Recorder(self.world)
        ctx = SkillContext(self.world, self.scene, control_params(self.scene), on_step=self.recorder.record)
        predicted, executed, i = facts, 0, 0
        while True:
            if self.faults.apply(self.world, executed):
                facts, self.refined = self.perceive(), None  # the refined motions start elsewhere now
            assert self.task is not None
            check = check_rest(self.task, self.ops[i:], facts | self.knowledge.facts(self.world))
            if not check.ok:
                self.replan(facts, predicted, check.reason, executed)
                i, predicted = 0, facts
                continue
            if i == len(self.ops):
                report.success = True
                report.refinement["ok"] |= report.refinement["rounds"] == 0  # (nothing was left to refine)
                return
            if self.refined is None:
                del self.ops[:i]
                i = 0
                self.refine(facts, executed)
                continue  # (a refinement's replan is checked like any other)
            if not self.options.physics and self.stale(i):
                continue  # (refined again from the world as it is at the loop's top)
            op = self.ops[i]
            failure = self.act(ctx, op, i, executed)
            self.fresh = False
            executed += 1
            predicted = expected_after(op, facts)
            facts = self.perceive()
            step = report.steps[-1]
            step.facts_missing, step.facts_unexpected = fact_diff(predicted, facts)
            step.ok = failure is None and not step.facts_missing and not step.facts_unexpected
            if failure is not None:
                self.knowledge.learn(op, failure, "execution", executed, self.world, self.world)
                self.replan(facts, predicted, f"{op.name} failed: {failure}", executed)
                i, predicted = 0, facts
                continue
            i += 1

    def segment(self, i: int) -> Segment:
        assert self.refined is not None and self.refined.log is not None
        return self.refined.log.segments[i]

    def stale(self, i: int) -> bool:
        """Whether the world left the state action ``i``'s motions were found from (then they are dropped)."""
        try:
            check_state(self.world, self.segment(i))
        except StaleMotion as exc:
            if self.fresh:  # found from this very state: a replay would never match (a fork bug)
                raise ExecutionError(self.ops[i].name, f"its refined motion does not replay: {exc}") from None
            log.warning("%s", exc)
            self.refined = None
            return True
        return False

    def act(self, ctx: SkillContext, op: planning.Operator, i: int, executed: int) -> MotionError | None:
        """Execute ``op`` (a kinematic run replays its refined motions, a physics run runs its skill)."""
        assert self.refined is not None and self.recorder is not None
        skill = skill_for(self.skills, op, self.scene)
        if self.progress is not None:
            self.progress(executed + 1, executed + len(self.ops) - i, op.name, self.world.time)
        motions = None if self.options.physics else (self.segment(i), self.refined.actions[i].stats)
        return execute_action(self.world, ctx, op, skill, motions, self.recorder, self.report)


def refine_scene(scene: Scene, goal: str | None = None, options: RunOptions = RunOptions()) -> RunReport:
    """Plan and refine without executing (``tooluse plan --refine``): the report's ``plan``,
    ``refinement`` (each action's motion time) and ``knowledge``; its ``steps`` stay empty.
    A plan that cannot be refined under what was learnt raises :class:`NoPlanFound` (exit 3)."""
    report = RunReport(scene=str(scene.file), goal=goal if goal is not None else scene.goal)
    wall0, run = time.perf_counter(), _Execution(scene, goal, options, report, None)
    try:
        run.refine(run.start(), 0)
    except ToolUseError as exc:
        report.error, report.error_type, report.exit_code = str(exc), type(exc).__name__, exc.exit_code
        exc.report = report
        raise
    finally:
        report.wall_time_s = time.perf_counter() - wall0
    report.success = True
    return report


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
            run.faults.report_unapplied(len(report.steps))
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
