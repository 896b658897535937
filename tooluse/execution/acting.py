"""Executing one action on the run's world: its refined motions replayed, or its skill run live.

A kinematic run replays the command-log segment its refinement found (:mod:`.refinement`):
the same motions, bit for bit, with no goal selection or transit planning again; a physics
run (where dynamics decide what happens) runs the skill. Either way the step, its timings and
statistics join the report, and a motion error is returned, not raised.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from tooluse.errors import CollisionError, MotionError
from tooluse.execution.recorder import Recorder
from tooluse.execution.report import RunReport, StepReport
from tooluse.planning import Operator
from tooluse.sim import SimWorld
from tooluse.sim.command_log import Segment
from tooluse.skills import MotionStats, SkillContext

__all__ = ["execute_action"]


def execute_action(world: SimWorld, ctx: SkillContext, op: Operator, skill: Callable[..., None],
                   motions: tuple[Segment, MotionStats] | None, recorder: Recorder,
                   report: RunReport) -> MotionError | None:
    """Replay ``motions`` (a refined segment and its statistics) on ``world``, or without them
    run ``skill``; append the step to ``report``. Returns the motion's error, if it failed."""
    recorder.begin_action(op.name)
    ctx.stats = MotionStats() if motions is None else motions[1]
    step = StepReport(action=op.name)
    report.steps.append(step)
    t_sim, t_wall = world.time, time.perf_counter()
    failure: MotionError | None = None
    try:
        if motions is None:
            world.update_controlled_frame()  # the held object may have slipped
            skill(ctx, *op.args)
        else:
            world.replay(motions[0], on_step=recorder.record)
    except MotionError as exc:
        failure = exc
        step.error = str(exc)
        if isinstance(exc, CollisionError):
            report.metrics.collisions += 1
    finally:
        step.fill(ctx.stats, world.time - t_sim, time.perf_counter() - t_wall)
        report.metrics.ratchet_strokes += ctx.stats.ratchet_strokes
        report.metrics.max_path_deviation_m = max(report.metrics.max_path_deviation_m, ctx.stats.max_path_deviation_m)
    return failure
