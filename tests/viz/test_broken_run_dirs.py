"""`render` and `view` on broken or hostile run folders: exit 2 and one line naming the file and key."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

from tests.test_cli import assert_one_line_error, tooluse


def copy_run(src: Path, dst: Path, **arrays: np.ndarray) -> Path:
    """A copy of a run folder with some trajectory arrays replaced."""
    shutil.copytree(src, dst)
    if arrays:
        with np.load(dst / "trajectory.npz") as npz:
            traj = {k: npz[k] for k in npz.files}
        traj.update(arrays)
        np.savez_compressed(dst / "trajectory.npz", **traj)
    return dst


def test_scene_that_is_not_a_file_name(tmp_path: Path, demo_run_dir: Path) -> None:
    d = copy_run(demo_run_dir, tmp_path / "r")
    report = json.loads((d / "report.json").read_text())
    report["scene"] = 123
    (d / "report.json").write_text(json.dumps(report))
    assert_one_line_error(tooluse("render", d), 2, f"{d / 'report.json'}: scene: expected a file name", "123")


def test_corrupt_deflate_stream(tmp_path: Path, demo_run_dir: Path) -> None:
    d = copy_run(demo_run_dir, tmp_path / "r")
    data = bytearray((d / "trajectory.npz").read_bytes())
    with zipfile.ZipFile(d / "trajectory.npz") as z:
        info = z.getinfo("q.npy")
    start = info.header_offset + 30 + len(info.filename) + len(info.extra)
    data[start + 200:start + 260] = bytes(range(60))  # garbage inside the compressed q array
    (d / "trajectory.npz").write_bytes(bytes(data))
    assert_one_line_error(tooluse("render", d), 2, f"{d / 'trajectory.npz'}: cannot read")


@pytest.mark.parametrize("arrays, needle", [
    ({"time": np.array(1.0)}, "'time': expected a 1-D array"),
    ({"time": np.array([0.0, np.nan])}, "'time': expected finite"),
    ({"object_names": np.array(["screw1"])}, "'object_xyz' has shape"),
    ({"action_index": np.zeros(3, dtype=float)}, "'action_index' has shape"),
])
def test_malformed_arrays(tmp_path: Path, demo_run_dir: Path, arrays: dict, needle: str) -> None:  # type: ignore[type-arg]
    d = copy_run(demo_run_dir, tmp_path / "r", **arrays)
    assert_one_line_error(tooluse("render", d), 2, f"{d / 'trajectory.npz'}:", needle)


def test_arrays_that_do_not_fit_the_scene(tmp_path: Path, demo_run_dir: Path) -> None:
    with np.load(demo_run_dir / "trajectory.npz") as npz:
        q, names = npz["q"], npz["object_names"]
    d = copy_run(demo_run_dir, tmp_path / "joints", q=q[:, :6])
    assert_one_line_error(tooluse("render", d), 2, "'q' has 6 joint columns", "has 7 joints", "--scene")
    ghost = names.copy()
    ghost[0] = "ghost"
    d = copy_run(demo_run_dir, tmp_path / "names", object_names=ghost)
    assert_one_line_error(tooluse("render", d), 2, "object_names: ghost not in", "valid choices")


def test_a_header_claiming_huge_arrays_is_refused_before_reading(tmp_path: Path, demo_run_dir: Path) -> None:
    d = copy_run(demo_run_dir, tmp_path / "r")
    header = np.lib.format  # a valid .npy header for 10**13 float64 values, followed by no data
    with zipfile.ZipFile(d / "trajectory.npz", "a") as z, z.open("huge.npy", "w") as f:
        header.write_array_header_1_0(f, {"descr": "<f8", "fortran_order": False, "shape": (10**13,)})
    proc = tooluse("render", d)
    assert_one_line_error(proc, 2, "'huge.npy' declares", "more than 2048 MiB")


def test_render_speed_that_would_need_too_many_frames(tmp_path: Path, demo_run_dir: Path) -> None:
    proc = tooluse("render", demo_run_dir, "--out", tmp_path / "x.gif", "--speed", "1e-9")
    assert_one_line_error(proc, 2, "--speed 1e-09", "frames, more than 6000")
    assert list(tmp_path.iterdir()) == []


def test_view_with_a_dead_display_is_one_line(demo_run_dir: Path) -> None:
    env = {**os.environ, "DISPLAY": ":87"}  # no X server here
    proc = subprocess.run([sys.executable, "-m", "tooluse", "view", str(demo_run_dir)], capture_output=True,
                          text=True, timeout=120, env=env)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("tooluse: no display (cannot connect to the X server"), lines
    assert "DISPLAY=':87'" in lines[0]
