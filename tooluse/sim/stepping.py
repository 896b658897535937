"""The two ways a world steps: kinematic (the default) and DART dynamics (``physics=True``).

A stepper integrates one control step (:meth:`advance`), reports the contacts
no allowed pair covers (:meth:`contacts`), and can put the arm back where the
step started (:meth:`undo`, after a collision, so a recovery can move away).

- :class:`KinematicStepper`: sets the arm's joints to ``q + q̇·dt`` (what DART's
  VELOCITY actuator integrates), then moves what the arm carries along the
  kinematic welds (the ``follow`` callback: grasp and couplings). No dynamics
  step; the checks leave out what a certified clearance rules out
  (tooluse.sim.clearance).
- :class:`PhysicsStepper`: ``PHYSICS_SUBSTEPS`` DART steps with the arm's joints
  VELOCITY-commanded, every contact checked.
"""

from __future__ import annotations

from collections.abc import Callable

import dartpy as dart
import numpy as np

from tooluse.sim.building import PHYSICS_SUBSTEPS
from tooluse.sim.collision import CollisionMonitor, Contact
from tooluse.sim.robot import DartArm

__all__ = ["KinematicStepper", "PhysicsStepper"]


class _Stepper:
    substeps = 1

    def __init__(self, world: dart.simulation.World, arm: DartArm, collisions: CollisionMonitor) -> None:
        self._world, self._arm, self._collisions = world, arm, collisions
        self._time_step = world.getTimeStep()
        self._q_before: np.ndarray | None = None

    def _set_time_step(self, dt: float) -> None:
        sub = dt / self.substeps if self.substeps > 1 else dt
        if abs(sub - self._time_step) > 1e-12:
            self._world.setTimeStep(sub)
            self._time_step = self._world.getTimeStep()

    def undo(self) -> None:
        """Put the arm back where the last step started, with no velocity command."""
        self._arm.set_positions(self._q_before)  # type: ignore[arg-type]
        self._arm.set_velocity_commands(np.zeros(self._arm.n_dofs))


class KinematicStepper(_Stepper):
    """Integrate the joints; what the arm carries follows (``follow``)."""

    def __init__(self, world: dart.simulation.World, arm: DartArm, collisions: CollisionMonitor,
                 follow: Callable[[], None]) -> None:
        super().__init__(world, arm, collisions)
        self._follow = follow
        self._step: tuple[bytes, np.ndarray, float] | None = None

    def advance(self, qdot: np.ndarray, dt: float) -> np.ndarray:
        """One step at joint velocities ``qdot``; the new joint positions (nothing but
        this arm moves the skeleton: its last q is the measured one)."""
        self._set_time_step(dt)
        key_before = self._arm.applied_positions_bytes()
        q_before = self._q_before = np.frombuffer(key_before)
        q_new = q_before + qdot * dt  # what a VELOCITY actuator integrates
        self._arm.set_positions(q_new)
        self._follow()
        self._step = (key_before, qdot, dt)
        return q_new

    def contacts(self, allowed) -> list[Contact]:  # type: ignore[no-untyped-def]
        key_before, qdot, dt = self._step  # type: ignore[misc]
        key_after = self._arm.applied_positions_bytes()
        # (most steps: no check needed, tooluse.sim.clearance)
        return self._collisions.check_step(allowed, key_before, key_after, qdot, dt)

    def undo(self) -> None:
        super().undo()
        self._follow()


class PhysicsStepper(_Stepper):
    """DART dynamics: ``PHYSICS_SUBSTEPS`` World steps per control step."""

    substeps = PHYSICS_SUBSTEPS

    def advance(self, qdot: np.ndarray, dt: float) -> np.ndarray:
        self._set_time_step(dt)
        self._q_before = self._arm.positions()
        for _ in range(PHYSICS_SUBSTEPS):
            self._arm.set_velocity_commands(qdot)  # World.step() clears the commands
            self._world.step()
        self._arm.invalidate_cache()  # the skeleton moved under the arm's pose cache
        return self._arm.positions()

    def contacts(self, allowed) -> list[Contact]:  # type: ignore[no-untyped-def]
        return self._collisions.check(allowed)
