"""The trajectory recorder: one row per step, holding the world's state of that step."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tests.helpers import DEMO_SCENE
from tooluse.execution.recorder import Recorder
from tooluse.scene import load_scene
from tooluse.sim import SimWorld


@pytest.fixture()
def world() -> SimWorld:
    return SimWorld(load_scene(DEMO_SCENE))


def test_rows_hold_each_steps_state(world: SimWorld) -> None:
    rec = Recorder(world)  # row 0: the start
    dt = world.scene.execution.dt
    qd = np.array([0.1, -0.1, 0.05, 0.1, -0.05, 0.2, -0.3])
    qs, tips, objects = [world.arm.positions().copy()], [world.arm.T_world_tip()], [
        {n: world.T_world(n) for n in ("screw1", "driver1")}
    ]
    for _ in range(5):
        qs.append(world.step(qd, dt).copy())
        rec.record()
        tips.append(world.arm.T_world_tip())
        objects.append({n: world.T_world(n) for n in ("screw1", "driver1")})
    a = rec.arrays()
    assert rec.n_steps == 6 and a["q"].shape == (6, 7)
    np.testing.assert_array_equal(a["q"], np.array(qs))
    np.testing.assert_allclose(a["time"], dt * np.arange(6), atol=1e-15)
    np.testing.assert_array_equal(a["tcp_xyz"], np.array([T[:3, 3] for T in tips]))
    for k, T in enumerate(tips):
        quat = a["tcp_quat_wxyz"][k]
        assert quat[0] >= 0.0
        np.testing.assert_allclose(Rotation.from_quat([*quat[1:], quat[0]]).as_matrix(), T[:3, :3], atol=1e-12)
    assert list(a["object_names"]) == ["screw1", "driver1"]
    for k, poses in enumerate(objects):
        for m, name in enumerate(a["object_names"]):
            np.testing.assert_array_equal(a["object_xyz"][k, m], poses[name][:3, 3])
    assert np.isnan(a["screw_depth"]).all()  # nothing seated yet
    np.testing.assert_array_equal(a["action_index"], -1)


def test_screw_depth_is_recorded_once_seated(world: SimWorld) -> None:
    rec = Recorder(world)
    hole = world.scene.hole("hole1")
    T_hole = world.T_world(hole.block) @ hole.T_block_hole()
    T = np.eye(4)
    T[:3, 3] = T_hole[:3, 3] + 0.002 * T_hole[:3, 2]
    import dartpy as dart

    world.body("screw1").getParentJoint().setTransform(dart.math.Isometry3(T))
    world.seat_screw("screw1", "hole1")
    rec.begin_action("(turn)")
    world.screw_joints["screw1"].setPosition(0, 3 * 2 * math.pi)
    rec.record()
    a = rec.arrays()
    assert math.isnan(a["screw_depth"][0, 0])
    geometric = float((world.T_world("screw1")[:3, 3] - T_hole[:3, 3]) @ T_hole[:3, 2])
    assert a["screw_depth"][1, 0] == pytest.approx(geometric, abs=1e-12)
    assert geometric == pytest.approx(0.002 + 3 * world.scene.screw("screw1").pitch, abs=1e-12)
    assert list(a["action_index"]) == [-1, 0] and list(a["actions"]) == ["(turn)"]


def test_a_row_is_appended_whole_so_an_interrupt_cannot_cut_it(world: SimWorld, monkeypatch) -> None:
    rec = Recorder(world)
    rec.record()

    def interrupted(names):  # type: ignore[no-untyped-def]
        raise KeyboardInterrupt  # as if an interrupt came in the middle of record()

    monkeypatch.setattr(world, "object_poses", interrupted)
    with pytest.raises(KeyboardInterrupt):
        rec.record()
    assert rec.n_steps == 2
    a = rec.arrays()
    assert a["q"].shape == (2, 7) and a["time"].shape == (2,) and rec.last_time == a["time"][-1]
