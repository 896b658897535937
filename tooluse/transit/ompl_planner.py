"""Collision-free joint-space transits with OMPL's RRTConnect, then shortcutting.

The planner sees the arm only through joint bounds and a validity callable
``is_valid(q) -> bool`` (a collision check on the kinematic copy, say): no
simulator is imported here. Several goal configurations (IK solutions of one
pose) can be given; the planner connects to whichever it reaches first.

Edges are checked at ``resolution`` radians: OMPL's motion validator checks
states ``longest valid segment fraction × maximum extent`` apart in the L2
norm, and we set that fraction so consecutive checked states are at most
``resolution`` apart in the L2 norm (so no joint moves more than that between
them); the straight-segment shortcut checks on the same spacing. A body point at
most ``r_j`` from joint ``j``'s axis then moves at most ``resolution/2 · ‖r‖₂``
between a checked state and the nearest unchecked one: pad the validity check by
that much (or more) to make the whole path, not only its checked states, free.

OMPL's Python objects left alive until the interpreter's shutdown make nanobind
print "leaked instance" lines on stderr. Every planning call therefore releases
what it built before returning (:func:`_release`: the validity callable replaced,
every reference dropped, so reference counting frees them at once; a plan leaves
no cycles for the garbage collector, measured with ``gc.collect()`` returning 0,
so no collection is forced: one costs about 0.1 s in a run's process).
OMPL's own log lines are routed through :mod:`logging`.
"""

from __future__ import annotations

import logging
import os
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tooluse.errors import NoTransitPath
from tooluse.transit.checks import as_bounds, as_configuration

__all__ = ["TransitPlan", "path_length", "plan_transit"]

logger = logging.getLogger(__name__)

PLANNER_NAME = "OMPL RRTConnect"
#: OMPL's samplers draw their seeds from one process-wide generator, set to this seed
#: (plus the run's index, so ``attempts`` runs differ) at the start of every RRTConnect
#: run: the same call gives the same plan.
OMPL_SEED = 1
_RESEED_NOTE = "Random number generation already started"
IsValid = Callable[[NDArray[np.float64]], bool]


@dataclass(frozen=True)
class TransitPlan:
    """A collision-free joint path (straight segments between ``waypoints``)."""

    waypoints: NDArray[np.float64]  # (k, n), first = start, last = the reached goal
    goal_index: int  # which of the given goals was reached
    planner: str
    planning_time_s: float
    raw_length: float  # L2 joint path length before shortcutting
    length: float  # after shortcutting
    checked_states: int = field(default=0)  # validity calls made while planning

    def as_dict(self) -> dict[str, object]:
        return {
            "planner": self.planner,
            "planning_time_s": self.planning_time_s,
            "raw_length_rad": self.raw_length,
            "length_rad": self.length,
            "waypoints": len(self.waypoints),
            "checked_states": self.checked_states,
        }


def path_length(waypoints: ArrayLike) -> float:
    """Sum of the L2 lengths of the straight joint segments."""
    w = np.asarray(waypoints, dtype=float)
    return float(np.sum(np.linalg.norm(np.diff(w, axis=0), axis=1))) if len(w) > 1 else 0.0


def _segment_free(a: NDArray[np.float64], b: NDArray[np.float64], is_valid: IsValid, resolution: float) -> bool:
    steps = max(1, int(np.ceil(float(np.linalg.norm(b - a)) / resolution)))
    return all(is_valid(a + (b - a) * (k / steps)) for k in range(1, steps + 1))


def plan_transit(
    start: ArrayLike,
    goals: Sequence[ArrayLike],
    lower: ArrayLike,
    upper: ArrayLike,
    is_valid: IsValid,
    *,
    time_limit: float = 1.0,
    resolution: float = 0.02,
    simplify: bool = True,
    attempts: int = 1,
    max_step: float | None = None,
    seed: int = OMPL_SEED,
) -> TransitPlan:
    """Plan from ``start`` to one of ``goals`` through valid configurations.

    A straight joint segment to a goal is tried first (no sampling when the way is
    free). ``attempts`` independent RRTConnect runs (each with ``time_limit``) are
    shortcut and the shortest path kept: one run's path, even shortcut, can wind
    far around an obstacle another run passes closely. ``max_step`` (rad, L2) is
    RRTConnect's range, the longest edge one extension adds (None: OMPL's default,
    a fifth of the space's extent): short steps keep the trees near the straight
    line, so a path around a small obstacle stays close to it. Run ``k`` seeds OMPL's
    generator with ``seed + k``: a call is deterministic, its runs differ, and a caller
    that needs another path than a call gave passes another ``seed``. Raises
    :class:`NoTransitPath` with the reason when the start is invalid, no goal is
    valid, or no path was found within ``time_limit`` seconds.
    """
    lo, hi = as_bounds(lower, upper)
    q0 = as_configuration(start, lo, hi, "start")
    if not goals:
        raise NoTransitPath(PLANNER_NAME, "no goal configuration given", time_limit)
    qs = [as_configuration(g, lo, hi, f"goal {i}") for i, g in enumerate(goals)]
    if not (time_limit > 0 and np.isfinite(time_limit)):
        raise ValueError(f"time_limit must be a positive number of seconds, got {time_limit!r}")
    if not (resolution > 0 and np.isfinite(resolution)):
        raise ValueError(f"resolution must be a positive angle in radians, got {resolution!r}")
    if max_step is not None and not (max_step > 0 and np.isfinite(max_step)):
        raise ValueError(f"max_step must be a positive angle in radians, got {max_step!r}")
    if not (isinstance(attempts, int) and attempts >= 1):
        raise ValueError(f"attempts must be a positive whole number, got {attempts!r}")

    calls = [0]

    def counted(q: NDArray[np.float64]) -> bool:
        calls[0] += 1
        return bool(is_valid(q))

    t0 = time.perf_counter()
    if not counted(q0):
        raise NoTransitPath(PLANNER_NAME, "the start configuration is in collision", time_limit)
    valid_goals = [i for i, q in enumerate(qs) if counted(q)]
    if not valid_goals:
        raise NoTransitPath(PLANNER_NAME, f"all {len(qs)} goal configurations are in collision", time_limit)
    for i in sorted(valid_goals, key=lambda i: float(np.linalg.norm(qs[i] - q0))):
        if _segment_free(q0, qs[i], counted, resolution):
            w = np.vstack([q0, qs[i]])
            length = path_length(w)
            return TransitPlan(w, i, "straight joint segment", time.perf_counter() - t0, length, length, calls[0])
    raw, path, goal_index = 0.0, None, -1
    for k in range(attempts):
        r, p, g = _rrt_connect(q0, [qs[i] for i in valid_goals], lo, hi, counted, time_limit, resolution, simplify,
                               max_step, seed + k)
        if p is not None and (path is None or path_length(p) < path_length(path)):
            raw, path, goal_index = r, p, g
    if path is None:
        raise NoTransitPath(PLANNER_NAME, "no collision-free path found in time", time_limit)
    return TransitPlan(
        path, valid_goals[goal_index], PLANNER_NAME, time.perf_counter() - t0, raw, path_length(path), calls[0]
    )


