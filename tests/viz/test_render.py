"""The animation: headless, the expected frame count and size, not blank, the action on each frame."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from tooluse.errors import InputError
from tooluse.sim.viewer.run_data import frame_indices, parse_size
from tooluse.viz.render import RenderOptions, auto_speed, check_video_path, render_run


def _frames(path) -> list[np.ndarray]:  # type: ignore[no-untyped-def]
    im = Image.open(path)
    out = []
    for i in range(im.n_frames):
        im.seek(i)
        out.append(np.asarray(im.convert("RGB"), dtype=float))
    return out


@pytest.fixture(scope="module")
def gif(demo_run, demo_scene, tmp_path_factory):  # type: ignore[no-untyped-def]
    path = tmp_path_factory.mktemp("gif") / "run.gif"
    calls: list[tuple[int, int]] = []
    result = render_run(demo_run, path, scene=demo_scene, options=RenderOptions(fps=5, size=(320, 240)),
                        progress=lambda i, n: calls.append((i, n)))
    return path, result, calls


def test_frame_count_and_size(gif, demo_run) -> None:  # type: ignore[no-untyped-def]
    path, result, calls = gif
    t = demo_run.traj["time"]
    speed = auto_speed(float(t[-1] - t[0]))
    expected = len(frame_indices(t, 5, speed))
    im = Image.open(path)
    assert im.n_frames == expected == result.frames
    assert im.size == (320, 240) == result.size
    assert calls == [(i, expected) for i in range(1, expected + 1)]
    assert result.wall_time_s < 60


def test_frames_are_not_blank_and_change(gif) -> None:  # type: ignore[no-untyped-def]
    frames = _frames(gif[0])
    middle = frames[len(frames) // 2]
    assert middle.std() > 20.0
    assert np.abs(frames[0] - frames[len(frames) // 2]).mean() > 1.0  # the arm moved


def test_each_frame_names_its_action(gif, demo_run) -> None:  # type: ignore[no-untyped-def]
    """The title box (top left) is the same within an action and differs between actions."""
    path, result, _ = gif
    frames = _frames(path)
    idx = frame_indices(demo_run.traj["time"], result.fps, result.speed)
    actions = [demo_run.action_at(int(k))[0] for k in idx]
    title = [f[2:22, 2:150] for f in frames]
    by_action: dict[int, list[int]] = {}
    for i, a in enumerate(actions):
        by_action.setdefault(a, []).append(i)
    drive = demo_run.actions.index("(drive driver1 screw1 hole1)")
    same = by_action[drive]
    assert len(same) >= 2
    assert np.abs(title[same[0]] - title[same[-1]]).max() == 0
    pick = by_action[demo_run.actions.index("(pick screw1 tray1)")][-1]
    assert np.abs(title[pick] - title[same[0]]).mean() > 1.0


def test_frame_indices_subsample_to_the_frame_rate() -> None:
    t = np.arange(0, 2001) * 0.005  # 10 s
    idx = frame_indices(t, fps=10, speed=2.0)  # a frame every 0.2 s of simulated time
    assert len(idx) == 51 and idx[0] == 0 and idx[-1] == 2000
    assert np.allclose(np.diff(t[idx]), 0.2)
    assert len(frame_indices(t[:-3], fps=10, speed=2.0)) == 51  # the last row is always shown
    with pytest.raises(ValueError, match="positive"):
        frame_indices(t, fps=0, speed=1)


def test_auto_speed_fits_long_runs_into_a_few_seconds() -> None:
    assert auto_speed(4.0) == 1.0
    assert auto_speed(53.1) == pytest.approx(53.1 / 8)


def test_video_formats_and_sizes_are_checked(monkeypatch, tmp_path) -> None:  # type: ignore[no-untyped-def]
    assert check_video_path(tmp_path / "a.gif").suffix == ".gif"
    with pytest.raises(InputError, match=r"unknown video format '\.avi'; valid choices: \.gif, \.mp4"):
        check_video_path(tmp_path / "a.avi")
    monkeypatch.setattr("shutil.which", lambda name: None)
    with pytest.raises(InputError, match="needs ffmpeg on PATH"):
        check_video_path(tmp_path / "a.mp4")
    assert parse_size("800x600") == (800, 600)
    with pytest.raises(InputError, match="WIDTHxHEIGHT"):
        parse_size("800")
    with pytest.raises(InputError, match="64..4096"):
        parse_size("10x10")
