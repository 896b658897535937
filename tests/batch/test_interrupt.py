"""`tooluse batch` from the shell: Ctrl-C keeps every finished row; --resume completes, counting none twice."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.batch.helpers import ROOT, write_spec

pytest.importorskip("ray")

RUNS = 8


def _rows(out: Path) -> list[dict]:
    path = out / "results.jsonl"
    if not path.exists():
        return []
    return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line.endswith("}")]


def _clean_stderr(text: str) -> list[str]:
    """Lines that are neither our progress nor our one-line messages (Ray's log lines would be here)."""
    return [ln for ln in text.splitlines() if ln.strip() and not ln.startswith(("batch: ", "tooluse: "))]


def _interrupted(cmd: list[str], out: Path, sig: int) -> str:
    """Start the batch on one worker, send ``sig`` once two rows are stored; its stderr."""
    proc = subprocess.Popen([*cmd, "--workers", "1"], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    deadline = time.monotonic() + 300
    while len(_rows(out)) < 2 and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.1)
    assert proc.poll() is None, "the batch ended before it could be interrupted"
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 128 + sig, err  # 130 for SIGINT, 143 for SIGTERM
    assert "--resume" in err and "Traceback" not in err and _clean_stderr(err) == []
    return err


def test_sigterm_is_an_interrupt_too_not_rays_stack_dump(tmp_path: Path) -> None:
    spec, out = write_spec(tmp_path), tmp_path / "out"
    _interrupted([sys.executable, "-m", "tooluse", "batch", str(spec), "--out", str(out), "--runs", str(RUNS)],
                 out, signal.SIGTERM)
    assert 2 <= len(_rows(out)) < RUNS


def test_sigint_then_resume_completes_the_batch_and_counts_no_sample_twice(tmp_path: Path) -> None:
    spec, out = write_spec(tmp_path), tmp_path / "out"
    cmd = [sys.executable, "-m", "tooluse", "batch", str(spec), "--out", str(out), "--runs", str(RUNS), "--seed", "3"]
    _interrupted(cmd, out, signal.SIGINT)
    before = (out / "results.jsonl").read_text(encoding="utf-8").splitlines()
    assert 2 <= len(before) < RUNS

    wrong_seed = subprocess.run([*cmd[:-1], "4", "--resume", "--serial"], cwd=ROOT, capture_output=True, text=True,
                                timeout=300)
    assert wrong_seed.returncode == 2 and "seed" in wrong_seed.stderr and len(wrong_seed.stderr.splitlines()) == 1

    done = subprocess.run([*cmd, "--resume", "--workers", "2", "--json"], cwd=ROOT, capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr and _clean_stderr(done.stderr) == []
    after = (out / "results.jsonl").read_text(encoding="utf-8").splitlines()
    assert after[: len(before)] == before  # the rows of the interrupted run are kept as they were
    indices = [json.loads(line)["index"] for line in after]
    assert sorted(indices) == list(range(RUNS))  # every sample once
    summary = json.loads(done.stdout)
    assert summary["overall"]["runs"] == RUNS


def test_what_ray_prints_on_descriptor_2_while_it_starts_goes_to_the_log(capfd, caplog) -> None:
    """Ray's core writes its own lines straight to file descriptor 2 during ``ray.init`` (on
    a machine's first run: "Generated new authentication token"); they are logged instead."""
    import logging
    import os

    from tooluse.batch.ray_pool import stderr_to_log

    with caplog.at_level(logging.DEBUG, logger="tooluse.batch.ray_pool"):
        with stderr_to_log():
            os.write(2, b"[I 1 1] authentication_token_loader.cc:421: Generated new token\n")
        os.write(2, b"after\n")
    err = capfd.readouterr().err
    assert "Generated new token" not in err and "after" in err
    assert any("Generated new token" in r.getMessage() for r in caplog.records)
