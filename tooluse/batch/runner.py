"""A batch from spec to summary: draw the samples, run what is not done yet, store, summarize.

The driver (this process) draws every sample first (from the seed and the index
alone), skips those already in ``DIR`` on ``--resume``, runs the rest on Ray
(:mod:`tooluse.batch.ray_pool`) or, with ``serial``, one after the other here, and
is the only writer of ``DIR``: each row is appended as soon as its sample
finishes (:mod:`tooluse.batch.store`). The summary is computed from the stored rows.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tooluse.batch.ray_pool import TaskFn, check_address, run_on_ray
from tooluse.batch.sampling import Sample, draw_samples
from tooluse.batch.spec import BatchSpec
from tooluse.batch.store import ResultsStore
from tooluse.batch.summary import summarize
from tooluse.batch.task import run_sample
from tooluse.errors import InputError
from tooluse.machine_info import machine, package_versions

__all__ = ["BatchOptions", "BatchResult", "Progress", "run_batch"]

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class BatchOptions:
    workers: int | None = None  # local Ray CPUs; None: all
    address: str | None = None  # a running cluster: "auto", "HOST:PORT", "ray://HOST:PORT"
    serial: bool = False  # no Ray: one sample after the other in this process
    resume: bool = False
    keep_reports: bool = False
    max_retries: int = 3  # resubmissions of a task whose worker died


@dataclass(frozen=True)
class Progress:
    total: int
    done: int  # finished, this run and before it
    failed: int  # of done, the unsuccessful ones
    running: int
    eta_s: float | None  # from this run's pace; None before the first result


@dataclass(frozen=True)
class BatchResult:
    out: Path
    rows: list[dict[str, Any]]
    summary: dict[str, Any]
    ran: int  # samples run by this call
    skipped: int  # samples already in DIR (--resume)
    lost: int  # samples whose worker died on every attempt
    wall_time_s: float


class _Tracker:
    def __init__(self, total: int, done: dict[int, dict[str, Any]], report: Callable[[Progress], None] | None):
        self.total, self.report = total, report
        self.done = len(done)
        self.failed = sum(not r["success"] for r in done.values())
        self.ran = self.lost = 0
        self.t0 = time.perf_counter()

    def finished(self, row: dict[str, Any]) -> None:
        self.done += 1
        self.ran += 1
        self.failed += not row["success"]
        self.lost += row["error_type"] in _LOST_TYPES

    def tick(self, running: int) -> None:
        if self.report is None:
            return
        pace = (time.perf_counter() - self.t0) / self.ran if self.ran else None
        eta = pace * (self.total - self.done) if pace is not None else None
        self.report(Progress(self.total, self.done, self.failed, running, eta))


_LOST_TYPES = {"WorkerCrashedError", "NodeDiedError", "OwnerDiedError", "ObjectLostError", "TaskCancelledError",
               "RayTaskError", "LocalRayletDiedError", "OutOfMemoryError"}


def _manifest(spec: BatchSpec, seed: int, runs: int, options: BatchOptions) -> dict[str, Any]:
    return {
        "spec": str(spec.file),
        "spec_sha256": spec.digest,
        "seed": seed,
        "runs": runs,
        "backend": "serial" if options.serial else (options.address or f"local Ray, {options.workers or 'all'} CPUs"),
        "started": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "machine": machine(),
        "versions": package_versions(("tooluse", "ray", "dartpy", "numpy")),
    }


def run_batch(
    spec: BatchSpec,
    seed: int,
    out: str | Path,
    runs: int | None = None,
    options: BatchOptions = BatchOptions(),
    progress: Callable[[Progress], None] | None = None,
    task: TaskFn = run_sample,
) -> BatchResult:
    """Run samples ``0 .. runs-1`` of ``spec`` with ``seed``; rows in ``out/results.jsonl``.

    ``task(sample, keep_report) -> (row, report)`` runs one sample (the default,
    :func:`~tooluse.batch.task.run_sample`, runs it in DART).
    """
    n = spec.runs if runs is None else runs
    if n < 1:
        raise InputError(f"--runs: expected at least 1, got {n}")
    if seed < 0:
        raise InputError(f"--seed: expected an integer >= 0, got {seed}")
    if options.workers is not None and options.workers < 1:
        raise InputError(f"--workers: expected at least 1, got {options.workers}")
    if not options.serial:
        check_address(options.address)  # and that Ray is installed: both before DIR is touched
    t0 = time.perf_counter()
    samples = draw_samples(spec, seed, n)
    store = ResultsStore(out)
    done = {i: r for i, r in store.open(_manifest(spec, seed, n, options), options.resume).items() if i < n}
    todo: list[Sample] = [s for s in samples if s.index not in done]
    tracker = _Tracker(n, done, progress)

    def on_result(row: dict[str, Any], report: dict[str, Any] | None) -> None:
        store.append(row)
        if report is not None:
            store.write_report(row["index"], report)
        tracker.finished(row)

    try:
        tracker.tick(0)
        if options.serial:
            for sample in todo:
                tracker.tick(1)
                on_result(*task(sample, options.keep_reports))
        elif todo:
            run_on_ray(todo, task, on_result, tracker.tick, workers=options.workers, address=options.address,
                       keep_reports=options.keep_reports, max_retries=options.max_retries)
        tracker.tick(0)
    finally:
        store.close()
    rows = [r for r in store.rows() if r["index"] < n]
    summary = {"spec": str(spec.file), "seed": seed, "runs": n, **summarize(rows)}
    store.write_summary(summary)
    _write_extras(store, rows, summary, spec)
    return BatchResult(Path(out), rows, summary, tracker.ran, len(done), tracker.lost, time.perf_counter() - t0)


def _write_extras(store: ResultsStore, rows: list[dict[str, Any]], summary: dict[str, Any], spec: BatchSpec) -> None:
    """summary.png and results.parquet: conveniences, never the reason a finished batch fails."""
    try:
        from tooluse.batch.plot import plot_batch_summary

        plot_batch_summary(summary, store.out / "summary.png", title=spec.file.name)
    except Exception as exc:
        log.warning("summary.png not written: %s", exc)
    try:
        store.write_parquet(rows)
    except Exception as exc:
        log.warning("results.parquet not written: %s", exc)
