"""The replay state (the viewer's frames, without opening a window) and the no-display path."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tooluse.sim.viewer.run_data import RunDirError, load_run
from tooluse.sim.viewer.player import NO_DISPLAY_MESSAGE, Player, display_problem, set_frame


@pytest.fixture(scope="module")
def replay(demo_scene):  # type: ignore[no-untyped-def]
    from tooluse.sim.viewer.display_world import ReplayWorld

    return ReplayWorld(demo_scene)


@pytest.mark.parametrize("where", [0.0, 0.3, 0.6, 1.0])
def test_set_frame_poses_arm_and_objects_as_recorded(replay, demo_run, where) -> None:  # type: ignore[no-untyped-def]
    k = int(where * (demo_run.n_steps - 1))
    set_frame(replay, demo_run, k)
    assert np.allclose(replay.arm_positions(), demo_run.traj["q"][k], atol=1e-12)
    tcp = replay.arm.T_world_tip()[:3, 3]
    assert np.allclose(tcp, demo_run.traj["tcp_xyz"][k], atol=1e-9)
    for j, name in enumerate(demo_run.object_names):
        assert np.allclose(replay.T_world(name)[:3, 3], demo_run.traj["object_xyz"][k, j], atol=1e-12)


def test_shapes_have_world_poses_and_sizes(replay, demo_run) -> None:  # type: ignore[no-untyped-def]
    set_frame(replay, demo_run, 0)
    shapes = replay.shapes()
    kinds = {s.kind for s in shapes}
    assert {"box", "cylinder", "sphere"} <= kinds
    assert {"table", "block1", "screw1", "driver1", "arm"} <= {s.body for s in shapes}
    for s in shapes:
        assert s.T_world_shape.shape == (4, 4) and all(v > 0 for v in s.size)


def test_player_plays_pauses_and_seeks() -> None:
    p = Player(np.arange(0, 1001) * 0.01, speed=2.0)  # 10 s
    p.advance(1.0)
    assert p.t == pytest.approx(2.0) and p.index == 200
    p.key("space")
    p.advance(1.0)
    assert not p.playing and p.t == pytest.approx(2.0)
    p.key("5")
    assert p.index == 500 and p.fraction == pytest.approx(0.5)
    p.key(".")
    assert p.index == 501
    p.key("up")
    assert p.speed == 4.0
    p.key("end")
    p.key("p")  # at the end: play again from the start
    assert p.playing and p.index == 0
    p.advance(100.0)
    assert p.index == 1000 and not p.playing


def test_no_display_is_one_clear_line() -> None:
    assert display_problem({}, "linux") == NO_DISPLAY_MESSAGE
    assert display_problem({"DISPLAY": ":0"}, "linux", x_server_problem=lambda d: None) is None
    assert NO_DISPLAY_MESSAGE.startswith("tooluse: no display (DISPLAY is not set)")


def test_incomplete_run_dirs_name_the_file(tmp_path, demo_run_dir) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(RunDirError, match="run folder not found"):
        load_run(tmp_path / "nope")
    with pytest.raises(RunDirError, match=r"report\.json: file not found"):
        load_run(tmp_path)
    (tmp_path / "report.json").write_text(json.dumps({"scene": "x.toml"}))
    with pytest.raises(RunDirError, match=r"trajectory\.npz: file not found"):
        load_run(tmp_path)
    np.savez(tmp_path / "trajectory.npz", time=np.zeros(3))
    with pytest.raises(RunDirError, match="incomplete: missing arrays action_index"):
        load_run(tmp_path)
    run = load_run(demo_run_dir)
    assert run.scene_path().is_file()
    bad = type(run)(run.run_dir, {"scene": "no/such/scene.toml"}, run.traj)
    with pytest.raises(RunDirError, match="pass --scene WORLD"):
        bad.scene_path()


def test_x_server_reachability_is_a_real_connection() -> None:
    import socket

    from tooluse.sim.viewer.player import x_server_unreachable

    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as server:
        for n in range(50, 90):  # a free port 6000 + n plays the X server of DISPLAY=127.0.0.1:n
            try:
                server.bind(("127.0.0.1", 6000 + n))
                break
            except OSError:
                continue
        server.listen(1)
        assert x_server_unreachable(f"127.0.0.1:{n}.0") is None
    assert x_server_unreachable(f"127.0.0.1:{n}") is not None  # closed again: refused
    assert x_server_unreachable("no-colon") == "not of the form [host]:N"
    assert display_problem({"DISPLAY": f"127.0.0.1:{n}"}, "linux").startswith(
        "tooluse: no display (cannot connect to the X server")
