"""Command logs and their replay in real DART: motions found on a fork, executed on the world.

The demo's skills run on a fork with the world logging; the log replayed on the
source gives the same trajectory, bit for bit, as the skills give on a fresh world; a
world a fault edited is refused at the first boundary whose logged state it is not in
(StaleMotion), before anything of that segment moves; logged collisions and edits
replay as they happened.
"""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers import DEMO_SCENE
from tests.skills.conftest import SCENES
from tests.sim.test_fork import GOAL, SEQUENCE, assert_same_state, assert_same_trajectory, run, state
from tooluse.errors import CollisionError, StaleMotion, ToolUseError
from tooluse.execution.recorder import Recorder
from tooluse.perception import perceive
from tooluse.scene import Scene, load_scene
from tooluse.sim import SimWorld, edits
from tooluse.sim.command_log import CommandLog, Event, Steps


@pytest.fixture(scope="module")
def scene() -> Scene:
    return load_scene(DEMO_SCENE)


def name_of(action: tuple[str, ...]) -> str:
    return f"({' '.join(action)})"


def logged_run(world: SimWorld, actions: list[tuple[str, ...]], recorder: Recorder | None = None) -> CommandLog:
    """The actions' skills on ``world`` while it logs, one marked segment per action."""
    with world.logging() as log:
        for action in actions:
            log.mark(name_of(action))
            run(world, [action], recorder)
    return log


@pytest.fixture(scope="module")
def demo_log(scene: Scene) -> tuple[CommandLog, Recorder]:
    """The whole demo plan logged on a fork of a fresh world, with the fork's trajectory."""
    fork = SimWorld(scene).fork()
    recorder = Recorder(fork)
    return logged_run(fork, SEQUENCE, recorder), recorder


def test_the_log_has_one_segment_per_action_with_its_steps_and_events(demo_log) -> None:  # type: ignore[no-untyped-def]
    log, recorder = demo_log
    assert [s.name for s in log.segments] == [name_of(a) for a in SEQUENCE]
    assert log.n_steps == recorder.n_steps - 1  # (the recorder's first row is the start)
    times = recorder.arrays()["time"]
    assert sum(s.duration for s in log.segments) == pytest.approx(times[-1] - times[0], abs=1e-9)
    events = [c.method for s in log.segments for c in s.commands if isinstance(c, Event)]
    assert {"grasp", "release", "seat_screw", "couple", "uncouple", "update_controlled_frame"} <= set(events)
    assert log.closed and all(s.end is not None for s in log.segments)
    for before, after in zip(log.segments, log.segments[1:]):
        assert before.end is after.start  # one state at each boundary
    with pytest.raises(KeyError, match="segments"):
        log.segment("(fly)")


def test_replaying_the_log_gives_the_trajectory_the_skills_give(scene: Scene, demo_log) -> None:  # type: ignore[no-untyped-def]
    log, on_fork = demo_log
    world = SimWorld(scene)
    replayed = Recorder(world)
    world.replay(log, on_step=replayed.record, on_mark=replayed.begin_action)
    assert GOAL <= perceive(world.snapshot(), scene)
    skills = SimWorld(scene)
    ran = Recorder(skills)
    for action in SEQUENCE:  # (run() begins each action on the recorder)
        run(skills, [action], ran)
    assert_same_trajectory(replayed, ran)
    assert_same_trajectory(replayed, on_fork)
    assert_same_state(world, skills, tol=0.0)
    assert world.time == skills.time


def test_segments_replay_one_at_a_time_and_a_fault_makes_the_next_one_stale(scene: Scene, demo_log) -> None:  # type: ignore[no-untyped-def]
    log, _ = demo_log
    world = SimWorld(scene)
    world.replay(log.segments[0])  # pick
    assert world.held == "screw1"
    edits.displace_object(world, "driver1", np.array([0.01, 0.0, 0.0]))  # a fault between actions
    before = state(world)
    with pytest.raises(StaleMotion, match=r"\(insert screw1 hole1\).*'driver1' is 10 mm") as caught:
        world.replay(log.segments[1:])
    assert caught.value.action == "(insert screw1 hole1)"
    after = state(world)
    assert np.array_equal(before["q"], after["q"]) and before["time"] == after["time"]  # nothing moved
    # the caller refines again from the world as it is: a new fork, logged
    fork = world.fork()
    again = logged_run(fork, SEQUENCE[1:])
    world.replay(again)
    assert GOAL <= perceive(world.snapshot(), scene)
    assert_same_state(world, fork, tol=0.0)


