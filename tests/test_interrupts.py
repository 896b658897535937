"""Signals at every stage of `tooluse run`, from start-up to the last write: real subprocesses.

The contract (docs/outputs-and-interrupts.md): before the run folder is made, an interrupt
leaves nothing and exits 128 + the signal; once it is made, the folder always gets a
report.json, written last, whose ``exit_code`` is the process's. A signal during the final
save waits for it and does not change the outcome. ``tests/interrupt_at.py`` sends the
signal at a named function, so each point is hit exactly, not by timing.
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.helpers import DEMO_SCENE, ROOT

DRIVER = ROOT / "tests" / "interrupt_at.py"
SHORT_GOAL = "(holding screw1)"  # one pick: a whole run takes a few seconds
ALL_FILES = ["trajectory.npz", "summary.png", "report.json"]
REC = "tooluse.execution.recorder:Recorder"


def run_interrupted(out: Path, *points: str, goal: str = SHORT_GOAL) -> subprocess.CompletedProcess[str]:
    args = ["run", str(DEMO_SCENE), "--goal", goal, "--out", str(out)]
    return subprocess.run([sys.executable, str(DRIVER), *points, "--", *args],
                          capture_output=True, text=True, timeout=300)


def check_outcome(proc: subprocess.CompletedProcess[str], out: Path) -> dict | None:  # type: ignore[type-arg]
    """The invariants of every outcome; returns the report (None when no folder was made)."""
    assert "Traceback" not in proc.stderr, proc.stderr
    assert "Warning" not in proc.stderr, proc.stderr
    if not out.exists():
        return None
    report = json.loads((out / "report.json").read_text())
    assert report["exit_code"] == proc.returncode, proc.stderr
    assert report["success"] == (proc.returncode == 0)
    assert sorted(p.name for p in out.iterdir()) == sorted(report["files"])  # no stale or temporary files
    assert report["files"][-1] == "report.json"
    newest = max(out.iterdir(), key=lambda p: p.stat().st_mtime_ns)
    assert newest.stat().st_mtime_ns == (out / "report.json").stat().st_mtime_ns  # written last
    return report


@pytest.mark.parametrize("point, code", [
    ("tooluse.cli:build_parser=TERM", 143),                # while the parser imports the planner
    ("argparse:ArgumentParser.parse_args=INT", 130),        # argument parsing
    ("import:dartpy=TERM", 143),                           # the lazy import of DART
    ("tooluse.scene:load_scene=HUP", 129),                 # loading the scene
])
def test_before_the_run_folder_nothing_is_left(tmp_path: Path, point: str, code: int) -> None:
    out = tmp_path / "run"
    proc = run_interrupted(out, point)
    assert proc.returncode == code, proc.stderr
    assert check_outcome(proc, out) is None
    assert list(tmp_path.iterdir()) == []
    name = signal.Signals(code - 128).name
    assert proc.stderr.strip().splitlines()[-1] == f"tooluse: interrupted by {name}"


@pytest.mark.parametrize("point, code, files", [
    # made and locked, nothing run yet: a report saying so
    ("tooluse.execution.outputs:RunFolder.lock=TERM", 143, ["report.json"]),
    # planning: no trajectory exists yet
    ("tooluse.planning:solve_problem=INT", 130, ["report.json"]),
    # in the middle of the pick (its 40th control step)
    (f"{REC}.record#40=HUP", 129, ALL_FILES),
])
def test_an_interrupted_run_has_a_report_that_says_so(tmp_path: Path, point: str, code: int, files: list[str]) -> None:
    out = tmp_path / "run"
    proc = run_interrupted(out, point)
    assert proc.returncode == code, proc.stderr
    report = check_outcome(proc, out)
    assert report is not None and report["files"] == files
    assert report["error"] == f"interrupted by {signal.Signals(code - 128).name}"
    assert report["error_type"] == "Interrupted"
    assert f"tooluse: report written to {out / 'report.json'}" in proc.stderr


@pytest.mark.parametrize("point", [
    "tooluse.execution.executor:collect_end_of_run=INT",  # the run has ended: its state is read
    f"{REC}.save=TERM",                                  # writing trajectory.npz
    "tooluse.execution.plot:plot_summary=INT",           # drawing summary.png
    "tooluse.execution.report:RunReport.write=TERM",     # writing report.json
    "tooluse.execution.outputs:RunFolder.close=INT",     # after the report, releasing the folder
    "tooluse.cli:flush_stream=TERM",                     # flushing stdout, the last thing main does
    "atexit=TERM",                                       # while Python shuts down
])
def test_a_signal_during_the_final_save_waits_and_changes_nothing(tmp_path: Path, point: str) -> None:
    out = tmp_path / "run"
    proc = run_interrupted(out, point)
    assert proc.returncode == 0, proc.stderr
    report = check_outcome(proc, out)
    assert report is not None and report["success"] is True and report["files"] == ALL_FILES


def test_second_and_third_interrupts_cannot_stop_the_save(tmp_path: Path) -> None:
    out = tmp_path / "run"
    proc = run_interrupted(out, f"{REC}.record#40=INT", f"{REC}.save=INT", "tooluse.execution.report:RunReport.write=TERM")
    assert proc.returncode == 130, proc.stderr
    report = check_outcome(proc, out)
    assert report is not None and report["files"] == ALL_FILES
    assert report["error"] == "interrupted by SIGINT"
    assert len(report["steps"]) == 1 and report["steps"][0]["ok"] is False


def test_signals_from_outside_at_any_moment(tmp_path: Path) -> None:
    """SIGTERM from another process at spread-out moments of a real run: every outcome keeps the
    contract (no traceback; no folder, or a report agreeing with the exit code)."""
    outcomes = set()
    for k, delay in enumerate((0.05, 0.4, 1.0, 2.0, 3.5, 5.0)):
        out = tmp_path / f"run{k}"
        proc = subprocess.Popen([sys.executable, "-m", "tooluse", "run", str(DEMO_SCENE), "--goal", SHORT_GOAL,
                                 "--out", str(out)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        time.sleep(delay)
        proc.send_signal(signal.SIGTERM)
        stdout, stderr = proc.communicate(timeout=300)
        done = subprocess.CompletedProcess(proc.args, proc.returncode, stdout, stderr)
        if proc.returncode == -signal.SIGTERM:  # before Python had started tooluse: the default action
            assert stderr == "" and not out.exists()
            outcomes.add("killed before start")
            continue
        assert proc.returncode in (0, 143), stderr
        report = check_outcome(done, out)
        outcomes.add("no folder" if report is None else f"report {report['exit_code']}")
    assert len(outcomes) >= 2, outcomes  # the moments spread over more than one stage


def test_an_interrupt_during_the_video_ends_only_the_video(tmp_path: Path) -> None:
    """--video renders before the report; Ctrl-C there drops the video, not the run's outcome."""
    out = tmp_path / "run"
    args = ["run", str(DEMO_SCENE), "--goal", SHORT_GOAL, "--out", str(out), "--video", "--fps", "4", "--size", "160x120"]
    proc = subprocess.run([sys.executable, str(DRIVER), "PIL.Image:frombuffer#3=INT", "--", *args],
                          capture_output=True, text=True, timeout=300)  # the GIF writer's 3rd frame
    assert proc.returncode == 0, proc.stderr
    report = check_outcome(proc, out)
    assert report is not None and report["files"] == ALL_FILES  # no run.gif, whole or partial
    assert report["notes"] == ["the video not written: interrupted"]
    assert "tooluse: note: the video not written: interrupted" in proc.stderr
