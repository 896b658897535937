"""SimWorld.fork() in real DART: a kinematic world in the source's state at points of a demo run.

At each point (the start, after pick, after insert and release, with the tool held,
mid-drive with the tool coupled to the screw, after fault edits, from a physics
world) the fork perceives the same facts and every body's pose agrees with the
source; the rest of the plan's skills succeed on the fork and leave the source as it
was; and, from a kinematic source, the same skills on the source then give the very
trajectory they gave on the fork.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from tests.helpers import DEMO_SCENE
from tests.skills.conftest import SCENES, SEQUENCE, WORLDS
from tooluse.execution import control_params
from tooluse.execution.recorder import Recorder
from tooluse.perception import perceive
from tooluse.scene import Scene, load_scene
from tooluse.sim import SimWorld
from tooluse.sim import edits
from tooluse.skills import SKILLS, SkillContext

GOAL = {("screwed", "screw1", "hole1"), ("at", "driver1", "rack1"), ("handempty",)}


class Pause(Exception):
    """Stops a skill after a number of steps (the world is left mid-motion)."""


@pytest.fixture(scope="module")
def scene() -> Scene:
    return load_scene(DEMO_SCENE)


def run(world: SimWorld, actions: list[tuple[str, ...]], recorder: Recorder | None = None,
        pause_after: int | None = None) -> None:
    """The actions' skills on ``world`` as the executor runs them (the controlled frame
    re-measured before each); ``pause_after`` steps: raise Pause there."""
    count = [0]

    def on_step() -> None:
        if recorder is not None:
            recorder.record()
        count[0] += 1
        if pause_after is not None and count[0] == pause_after:
            raise Pause()

    ctx = SkillContext(world, world.scene, control_params(world.scene), on_step=on_step)
    for action in actions:
        if recorder is not None:
            recorder.begin_action(f"({' '.join(action)})")
        world.update_controlled_frame()
        SKILLS[action[0]](ctx, *action[1:])


def body_names(world: SimWorld) -> list[str]:
    scene = world.scene
    return ([s.name for s in scene.screws] + [t.name for t in scene.tools] + [b.name for b in scene.blocks]
            + [f.name for f in scene.fixtures] + ["table", *world.obstacles])


def state(world: SimWorld) -> dict[str, object]:
    """Everything a fork must copy, as plain values."""
    names = body_names(world)
    return {
        "q": world.arm.positions().copy(),
        "poses": {n: world.T_world(n).copy() for n in names},
        "tip": world.arm.T_world_tip(),
        "frame": (world.arm.frame_name, world.arm.T_tip_frame),
        "held": world.held,
        "seated": dict(world.seated_in),
        "couplings": world.snapshot().tool_welds,
        "depths": world.screw_depths([s.name for s in world.scene.screws]),
        "obstacles": sorted(world.obstacles),
        "time": world.time,
        "contacts": sorted((c.body_a, c.body_b) for c in world.collisions_now()),  # the same geometry
    }


def assert_same_state(a: SimWorld, b: SimWorld, tol: float) -> None:
    """Same facts; every pose, the joints, the controlled frame and the depths within ``tol``
    (0.0: bit for bit)."""
    assert perceive(a.snapshot(), a.scene) == perceive(b.snapshot(), b.scene)
    sa, sb = state(a), state(b)
    for key in ("held", "seated", "couplings", "obstacles", "time", "contacts"):
        assert sa[key] == sb[key], key
    assert set(sa["poses"]) == set(sb["poses"])  # type: ignore[arg-type]
    worst = max(float(np.abs(sa["poses"][n] - sb["poses"][n]).max()) for n in sa["poses"])  # type: ignore[index]
    assert worst <= tol
    assert float(np.abs(sa["q"] - sb["q"]).max()) <= tol  # type: ignore[operator]
    assert float(np.abs(sa["tip"] - sb["tip"]).max()) <= tol  # type: ignore[operator]
    assert sa["frame"][0] == sb["frame"][0]  # type: ignore[index]
    assert float(np.abs(sa["frame"][1] - sb["frame"][1]).max()) <= tol  # type: ignore[index]
    assert np.allclose(sa["depths"], sb["depths"], atol=tol, rtol=0.0, equal_nan=True)  # type: ignore[arg-type]


def assert_unchanged(before: dict[str, object], world: SimWorld) -> None:
    after = state(world)
    for key, value in before.items():
        if isinstance(value, np.ndarray):
            assert np.array_equal(value, after[key], equal_nan=True), key  # type: ignore[arg-type]
        elif key == "poses":
            assert all(np.array_equal(T, after["poses"][n]) for n, T in value.items())  # type: ignore[attr-defined,index]
        elif key == "frame":
            assert value[0] == after[key][0] and np.array_equal(value[1], after[key][1])  # type: ignore[index]
        else:
            assert np.array_equal(value, after[key], equal_nan=True) if key == "depths" else value == after[key], key


def assert_same_trajectory(a: Recorder, b: Recorder) -> None:
    A, B = a.arrays(), b.arrays()
    assert A.keys() == B.keys()
    for key in A:
        assert np.array_equal(A[key], B[key], equal_nan=A[key].dtype.kind == "f"), key


def _mid_drive(world: SimWorld) -> list[tuple[str, ...]]:
    run(world, SEQUENCE[:5])
    with pytest.raises(Pause):
        run(world, SEQUENCE[5:6], pause_after=700)
    assert world.snapshot().tool_welds  # the tool is in the head, coupled
    return SEQUENCE[5:]


def _after_faults(world: SimWorld) -> list[tuple[str, ...]]:
    edits.move_block(world, "block1", np.array([0.01, -0.005, 0.0]))
    edits.block_place(world, "spot1")
    edits.displace_object(world, "driver1", np.array([0.004, 0.0, 0.0]))
    run(world, SEQUENCE[:1])
    edits.slip_grasp(world, 0.002)
    run(world, SEQUENCE[1:3])
    edits.move_block(world, "block1", np.array([-0.005, 0.01, 0.0]))  # with the screw seated in it
    return SEQUENCE[3:]


POINTS: dict[str, Callable[[SimWorld], list[tuple[str, ...]]]] = {
    "start": lambda w: SEQUENCE,
    "after pick": lambda w: (run(w, SEQUENCE[:1]), SEQUENCE[1:])[1],
    "after insert and release": lambda w: (run(w, SEQUENCE[:3]), SEQUENCE[3:])[1],
    "tool held": lambda w: (run(w, SEQUENCE[:4]), SEQUENCE[4:])[1],
    "mid-drive, coupled": _mid_drive,
    "after fault edits": _after_faults,
}


@pytest.mark.parametrize("point", sorted(POINTS))
def test_fork_is_the_source_and_runs_the_rest_as_the_source_would(scene: Scene, point: str) -> None:
    source = SimWorld(scene)
    rest = POINTS[point](source)
    fork = source.fork()
    assert fork is not source and not fork.physics
    assert_same_state(source, fork, tol=0.0)  # kinematic: bit for bit
    before = state(source)
    on_fork = Recorder(fork)
    run(fork, rest, on_fork)
    assert GOAL <= perceive(fork.snapshot(), scene)
    assert_unchanged(before, source)  # the fork is independent
    on_source = Recorder(source)
    run(source, rest, on_source)
    assert_same_trajectory(on_fork, on_source)
    assert_same_state(source, fork, tol=0.0)


def test_a_fork_of_a_physics_world_is_in_its_state_and_runs_the_rest(scene: Scene) -> None:
    source = SimWorld(scene, physics=True)
    rest = _mid_drive(source)  # the tool held and coupled to the screw seated on its joint
    assert source.held == "driver1" and source.seated_in == {"screw1": "hole1"}
    fork = source.fork()
    assert not fork.physics
    assert_same_state(source, fork, tol=1e-9)
    before = state(source)
    run(fork, rest)
    assert GOAL <= perceive(fork.snapshot(), scene)
    assert_unchanged(before, source)


def test_a_panda_fork_mid_drive_runs_the_rest_as_its_source() -> None:
    source = SimWorld(load_scene(SCENES["panda"]))
    rest = _mid_drive(source)
    fork = source.fork()
    assert_same_state(source, fork, tol=0.0)
    on_fork, on_source = Recorder(fork), Recorder(source)
    run(fork, rest, on_fork)
    run(source, rest, on_source)
    assert_same_trajectory(on_fork, on_source)
    assert GOAL <= perceive(source.snapshot(), source.scene)


@pytest.mark.parametrize("name", ["post_between", "rack_on_stand", "rack_on_stand_panda", "screwdriver_panda"])
@pytest.mark.parametrize("physics", [False, True])
def test_a_fork_of_every_scene_at_home_is_its_source(name: str, physics: bool) -> None:
    source = SimWorld(load_scene(WORLDS / f"{name}.toml"), physics=physics)
    fork = source.fork()
    assert_same_state(source, fork, tol=0.0)
    q = source.arm.applied_positions()
    assert fork.path_collision([q, q + 0.05]) == source.path_collision([q, q + 0.05])  # dry runs agree


def test_a_fork_of_a_fork_is_the_same_world(scene: Scene) -> None:
    source = SimWorld(scene)
    run(source, SEQUENCE[:2])
    fork = source.fork().fork()
    assert_same_state(source, fork, tol=0.0)
