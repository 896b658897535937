"""Refinement: every action of a plan is given its motions on a kinematic fork before the arm moves.

:func:`refine` forks the world (:meth:`tooluse.sim.SimWorld.fork`: a kinematic copy in its
current state) and runs each action's skill in order, with the run's
:class:`~tooluse.skills.SkillContext` and control parameters, while the fork logs its state
changes, one segment per action (``log.mark(action)``). The result has each action's motion
(simulated) time and statistics and, if the plan cannot be refined, the first action that
failed and why. A kinematic run then replays the log on its world (the same motions, bit for
bit, with no second goal selection or transit planning); a physics run runs the skills live.
What a failure teaches the planner: :mod:`tooluse.execution.knowledge`; docs/refinement.md.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from tooluse.errors import MotionError, UnknownName
from tooluse.motion import ResolvedRateParams
from tooluse.planning import Operator
from tooluse.scene import Scene
from tooluse.sim import SimWorld
from tooluse.sim.command_log import CommandLog
from tooluse.skills import MotionStats, SkillContext

__all__ = ["RefinedAction", "Refinement", "refine", "skill_for", "MAX_ROUNDS"]

log = logging.getLogger(__name__)

#: Most refinement rounds (refine, learn, plan again) before one plan is found that refines.
#: Each round adds a new knowledge item, so the loop ends anyway; this bounds its cost.
MAX_ROUNDS = 20


@dataclass(frozen=True)
class RefinedAction:
    """One action with its motions found: its motion (simulated) time and statistics."""

    op: Operator
    motion_time_s: float
    stats: MotionStats

    def to_dict(self) -> dict[str, Any]:
        return {"action": self.op.name, "motion_time_s": self.motion_time_s}


@dataclass
class Refinement:
    """The result of refining a plan (or its rest) from one state of the world.

    ``actions``: the refined actions, in order; ``log``: the fork's command log (segment k is
    action k); ``failed`` / ``error``: the first action that could not
    be refined and its error; ``fork``: the world it was refined on (where ``failed`` failed)."""

    actions: list[RefinedAction]
    fork: SimWorld
    log: CommandLog | None = None
    failed: Operator | None = None
    error: MotionError | None = None
    wall_time_s: float = 0.0

    @property
    def ok(self) -> bool:
        return self.failed is None

    @property
    def motion_time_s(self) -> float:
        return sum(a.motion_time_s for a in self.actions)


def skill_for(skills: Mapping[str, Callable[..., None]], op: Operator, scene: Scene) -> Callable[..., None]:
    skill = skills.get(op.schema)
    if skill is None:
        raise UnknownName("skill for action", op.schema, skills, where=str(scene.domain))
    return skill


def refine(world: SimWorld, scene: Scene, ops: Sequence[Operator], skills: Mapping[str, Callable[..., None]],
           params: ResolvedRateParams) -> Refinement:
    """Run ``ops``' skills in order on a kinematic fork of ``world`` (logging its state changes);
    stop at the first that fails. ``world`` itself does not change."""
    t0 = time.perf_counter()
    fork = world.fork()
    ctx = SkillContext(fork, scene, params)
    result = Refinement([], fork)
    with fork.logging() as motions:
        result.log = motions
        for op in ops:
            skill = skill_for(skills, op, scene)
            motions.mark(op.name)
            ctx.stats = MotionStats()
            t_sim = fork.time
            try:
                fork.update_controlled_frame()
                skill(ctx, *op.args)
            except MotionError as exc:
                result.failed, result.error = op, exc
                break
            result.actions.append(RefinedAction(op, fork.time - t_sim, ctx.stats))
    result.wall_time_s = time.perf_counter() - t0
    log.info("refined %d of %d action(s) (%.2f s of motion) in %.3f s%s", len(result.actions), len(ops),
             result.motion_time_s, result.wall_time_s,
             "" if result.ok else f"; {result.failed.name if result.failed else ''} failed: {result.error}")
    return result