def _rrt_connect(
    q0: NDArray[np.float64],
    goals: list[NDArray[np.float64]],
    lo: NDArray[np.float64],
    hi: NDArray[np.float64],
    is_valid: IsValid,
    time_limit: float,
    resolution: float,
    simplify: bool,
    max_step: float | None,
    seed: int,
) -> tuple[float, NDArray[np.float64] | None, int]:
    from ompl import base as ob
    from ompl import geometric as og

    n = len(q0)
    space = ob.RealVectorStateSpace(n)
    bounds = ob.RealVectorBounds(n)
    for i in range(n):
        bounds.setLow(i, float(lo[i]))
        bounds.setHigh(i, float(hi[i]))
    space.setBounds(bounds)
    space.setLongestValidSegmentFraction(min(1.0, resolution / space.getMaximumExtent()))
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(lambda s: is_valid(np.fromiter((s[i] for i in range(n)), float, n)))
    held: list[object] = [space, bounds, si]
    with _ompl_log_to_logging(seed):
        try:
            si.setup()
            pdef = ob.ProblemDefinition(si)
            start = si.allocState()
            for i in range(n):
                start[i] = float(q0[i])
            pdef.addStartState(start)
            goal_states = ob.GoalStates(si)
            for g in goals:
                s = si.allocState()
                for i in range(n):
                    s[i] = float(g[i])
                goal_states.addState(s)
            pdef.setGoal(goal_states)
            planner = og.RRTConnect(si)
            if max_step is not None:
                planner.setRange(float(max_step))
            planner.setProblemDefinition(pdef)
            planner.setup()
            held += [pdef, goal_states, planner]
            status = planner.solve(float(time_limit))
            if not pdef.hasExactSolution():
                logger.debug("RRTConnect: %s", status)
                return 0.0, None, -1
            path = pdef.getSolutionPath()
            raw = float(path.length())
            if simplify:
                simplifier = og.PathSimplifier(si)
                held.append(simplifier)
                simplifier.simplifyMax(path)
            held.append(path)
            w = np.array([[path.getState(k)[i] for i in range(n)] for k in range(path.getStateCount())])
        finally:
            _release(si, held)
    end = w[-1]
    goal_index = int(np.argmin([np.max(np.abs(end - g)) for g in goals]))
    w[-1] = goals[goal_index]  # exactly the goal (OMPL stores it as a copy)
    return raw, w, goal_index


def _release(si: Any, held: list[object]) -> None:
    """Drop the callable and OMPL's objects now, not at shutdown."""
    si.setStateValidityChecker(_always_valid)
    held.clear()


def _always_valid(_state: object) -> bool:
    return True


class _ompl_log_to_logging:
    """OMPL writes its log lines to a temporary file; they are re-emitted at DEBUG/WARNING."""

    def __init__(self, seed: int) -> None:
        self.seed = seed

    def __enter__(self) -> None:
        from ompl import util as ou

        ou.noOutputHandler()  # outside our calls OMPL prints nothing (its default is stdout)
        fd, self.path = tempfile.mkstemp(prefix="tooluse-ompl-", suffix=".log")
        os.close(fd)
        self.handler = ou.OutputHandlerFile(self.path)
        ou.useOutputHandler(self.handler)
        ou.setLogLevel(ou.LOG_INFO)
        # every run starts OMPL's seed generator afresh, so the samplers and the simplifier
        # it makes draw the same numbers: a run's plan depends on its inputs only (OMPL
        # logs that reseeding after the first samples is not deterministic across threads;
        # that line is dropped, see __exit__)
        ou.RNG.setSeed(self.seed)

    def __exit__(self, *exc: object) -> None:
        from ompl import util as ou

        ou.restorePreviousOutputHandler()
        del self.handler  # its last reference: flushes and closes the file
        try:
            with open(self.path, encoding="utf-8", errors="replace") as f:
                for line in f:
                    if _RESEED_NOTE in line:
                        continue
                    level = logging.WARNING if line.startswith(("Warning", "Error")) else logging.DEBUG
                    logger.log(level, "OMPL %s", line.rstrip())
        finally:
            os.unlink(self.path)