def test_a_stale_arm_or_grasp_is_found_too(scene: Scene, demo_log) -> None:  # type: ignore[no-untyped-def]
    log, _ = demo_log
    world = SimWorld(scene)
    world.replay(log.segments[0])
    edits.slip_grasp(world, 0.003)  # the screw slid in the hand: the arm is where it was
    with pytest.raises(StaleMotion, match="screw1"):
        world.replay(log.segment("(insert screw1 hole1)"))
    moved = SimWorld(scene)
    q = moved.arm.positions()
    q[0] += 1e-6
    moved.arm.set_positions(q)
    with pytest.raises(StaleMotion, match="arm joint 0"):
        moved.replay(log)
    empty = SimWorld(scene)
    empty.grasp("screw1")
    with pytest.raises(StaleMotion, match="holds"):
        empty.replay(log)
    with pytest.raises(StaleMotion, match="another scene"):
        SimWorld(load_scene(SCENES["panda"])).replay(log)


def test_a_logged_collision_replays_as_it_happened(scene: Scene) -> None:
    world = SimWorld(scene)
    fork = world.fork()
    qdot = np.zeros(fork.arm.n_dofs)
    qdot[1] = 0.8  # the shoulder down into the table
    with fork.logging() as log, pytest.raises(CollisionError) as hit:
        log.mark("(down)")
        for _ in range(2000):
            fork.step(qdot, scene.execution.dt)
    steps = log.segments[0].commands[0]
    assert isinstance(steps, Steps) and steps.collision == (hit.value.body_a, hit.value.body_b, hit.value.depth)
    rows = Recorder(world)
    with pytest.raises(CollisionError) as again:
        world.replay(log, on_step=rows.record)
    assert (again.value.body_a, again.value.body_b) == (hit.value.body_a, hit.value.body_b)
    assert rows.n_steps == len(steps)  # the start, and every step but the one put back
    assert_same_state(world, fork, tol=0.0)


def test_logged_edits_replay_to_the_same_world(scene: Scene) -> None:
    world = SimWorld(scene)
    fork = world.fork()
    with fork.logging() as log:
        edits.move_block(fork, "block1", np.array([0.02, 0.0, 0.0]))
        edits.block_place(fork, "spot1")
        edits.displace_object(fork, "screw1", np.array([0.0, 0.01, 0.0]))
        fork.grasp("driver1")
        edits.drop_held(fork)
    assert {c.method for c in log.segments[0].commands if isinstance(c, Event)} == {
        "move_block", "add_obstacle", "set_object_pose", "grasp", "release"}
    world.replay(log)
    assert_same_state(world, fork, tol=0.0)
    assert "obstacle_spot1" in world.obstacles


def test_replay_refuses_a_physics_world_and_logs_one_at_a_time(scene: Scene, demo_log) -> None:  # type: ignore[no-untyped-def]
    log, _ = demo_log
    physics = SimWorld(scene, physics=True)
    with pytest.raises(ToolUseError, match="physics world"):
        physics.replay(log)
    with pytest.raises(ToolUseError, match="log a fork"):
        with physics.logging():
            pass
    world = SimWorld(scene)
    with world.logging() as first:
        with pytest.raises(ToolUseError, match="already logs"):
            with world.logging():
                pass
        first.mark("(nothing)")
    assert [s.name for s in first.segments] == ["(nothing)"]  # an empty segment is renamed
    with pytest.raises(ValueError, match="closed"):
        first.mark("(late)")
    with world.logging() as own:  # its own open log: it is no longer where the log started
        world.step(np.full(world.arm.n_dofs, 0.01), scene.execution.dt)
        with pytest.raises(StaleMotion, match="arm joint"):
            world.replay(own)


def test_a_world_that_logs_while_it_replays_logs_the_same_commands(scene: Scene, demo_log) -> None:  # type: ignore[no-untyped-def]
    log, _ = demo_log
    world = SimWorld(scene)
    with world.logging() as relog:
        world.replay(log, on_mark=relog.mark)
    assert [s.name for s in relog.segments] == [s.name for s in log.segments]
    assert [s.n_steps for s in relog.segments] == [s.n_steps for s in log.segments]
    other = SimWorld(scene)
    other.replay(relog)
    assert_same_state(other, world, tol=0.0)
