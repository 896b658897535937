"""Tool-screw couplings: a tool's tip welded into a screw's head.

Physics mode: a WeldJointConstraint between the two bodies; the screw's
ScrewJoint does the rest. Kinematic mode: a *kinematic weld* kept as the
screw's pose in the tool's frame. Each step a seated screw coupled to the held
tool turns on its joint by the tool's turn about the screw axis (depth coupled
by the pitch, clamped to the joint's range: :meth:`ScrewJoints.turn`), and a
tool left in a screw's head follows the screw.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import dartpy as dart
import numpy as np

from tooluse.sim.bodies import iso
from tooluse.sim.clearance import Clearance
from tooluse.sim.pose_cache import PoseCache
from tooluse.sim.screw_joints import ScrewJoints

__all__ = ["Couplings"]


class Couplings:
    """The tool-screw welds of one world."""

    def __init__(self, screws: ScrewJoints, cache: PoseCache, T_world: Callable[[str], np.ndarray],
                 bodies: dict[str, Any], solver: Any, keep: list[object], physics: bool) -> None:
        self._screws, self._cache, self._T_world, self._bodies = screws, cache, T_world, bodies
        self._solver, self._keep, self._physics = solver, keep, physics
        self._welds: dict[tuple[str, str], object] = {}
        self._T_tool_screw: dict[tuple[str, str], np.ndarray] = {}  # kinematic welds
        self.clearance: Clearance | None = None  # told how far a turned screw moved

    @property
    def kinematic_welds(self) -> dict[tuple[str, str], np.ndarray]:
        """(tool, screw) -> T_tool_screw of each coupling (the same dict for the world's life)."""
        return self._T_tool_screw

    @property
    def seated_in(self) -> dict[str, str]:
        """Seated screw -> its hole."""
        return self._screws.seated_in

    @property
    def pairs(self) -> frozenset[tuple[str, str]]:
        """The coupled (tool, screw) pairs."""
        return frozenset(self._welds)

    def couple(self, tool: str, screw: str, T_tool_screw: np.ndarray | None = None) -> bool:
        """Weld ``tool`` to ``screw`` where they are (kinematic weld: at ``T_tool_screw`` if
        given, bit for bit: a fork or a replay); False if they already are."""
        key = (tool, screw)
        if key in self._welds:
            return False
        weld: object = "kinematic"
        if self._physics:
            weld = dart.constraint.WeldJointConstraint(self._bodies[tool], self._bodies[screw])
            self._solver.addConstraint(weld)
            self._keep.append(weld)
        self._welds[key] = weld
        if T_tool_screw is None:
            T_tool_screw = np.linalg.inv(self._T_world(tool)) @ self._T_world(screw)
        self._T_tool_screw[key] = np.array(T_tool_screw, dtype=float)
        return True

    def uncouple(self, tool: str, screw: str) -> None:
        weld = self._welds.pop((tool, screw), None)
        self._T_tool_screw.pop((tool, screw), None)
        self._screws.forget_zero_frame(screw)
        if weld is not None and self._physics:
            self._solver.removeConstraint(weld)

    def follow(self, held: str | None, T_world_held: np.ndarray | None) -> None:
        """Kinematic step: turn the seated screws coupled to the held tool (at ``T_world_held``,
        ``None``: read it), move a tool left in a head with its screw."""
        seated = self._screws.joints
        for (tool, screw), T_tool_screw in self._T_tool_screw.items():
            if screw not in seated:
                continue
            if tool == held:
                T_tool = T_world_held if T_world_held is not None else self._T_world(tool)
                self.turn(screw, T_tool.dot(T_tool_screw))
            elif tool not in self._screws.seated_in:  # a tool left in the head follows the screw
                self._bodies[tool].getParentJoint().setTransform(
                    iso(self._T_world(screw) @ np.linalg.inv(T_tool_screw))
                )
                self._cache.moved(tool)
                if self.clearance is not None:
                    self.clearance.invalidate()

    def turn(self, screw: str, T_world_wanted: np.ndarray) -> float:
        """Turn a seated screw's joint to the turn about its axis closest to ``T_world_wanted``
        (clamped to its range); return the angle turned (rad)."""
        angle = self._screws.turn(screw, T_world_wanted)
        if angle:
            self._cache.turned(screw)
            if self.clearance is not None:  # the screw's points moved this far at most
                self.clearance.world_moved(self._screws.frame(screw).turn_distance(angle))
        return angle
