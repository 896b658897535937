"""Output paths of every command: checked before the work, one line on failure, nothing stale or mixed.

The CLI cases run `tooluse` as a subprocess; a full disk is a real write error, made with
RLIMIT_FSIZE (writes past the limit fail with EFBIG, the same path as ENOSPC).
"""

from __future__ import annotations

import fcntl
import json
import os
import resource
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from tests.helpers import DEMO_DOMAIN, DEMO_SCENE
from tests.test_cli import assert_one_line_error, tooluse
from tooluse.errors import InputError, OutputError
from tooluse.execution.outputs import RunFolder
from tooluse.files import check_output_dir, check_output_file, write_text

SHORT = ("--goal", "(holding screw1)")  # one pick: a whole run takes a few seconds


def run(out: Path, *extra: str) -> subprocess.CompletedProcess[str]:
    return tooluse("run", DEMO_SCENE, *SHORT, "--out", out, *extra)


def test_out_naming_a_regular_file_is_exit_2_before_the_run(tmp_path: Path) -> None:
    f = tmp_path / "file"
    f.write_text("mine\n")
    proc = run(f)
    assert_one_line_error(proc, 2, f"--out: {f}", "not a folder")
    assert "[1/" not in proc.stderr  # nothing ran
    assert f.read_text() == "mine\n"


def test_out_creates_only_its_last_folder(tmp_path: Path) -> None:
    proc = run(tmp_path / "a" / "b")
    assert_one_line_error(proc, 2, "--out", f"folder '{tmp_path / 'a'}' does not exist")
    assert list(tmp_path.iterdir()) == []


def in_private_tmpfs(mount: Path, options: str, *tooluse_args: object) -> subprocess.CompletedProcess[str]:
    """`tooluse ...` with a fresh tmpfs at ``mount`` (``ro``, or ``size=...``) in a private mount
    namespace of its own (``unshare``: nothing outside the test process sees the mount)."""
    if shutil.which("unshare") is None or subprocess.run(
            ["unshare", "-rm", "true"], capture_output=True).returncode != 0:
        pytest.skip("needs `unshare -rm` (user and mount namespaces) for a real tmpfs")
    mount.mkdir()
    script = f'mount -t tmpfs -o {options} tmpfs "$1" && shift && exec "$@"'
    return subprocess.run(["unshare", "-rm", "sh", "-c", script, "sh", str(mount), sys.executable, "-m",
                           "tooluse", *map(str, tooluse_args)], capture_output=True, text=True, timeout=300)


def test_out_on_a_read_only_file_system_is_exit_2_before_the_run(tmp_path: Path) -> None:
    mnt = tmp_path / "ro"
    proc = in_private_tmpfs(mnt, "ro", "run", DEMO_SCENE, *SHORT, "--out", mnt / "run")
    assert_one_line_error(proc, 2, f"--out: {mnt / 'run'}", "not writable")
    assert "[1/" not in proc.stderr  # refused before the run, not after it


def test_a_really_full_disk_fails_the_run_in_one_line(tmp_path: Path) -> None:
    mnt = tmp_path / "small"
    proc = in_private_tmpfs(mnt, "size=48k", "run", DEMO_SCENE, *SHORT, "--out", mnt / "run")
    assert_one_line_error(proc, 1, "cannot write: No space left on device")
    assert "success: True" not in proc.stdout


def test_a_folder_with_an_earlier_run_is_refused_then_replaced_with_overwrite(tmp_path: Path) -> None:
    out = tmp_path / "run"
    assert run(out).returncode == 0
    (out / "run.gif").write_bytes(b"an earlier run's video")  # as `tooluse render` leaves it
    (out / "notes.txt").write_text("the user's own file\n")
    before = (out / "report.json").read_bytes()
    proc = run(out)
    assert_one_line_error(proc, 2, f"--out: {out}", "earlier run", "report.json", "run.gif", "--overwrite")
    assert (out / "report.json").read_bytes() == before  # nothing touched
    # the new run fails early (no plan): with --overwrite, nothing of the earlier run is left beside its report
    proc = tooluse("run", DEMO_SCENE, "--goal", "(and (holding screw1) (handempty))", "--out", out, "--overwrite")
    assert proc.returncode == 3, proc.stderr
    assert sorted(p.name for p in out.iterdir()) == ["notes.txt", "report.json"]
    assert json.loads((out / "report.json").read_text())["exit_code"] == 3


def test_a_locked_run_folder_is_refused(tmp_path: Path) -> None:
    out = tmp_path / "run"
    out.mkdir()
    fd = os.open(out, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)  # as a running `tooluse run` holds it
        assert_one_line_error(run(out), 2, f"--out: {out}", "another tooluse run")
    finally:
        os.close(fd)
    assert list(out.iterdir()) == []


