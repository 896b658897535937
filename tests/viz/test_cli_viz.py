"""render, plan --graph, run --video and view as users run them: subprocesses, one exit code each."""

from __future__ import annotations

import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

from PIL import Image

from tests.helpers import DEMO_SCENE
from tests.test_cli import assert_one_line_error


def tooluse(*args: object, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    base = {**os.environ, "MPLBACKEND": "Agg"}
    return subprocess.run([sys.executable, "-m", "tooluse", *map(str, args)], capture_output=True, text=True,
                          timeout=300, env={**base, **(env or {})})


def test_render_writes_the_gif_with_progress(demo_run_dir: Path, tmp_path: Path) -> None:
    out = tmp_path / "anim.gif"
    graph = tmp_path / "run.svg"
    proc = tooluse("render", demo_run_dir, "--out", out, "--fps", "4", "--size", "256x192", "--graph", graph)
    assert proc.returncode == 0, proc.stderr
    assert "render: frame" in proc.stderr and f"video: {out}" in proc.stderr
    im = Image.open(out)
    assert im.size == (256, 192) and im.n_frames > 10
    ET.parse(graph)


def test_render_errors_name_the_file(demo_run_dir: Path, tmp_path: Path) -> None:
    assert_one_line_error(tooluse("render", tmp_path / "missing"), 2, "missing", "run folder not found")
    assert_one_line_error(tooluse("render", tmp_path), 2, "report.json", "file not found")
    assert_one_line_error(tooluse("render", demo_run_dir, "--out", tmp_path / "x.avi"), 2,
                          "x.avi", "valid choices: .gif, .mp4")
    assert_one_line_error(tooluse("render", demo_run_dir, "--size", "big"), 2, "--size", "WIDTHxHEIGHT")
    assert_one_line_error(tooluse("render", demo_run_dir, "--fps", "0"), 2, "--fps")


def test_plan_graph_svg_keeps_the_plan_on_stdout(tmp_path: Path) -> None:
    graph = tmp_path / "plan.svg"
    proc = tooluse("plan", DEMO_SCENE, "--graph", graph)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.splitlines()[0] == "(pick screw1 tray1)"
    text = " ".join("".join(e.itertext()) for e in ET.parse(graph).getroot().iter() if e.tag.endswith("text"))
    assert "(holding screw1)" in text and "drive" in text


def test_plan_graph_bad_suffix_lists_the_valid_ones(tmp_path: Path) -> None:
    assert_one_line_error(tooluse("plan", DEMO_SCENE, "--graph", tmp_path / "plan.pdf"), 2,
                          "plan.pdf", "valid choices: .png, .svg")


def test_view_without_a_display_says_so_in_one_line(demo_run_dir: Path) -> None:
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    proc = subprocess.run([sys.executable, "-m", "tooluse", "view", str(demo_run_dir)], capture_output=True,
                          text=True, timeout=120, env=env)
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == [
        "tooluse: no display (DISPLAY is not set): view needs a desktop; use `tooluse render RUN_DIR` for a GIF"]


def test_run_video_writes_run_gif(tmp_path: Path) -> None:
    out = tmp_path / "run"
    proc = tooluse("run", DEMO_SCENE, "--out", out, "--goal", "(and (aligned screw1 hole1) (handempty))",
                   "--video", "--fps", "5", "--size", "320x240")
    assert proc.returncode == 0, proc.stderr
    im = Image.open(out / "run.gif")
    assert im.size == (320, 240) and im.n_frames > 5
    assert "render: frame" in proc.stderr


def test_run_video_mp4_without_ffmpeg_fails_before_running(tmp_path: Path) -> None:
    proc = tooluse("run", DEMO_SCENE, "--out", tmp_path / "run", "--video", "--video-format", "mp4",
                   env={"PATH": str(Path(sys.executable).parent)})
    assert_one_line_error(proc, 2, "run.mp4", "ffmpeg")
    assert not (tmp_path / "run" / "report.json").exists()
