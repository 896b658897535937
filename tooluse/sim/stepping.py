"""The two ways a world steps: kinematic (the default) and DART dynamics (``physics=True``).

A stepper integrates one control step and reports the contacts no allowed pair
covers (``step``), and can put the arm back where the step started (``undo``,
after a collision, so a recovery can move away).

- :class:`KinematicStepper`: sets the arm's joints to ``q + q̇·dt`` (what DART's
  VELOCITY actuator integrates), then moves what the arm carries along the
  kinematic welds (tooluse.sim.grasp, tooluse.sim.coupling). No dynamics
  step; the checks leave out what a certified clearance rules out
  (tooluse.sim.clearance).
- :class:`PhysicsStepper`: ``PHYSICS_SUBSTEPS`` DART steps with the arm's joints
  VELOCITY-commanded, every contact checked.
"""

from __future__ import annotations

from collections.abc import Iterable

import dartpy as dart
import numpy as np

from tooluse.errors import ToolUseError
from tooluse.sim.building import PHYSICS_SUBSTEPS
from tooluse.sim.collision import CollisionMonitor, Contact
from tooluse.sim.coupling import Couplings
from tooluse.sim.grasp import Grasp
from tooluse.sim.robot import DartArm

__all__ = ["KinematicStepper", "PhysicsStepper"]


class _Stepper:
    substeps = 1

    def __init__(self, world: dart.simulation.World, arm: DartArm, collisions: CollisionMonitor) -> None:
        self._world, self._arm, self._collisions = world, arm, collisions
        self._time_step = world.getTimeStep()
        self._q_before: np.ndarray = np.zeros(arm.n_dofs)  # where the last step started

    def _set_time_step(self, sub: float) -> None:
        self._world.setTimeStep(sub)
        self._time_step = self._world.getTimeStep()

    def undo(self) -> None:
        """Put the arm back where the last step started, with no velocity command."""
        self._arm.set_positions(self._q_before)
        self._arm.set_velocity_commands(np.zeros(self._arm.n_dofs))

    def place(self, key: bytes, T_world_tip: np.ndarray | None = None) -> None:
        """Kinematic mode only (:meth:`KinematicStepper.place`): a physics step is dynamics."""
        raise ToolUseError("cannot place the arm step by step in a physics world (a replay is kinematic only)")


class KinematicStepper(_Stepper):
    """Integrate the joints; what the arm carries follows (grasp and couplings)."""

    def __init__(self, world: dart.simulation.World, arm: DartArm, collisions: CollisionMonitor,
                 hand: Grasp, couplings: Couplings) -> None:
        super().__init__(world, arm, collisions)
        self._hand, self._couplings, self._seated_in = hand, couplings, couplings.seated_in
        self._welds = couplings.kinematic_welds  # (the same dict for the world's life)

    def step(self, qdot: np.ndarray, dt: float, allowed: Iterable[frozenset[str]]) -> tuple[np.ndarray, list[Contact]]:
        """One step at joint velocities ``qdot``: the new joint positions (nothing but this
        arm moves the skeleton: its last q is the measured one) and the contacts no allowed
        pair covers. A hot loop: one call per control step, kept flat."""
        if abs(dt - self._time_step) > 1e-12:
            self._set_time_step(dt)
        arm, hand = self._arm, self._hand
        key_before = arm.applied_positions_bytes()
        q_before = self._q_before = np.frombuffer(key_before)
        q_new = q_before + qdot * dt  # what a VELOCITY actuator integrates
        arm.set_positions(q_new)
        held = hand.held
        T_world_held = None if held is None else hand.follow(held not in self._seated_in)
        if self._welds:
            self._couplings.follow(held, T_world_held)
        # (most steps: no check needed, tooluse.sim.clearance)
        hits = self._collisions.check_step(allowed, key_before, arm.applied_positions_bytes(), qdot, dt)
        return q_new, hits

    def undo(self) -> None:
        super().undo()
        self._carry()

    def place(self, key: bytes, T_world_tip: np.ndarray | None = None) -> None:
        """Put the arm at the joint positions ``key`` (float64 bytes, as a step set them: a
        replay, tooluse.sim.replay; ``T_world_tip``: the tip's pose there, if known) and
        what it carries with it, as :meth:`step` does, with no check."""
        self._arm.set_positions_bytes(key, T_world_tip)
        self._carry()

    def _carry(self) -> None:  # what the arm carries follows it (as step does)
        held = self._hand.held
        T_world_held = None if held is None else self._hand.follow(held not in self._seated_in)
        if self._welds:
            self._couplings.follow(held, T_world_held)


class PhysicsStepper(_Stepper):
    """DART dynamics: ``PHYSICS_SUBSTEPS`` World steps per control step, every contact checked."""

    substeps = PHYSICS_SUBSTEPS

    def step(self, qdot: np.ndarray, dt: float, allowed: Iterable[frozenset[str]]) -> tuple[np.ndarray, list[Contact]]:
        sub = dt / PHYSICS_SUBSTEPS
        if abs(sub - self._time_step) > 1e-12:
            self._set_time_step(sub)
        self._q_before = self._arm.positions()
        for _ in range(PHYSICS_SUBSTEPS):
            self._arm.set_velocity_commands(qdot)  # World.step() clears the commands
            self._world.step()
        self._arm.invalidate_cache()  # the skeleton moved under the arm's pose cache
        return self._arm.positions(), self._collisions.check(allowed)