def test_two_runs_into_one_folder_never_mix(tmp_path: Path) -> None:
    out = tmp_path / "run"
    cmd = [sys.executable, "-m", "tooluse", "run", str(DEMO_SCENE), *SHORT, "--out", str(out)]
    procs = [subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for _ in range(2)]
    results = [(p.wait(timeout=300), p.stderr.read()) for p in procs]  # type: ignore[union-attr]
    assert sorted(code for code, _ in results) == [0, 2], results
    refused = next(err for code, err in results if code == 2)
    assert "another tooluse run" in refused or "earlier run" in refused
    report = json.loads((out / "report.json").read_text())
    assert sorted(p.name for p in out.iterdir()) == sorted(report["files"])


def test_default_folders_are_unique(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr("tooluse.execution.outputs.default_run_dir", lambda: Path("runs/20260101-000000"))
    folders = [RunFolder(None) for _ in range(3)]
    for f in folders:
        f.check()
        f.open()
        (f.path / "report.json").write_text("{}")  # a finished run: the next one goes beside it
        f.close()
    assert [f.path.as_posix() for f in folders] == [
        "runs/20260101-000000", "runs/20260101-000000-2", "runs/20260101-000000-3"]


def _file_limit(size: int):  # type: ignore[no-untyped-def]
    def limit() -> None:
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the limit then fails with EFBIG
        resource.setrlimit(resource.RLIMIT_FSIZE, (size, size))

    return limit


def test_a_full_disk_fails_the_run_and_no_report_claims_success(tmp_path: Path) -> None:
    out = tmp_path / "run"
    cmd = [sys.executable, "-m", "tooluse", "run", str(DEMO_SCENE), *SHORT, "--out", str(out)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300, preexec_fn=_file_limit(64_000))
    assert_one_line_error(proc, 1, f"{out / 'trajectory.npz'}: cannot write: File too large")
    report = json.loads((out / "report.json").read_text())
    assert report["success"] is False and report["exit_code"] == 1 and report["error_type"] == "OutputError"
    assert sorted(p.name for p in out.iterdir()) == ["report.json"]  # no partial or temporary files
    # too small even for the report: exit 1, one line, and no report at all
    out2 = tmp_path / "run2"
    proc = subprocess.run([*cmd[:-1], str(out2)], capture_output=True, text=True, timeout=300,
                          preexec_fn=_file_limit(1000))
    assert_one_line_error(proc, 1, f"{out2 / 'report.json'}: cannot write: File too large")
    assert list(out2.iterdir()) == []


def test_plan_output_files_are_checked_before_planning(tmp_path: Path) -> None:
    missing = tmp_path / "no" / "such"
    assert_one_line_error(tooluse("plan", DEMO_SCENE, "-o", missing / "x.plan"), 2, "-o", "does not exist")
    assert_one_line_error(tooluse("plan", DEMO_SCENE, "--problem-out", tmp_path), 2, "--problem-out", "is a folder")
    assert_one_line_error(tooluse("plan", DEMO_SCENE, "--graph", missing / "x.svg"), 2, "--graph", "does not exist")
    assert not (tmp_path / "no").exists()  # never created


def test_plan_with_output_writes_the_file_and_not_stdout(tmp_path: Path) -> None:
    plan = tmp_path / "x.plan"
    proc = tooluse("plan", DEMO_SCENE, "-o", plan)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == ""
    assert plan.read_text().startswith("(pick screw1 tray1)")


def test_render_out_in_a_missing_folder_is_exit_2(tmp_path: Path) -> None:
    out = tmp_path / "no" / "x.gif"
    assert_one_line_error(tooluse("render", tmp_path, "--out", out), 2, "--out", "does not exist")
    assert not (tmp_path / "no").exists()


def test_path_checks_and_text_writes(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="is a folder"):
        check_output_file(tmp_path, "-o")
    with pytest.raises(InputError, match="exists and is not a folder"):
        check_output_dir(DEMO_DOMAIN, "--out")
    assert check_output_dir(tmp_path / "a" / "b", parents=True) == tmp_path / "a" / "b"
    write_text(tmp_path / "t.txt", "one\n")
    write_text(tmp_path / "t.txt", "two\n")
    assert [p.name for p in tmp_path.iterdir()] == ["t.txt"] and (tmp_path / "t.txt").read_text() == "two\n"
    with pytest.raises(OutputError, match="cannot write"):
        write_text(Path("/proc/self/no-such-dir/x"), "x")


def test_runs_without_out_get_a_folder_each(tmp_path: Path) -> None:
    cmd = [sys.executable, "-m", "tooluse", "run", str(DEMO_SCENE), "--goal", "(and (holding screw1) (handempty))"]
    procs = [subprocess.Popen(cmd, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE) for _ in range(2)]
    assert [p.wait(timeout=300) for p in procs] == [3, 3]  # no plan: each still gets its report
    folders = sorted((tmp_path / "runs").iterdir())
    assert len(folders) == 2
    for f in folders:
        assert [p.name for p in f.iterdir()] == ["report.json"]
        assert json.loads((f / "report.json").read_text())["exit_code"] == 3
