"""The reference upper bound of a scene: are the plan's key poses reachable and connected?

Offline, on a kinematic world of the scene (:class:`tooluse.sim.SimWorld`), the actions of
the scene's plan (:func:`tooluse.execution.plan_scene`) are visited in order. Each action
that goes somewhere has a **key pose** (the target of its stroke) and an **approach
pose** (``approach_distance`` back along the target's z, where its transit ends), both
from the same target frames the skills use:

- ``pick`` / ``grasp-tool``: the TCP on the object's grip frame;
- ``place`` / ``return-tool``: the held object upright over the region's support surface,
  :data:`~tooluse.skills.grasping.CLEARANCE` above it;
- ``insert``: the screw's tip ``insert_depth`` inside the hole, on its axis;
- ``engage``: the tool's tip in the screw's head; ``drive``: the same at the seated depth.

A key pose is *reachable* when, at some turn about its symmetric axis (``turns`` samples
evenly spaced), goal selection (:func:`tooluse.motion.ik.solve_ik`, several solutions,
several seeds) gives a configuration at the key pose that is free of every contact but the
stroke's own (the object grasped, the block the screw enters, the head the tip enters)
and one at the approach pose that is free of every contact, the held object carried
along (:meth:`tooluse.sim.SimWorld.path_collision`). The transit into the approach pose
is *connected* when OMPL's RRTConnect (:func:`tooluse.transit.plan_transit`, a long
budget) finds a free joint path from where the previous action left the arm to any of
the reachable approach configurations. ``release`` / ``disengage`` and the lifts after a
grasp need no transit: their end (back along the approach axis) must be free.
The effects are applied as the skills apply them (grasp, release, a caught screw seated).

A scene is **under the bound** when every key pose is reachable and every transit
connected. Any method that uses these skills' key poses must find such a configuration
and such a path, so its successes lie under the bound, up to the sampling: a turn
between two samples, a configuration goal selection does not find, or a path RRTConnect
misses in its budget can make the bound refuse a scene a method solves
(``tools/bench_scenes.py`` counts those). It checks key poses, not the straight strokes
between an approach pose and its key pose, nor the drive's sweep: it is an upper bound,
not a plan.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tooluse.errors import NoTransitPath, ToolUseError
from tooluse.motion.ik import IKParams, solve_ik
from tooluse.scene import Scene
from tooluse.scene.supports import RESTING_TOLERANCE, region_support, support_under
from tooluse.sim import HAND, SimWorld
from tooluse.skills.engage import FLIP
from tooluse.skills.grasping import CLEARANCE, object_frames
from tooluse.skills.moves import offset_along_z
from tooluse.skills.turns import turned_about_z
from tooluse.transit import plan_transit

Pairs = tuple[tuple[str, str], ...] | list[tuple[str, str]]

__all__ = ["BoundParams", "BoundVerdict", "ActionCheck", "reference_bound"]


@dataclass(frozen=True)
class BoundParams:
    turns: int = 24  # samples of the free turn (15 degrees apart)
    goals: int = 6  # reachable turns collected as transit goals before the rest are skipped
    ik: IKParams = IKParams(min_solutions=4, max_attempts=80)
    ik_seeds: int = 2  # goal selections per turn (the previous configuration, then the home one)
    transit_time_s: float = 10.0  # OMPL budget per transit
    resolution: float = 0.02  # rad: edge checks of the transit


@dataclass(frozen=True)
class ActionCheck:
    action: str
    reachable_turns: int | None  # of those tried (None: the action has no key pose)
    connected: bool | None  # None: no transit into it
    transit: str = ""  # how it was connected: "straight joint segment", "OMPL RRTConnect"


@dataclass(frozen=True)
class BoundVerdict:
    feasible: bool
    reason: str  # the first key pose or transit that failed ("" when feasible)
    actions: tuple[ActionCheck, ...] = ()
    time_s: float = 0.0
    plan: tuple[str, ...] = field(default=())

    def to_dict(self) -> dict[str, Any]:
        return {"feasible": self.feasible, "reason": self.reason, "time_s": round(self.time_s, 3),
                "plan": list(self.plan),
                "actions": [{"action": a.action, "reachable_turns": a.reachable_turns, "connected": a.connected,
                             "transit": a.transit} for a in self.actions]}


class _Infeasible(Exception):
    pass


class _Walk:
    """The kinematic world walked through the plan: where the arm is, what it may start from."""

    def __init__(self, scene: Scene, params: BoundParams) -> None:
        self.scene, self.p = scene, params
        self.world = SimWorld(scene)
        self.home = self.world.arm.positions()
        self.q = self.home.copy()
        self.checks: list[ActionCheck] = []

    # ---------------------------------------------------------------- queries
    def free(self, q: np.ndarray, allowed: Pairs = ()) -> bool:
        return self.world.path_collision([q], self.world.expand_allowed(allowed)) is None

    def solve(self, T: np.ndarray, seed: np.ndarray, allowed: Pairs, rng: int) -> list[np.ndarray]:
        """Free configurations at ``T`` (goal selection seeded at ``seed``, then at home)."""
        out: list[np.ndarray] = []
        for s in (seed, self.home)[: self.p.ik_seeds]:
            ik = solve_ik(self.world.kinematic_copy(), T, s, self.p.ik, rng=rng)
            out += [q for q in ik.solutions if self.free(q, allowed)]
            if out:
                break
        return out

    def candidates(self, T0: np.ndarray, approach: float, allowed: Pairs,
                   what: str) -> list[tuple[np.ndarray, np.ndarray]]:
        """(approach configuration, key configuration) at the reachable sampled turns of ``T0``."""
        found: list[tuple[np.ndarray, np.ndarray]] = []
        for k in range(self.p.turns):
            T = turned_about_z(T0, 2 * math.pi * k / self.p.turns)
            for q_key in self.solve(T, self.q, allowed, rng=k):
                q_app = self.solve(offset_along_z(T, -approach), q_key, [], rng=k)
                if q_app:
                    found.append((q_app[0], q_key))
                    break
            if len(found) >= self.p.goals:
                break
        if not found:
            raise _Infeasible(f"{what}: no collision-free configuration at any of {self.p.turns} turns")
        return found

    def connect(self, goals: list[tuple[np.ndarray, np.ndarray]], what: str) -> tuple[np.ndarray, str]:
        """The key configuration whose approach OMPL reaches from ``self.q``, and how."""
        pairs = self.world.expand_allowed(())

        def valid(q: np.ndarray) -> bool:
            return self.world.path_collision([q], pairs) is None

        arm = self.world.kinematic_copy()
        try:
            plan = plan_transit(self.q, [g[0] for g in goals], arm.lower, arm.upper, valid,
                                time_limit=self.p.transit_time_s, resolution=self.p.resolution)
        except NoTransitPath as exc:
            raise _Infeasible(f"{what}: transit not connected ({exc.reason})") from None
        return goals[plan.goal_index][1], plan.planner

    def retreat(self, T_end: np.ndarray, allowed: Pairs, what: str) -> None:
        """The arm backs off (or lifts) to ``T_end`` in a straight stroke: its end must be free."""
        ends = self.solve(T_end, self.q, allowed, rng=0)
        if not ends:
            raise _Infeasible(f"{what}: the end of the retreat is not free")
        self.q = ends[0]
        self.world.arm.set_positions(self.q)

    # ---------------------------------------------------------------- actions
    def go(self, action: str, T0: np.ndarray, allowed: Pairs) -> None:
        ex = self.scene.execution
        goals = self.candidates(T0, ex.approach_distance, allowed, action)
        q_key, how = self.connect(goals, action)
        self.checks.append(ActionCheck(action, len(goals), True, how))
        self.q = q_key
        self.world.arm.set_positions(q_key)

    def take(self, action: str, name: str) -> None:
        w = self.world
        p = w.T_world(name)[:3, 3]
        under = support_under(self.scene, float(p[0]), float(p[1]), float(p[2]) + RESTING_TOLERANCE, w.T_world)
        support = "table" if under is None else under.name
        T_object_grip, _ = object_frames(self.scene, name)
        self.go(action, w.T_world(name) @ T_object_grip, [(HAND, name), (name, support)])
        w.grasp(name)
        lifted = w.arm.forward(self.q)
        lifted[2, 3] += self.scene.execution.approach_distance
        self.retreat(lifted, [], f"{action}: lift")

    def put(self, action: str, name: str, place: str) -> None:
        w, region = self.world, self.scene.place(place)
        support = region_support(self.scene, region, w.T_world)
        top_z = self.scene.table.top_z if support is None else support.z
        T_world_object = np.eye(4)
        T_world_object[:3, 3] = [region.center[0], region.center[1], top_z + CLEARANCE]
        self.go(action, T_world_object @ object_frames(self.scene, name)[1], [])
        self.let_go(action, name)

    def let_go(self, action: str, name: str) -> None:
        """Open the hand (a screw the hole catches is seated) and back off along the approach axis."""
        w = self.world
        w.release()
        hole = w.catching_hole(name)
        if hole is not None and name in {s.name for s in self.scene.screws}:
            w.seat_screw(name, hole)
        T_back = offset_along_z(w.arm.forward(self.q), -self.scene.execution.approach_distance)
        self.retreat(T_back, [], f"{action}: retreat")

    def head(self, screw: str, deeper: float) -> np.ndarray:
        T_head = self.world.T_world(screw) @ self.scene.screw(screw).T_screw_head() @ FLIP
        return offset_along_z(T_head, deeper)

    def visit(self, schema: str, args: tuple[str, ...], action: str) -> None:
        ex = self.scene.execution
        if schema in ("pick", "grasp-tool"):
            self.take(action, args[0])
        elif schema in ("place", "return-tool"):
            self.put(action, args[0], args[1])
        elif schema == "insert":
            spec = self.scene.hole(args[1])
            T_hole = self.world.T_world(spec.block) @ spec.T_block_hole()
            self.go(action, offset_along_z(T_hole, ex.insert_depth), [(args[0], spec.block)])
        elif schema == "release":
            self.let_go(action, args[0])
            self.checks.append(ActionCheck(action, None, None))
        elif schema == "engage":
            self.go(action, self.head(args[1], 0.0), [(args[0], args[1])])
        elif schema == "drive":
            spec = self.scene.hole(args[2])
            T = self.head(args[1], spec.seated_depth - ex.insert_depth)
            found = [q for k in range(self.p.turns) for q in self.solve(
                turned_about_z(T, 2 * math.pi * k / self.p.turns), self.q,
                [(args[0], args[1]), (args[0], spec.block)], rng=k)[:1]]
            if not found:
                raise _Infeasible(f"{action}: no collision-free configuration at the seated depth at any turn")
            self.checks.append(ActionCheck(action, len(found), None))
            self.q = min(found, key=lambda q: float(np.linalg.norm(q - self.q)))
            self.world.arm.set_positions(self.q)
        elif schema == "disengage":
            T_back = offset_along_z(self.world.arm.forward(self.q), -ex.approach_distance)
            self.retreat(T_back, [(args[0], args[1])], f"{action}: retreat")
            self.checks.append(ActionCheck(action, None, None))
        else:
            raise _Infeasible(f"{action}: no key poses known for '{schema}'")


def reference_bound(scene: Scene, goal: str | None = None, params: BoundParams = BoundParams()) -> BoundVerdict:
    """Whether ``scene`` is under the reference bound (the module docstring), and why not."""
    from tooluse.execution import plan_scene

    t0 = time.perf_counter()
    walk = _Walk(scene, params)
    try:
        ops = plan_scene(scene, goal, world=walk.world).plan.actions
    except ToolUseError as exc:
        return BoundVerdict(False, f"no plan: {exc}", (), time.perf_counter() - t0)
    names = tuple(op.name for op in ops)
    try:
        for op in ops:
            walk.visit(op.schema, tuple(op.args), op.name)
    except _Infeasible as exc:
        return BoundVerdict(False, str(exc), tuple(walk.checks), time.perf_counter() - t0, names)
    return BoundVerdict(True, "", tuple(walk.checks), time.perf_counter() - t0, names)
