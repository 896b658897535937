"""A real local Ray: the same rows as a serial run, and a worker killed mid-task is retried once."""

from __future__ import annotations

import json
import logging
import os
import signal
from pathlib import Path

import pytest

from tests.batch.helpers import without_timings, write_spec
from tooluse.batch.runner import BatchOptions, run_batch
from tooluse.batch.spec import load_spec

ray = pytest.importorskip("ray")  # a dependency of the test extra: `make test` installs it


@pytest.fixture(scope="module")
def local_ray():  # type: ignore[no-untyped-def]
    """One 2-CPU local Ray for the module (run_batch joins a running Ray and leaves it running)."""
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, logging_level=logging.ERROR)
    yield
    ray.shutdown()


@pytest.fixture(scope="module")
def serial(tmp_path_factory: pytest.TempPathFactory):  # type: ignore[no-untyped-def]
    folder = tmp_path_factory.mktemp("serial")
    spec = load_spec(write_spec(folder))
    result = run_batch(spec, 7, folder / "out", options=BatchOptions(serial=True))
    return spec, result


def _stored(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "results.jsonl").read_text(encoding="utf-8").splitlines()]


def test_two_workers_give_the_same_rows_as_a_serial_run(local_ray, serial, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    spec, serial_result = serial
    result = run_batch(spec, 7, tmp_path / "out", options=BatchOptions(workers=2, keep_reports=True))
    assert result.ran == 6 and len(result.rows) == 6
    assert without_timings(result.rows) == without_timings(serial_result.rows)
    assert len({r["fault"]["kind"] for r in result.rows}) > 1  # the rows differ: a real comparison
    # the store holds each sample once, and the summary was computed from it
    assert sorted(r["index"] for r in _stored(tmp_path / "out")) == list(range(6))
    summary = json.loads((tmp_path / "out" / "summary.json").read_text(encoding="utf-8"))
    assert summary["overall"]["runs"] == 6
    assert summary["overall"]["successes"] == sum(r["success"] for r in serial_result.rows)
    assert (tmp_path / "out" / "summary.png").stat().st_size > 0
    assert (tmp_path / "out" / "results.parquet").stat().st_size > 0
    # --keep-reports: the workers return the reports, the driver writes them
    for row in result.rows:
        report = json.loads((tmp_path / "out" / "reports" / f"{row['index']}.json").read_text(encoding="utf-8"))
        assert report["success"] == row["success"] and len(report["replans"]) == row["replans"]


def test_a_worker_killed_mid_task_is_retried_and_its_row_appears_once(local_ray, serial, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    spec, serial_result = serial
    attempts = tmp_path / "attempts"
    attempts.mkdir()
    victim = 2

    def dying_task(sample, keep_report):  # type: ignore[no-untyped-def]
        """Sample `victim` kills its own worker process (SIGKILL) on its first attempt."""
        from tooluse.batch.task import run_sample

        log = attempts / f"{sample.index}.txt"
        with open(log, "a", encoding="utf-8") as f:
            f.write(f"{os.getpid()}\n")
        if sample.index == victim and len(log.read_text(encoding="utf-8").split()) == 1:
            os.kill(os.getpid(), signal.SIGKILL)
        return run_sample(sample, keep_report)

    result = run_batch(spec, 7, tmp_path / "out", options=BatchOptions(workers=2, max_retries=2), task=dying_task)
    pids = (attempts / f"{victim}.txt").read_text(encoding="utf-8").split()
    assert len(pids) == 2 and pids[0] != pids[1]  # killed once, retried once, in a new worker
    assert all(len((attempts / f"{i}.txt").read_text().split()) == 1 for i in range(6) if i != victim)
    stored = _stored(tmp_path / "out")
    assert sorted(r["index"] for r in stored) == list(range(6))  # exactly one row per sample
    assert result.lost == 0
    assert without_timings(stored) == without_timings(serial_result.rows)


def test_a_task_that_dies_every_time_is_one_lost_row(local_ray, serial, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    spec, _ = serial

    def always_dies(sample, keep_report):  # type: ignore[no-untyped-def]
        from tooluse.batch.task import run_sample

        if sample.index == 0:
            os.kill(os.getpid(), signal.SIGKILL)
        return run_sample(sample, keep_report)

    result = run_batch(spec, 7, tmp_path / "out", runs=2, options=BatchOptions(max_retries=1), task=always_dies)
    lost = [r for r in result.rows if r["index"] == 0]
    assert result.lost == 1 and len(lost) == 1 and lost[0]["success"] is False
    assert lost[0]["error_type"] == "WorkerCrashedError"
