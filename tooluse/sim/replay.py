"""Replaying a command log on another world: motions found on a fork, executed without redoing them.

A :class:`~tooluse.sim.command_log.CommandLog` made on one world (typically a
:meth:`~tooluse.sim.world.SimWorld.fork`, where the skills chose goals, solved IK,
dry-ran lines and planned transits) is applied to another kinematic world in the
same start state: each logged step puts the arm at the joint positions the step set
(bit for bit) and moves what it carries, each event is made again with the logged
arguments. Nothing is chosen, solved or planned again, so the replayed trajectory
equals the logged one, bit for bit, when the target starts in the logged state.

**Why a replay skips the per-step collision check**: every configuration it sets
was checked (or certified clear, tooluse.sim.clearance) when the log was made, on a
world whose geometry was the same. That holds exactly as long as the target is in
the state the segment was logged from, so that is what a replay checks instead, at
each segment (action) boundary: the arm's joints, every object's and block's pose,
what the hand holds, couplings, seated screws and obstacles
(:meth:`WorldState.difference`, within :data:`~tooluse.sim.command_log.STATE_TOL`).
A world that changed (a fault pushed an object, moved a block, added an obstacle)
raises :class:`~tooluse.errors.StaleMotion` before any of that segment's commands
run; the caller refines the action again on a fresh fork. A segment that logged a
collision raises the same :class:`~tooluse.errors.CollisionError` where it did.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING

import numpy as np

from tooluse.errors import CollisionError, StaleMotion, ToolUseError
from tooluse.sim.command_log import STATE_TOL, CommandLog, Event, Segment, Steps, WorldState

if TYPE_CHECKING:
    from tooluse.sim.world import SimWorld

__all__ = ["replay", "check_state", "REPLAYED_EVENTS"]

#: The facade events a log may hold (a replay makes nothing else).
REPLAYED_EVENTS = frozenset({
    "grasp", "release", "update_controlled_frame", "couple", "uncouple", "seat_screw",
    "set_object_pose", "move_block", "add_obstacle",
})


def _nothing() -> None:
    return None


def check_state(world: SimWorld, segment: Segment, tol: float = STATE_TOL) -> None:
    """Raise :class:`StaleMotion` unless ``world`` is in the state ``segment`` was logged from."""
    why = segment.start.difference(WorldState.of(world), tol)
    if why is not None:
        raise StaleMotion(segment.name, why)


def replay(world: SimWorld, log: CommandLog | Segment | Iterable[Segment],
           on_step: Callable[[], None] = _nothing, on_mark: Callable[[str], None] | None = None,
           tol: float = STATE_TOL) -> None:
    """Apply ``log`` (a whole log, one segment, or segments in order) to kinematic ``world``:
    per segment, :func:`check_state`, then ``on_mark(segment.name)``, then its commands,
    ``on_step()`` after each step (as a skill's step runner calls its context's hook)."""
    if world.physics:
        raise ToolUseError("cannot replay a command log on a physics world: a replay sets the arm's "
                           "joints step by step (kinematic mode only); run the skills there instead")
    if isinstance(log, CommandLog):
        segments = list(log.segments)
    elif isinstance(log, Segment):
        segments = [log]
    else:
        segments = list(log)
    for segment in segments:  # (lists taken first: a log still growing replays what it held)
        check_state(world, segment, tol)
        if on_mark is not None:
            on_mark(segment.name)
        for command in list(segment.commands):
            if isinstance(command, Steps):
                _steps(world, command, on_step)
            else:
                _event(world, command)
    world.collisions.invalidate_clearance()  # (a certificate never spans a replay)


def _steps(world: SimWorld, steps: Steps, on_step: Callable[[], None]) -> None:
    """The logged steps, each then ``on_step()``: the replay's hot loop."""
    place = world.unchecked_step
    keys, dts, tips, n = steps.keys, steps.dts, steps.tips, len(steps.keys)
    last = n - 1 if steps.collision is not None else n  # a collided step is put back, not recorded
    for i in range(last):
        place(keys[i], dts[i], tips[i])
        on_step()
    if steps.collision is not None:
        place(keys[last], dts[last])
        raise CollisionError(*steps.collision)


def _event(world: SimWorld, event: Event) -> None:
    if event.method not in REPLAYED_EVENTS:
        raise ToolUseError(f"cannot replay event '{event.method}'; valid events: {', '.join(sorted(REPLAYED_EVENTS))}")
    kwargs = {k: (np.array(v) if isinstance(v, np.ndarray) else v) for k, v in event.kwargs.items()}
    getattr(world, event.method)(*event.args, **kwargs)
