#!/usr/bin/env python3
"""Batch throughput: the same fault campaign serial, on a 1-worker and on a 2-worker local Ray.

    tools/bench_batch.py [--runs N] [--seed S] [--spec FILE] [--workers 1 2] [--json]

The campaign is ``worlds/batch_faults.toml`` (one random fault per run of the
demo task), ``--runs 40`` by default, run three ways through ``tooluse.batch``:

1. **serial**: one sample after the other in this process, no Ray;
2. **Ray, K workers** for each K of ``--workers`` (default 1 and 2): a local Ray
   with K CPUs, one task per sample.

For each: throughput (runs per minute of the campaign's wall time) and the Ray
start and shutdown times, measured apart (``ray.init`` and ``ray.shutdown`` are
timed around the campaign, which joins the running Ray). Then:

- **Ray overhead per task** = (campaign wall with 1 worker - serial wall) / runs,
  as a share of a serial run's mean wall time (target: at most 5 %). The 1-worker
  campaign includes its worker's cold start (importing tooluse and dartpy) and
  every task's submission, scheduling, argument and result transfer; the Ray
  start is reported beside it, once per campaign, not per task;
- **outside tasks per task**: each way's wall time (times its workers) less the
  time spent inside the tasks (``task_time_s`` of the rows: scene building and
  the run), per task; the serial way's is the driver's own share (drawing the
  samples, storing rows, the summary), the Ray ways add dispatch, transfer and
  the workers' imports. Measured within one campaign, it is steadier on a loaded
  machine than the difference of two walls;
- **scaling efficiency at K workers** = wall(1 worker) / (K * wall(K workers))
  (target at 2: at least 85 %). It needs K free cores: the load average is
  printed before and after, and a number measured on a loaded machine says so.

All ways must give the same rows (outcome, replans, sim time, faults): the tool
checks it and fails otherwise.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tooluse.batch import sampling  # noqa: E402
from tooluse.batch.runner import BatchOptions, BatchResult, run_batch  # noqa: E402
from tooluse.batch.spec import load_spec  # noqa: E402
from tooluse.batch.task import VOLATILE_KEYS  # noqa: E402
from tooluse.machine_info import describe, summary  # noqa: E402


def _rows(result: BatchResult) -> list[dict]:
    return [{k: v for k, v in r.items() if k not in VOLATILE_KEYS} for r in result.rows]


def _load() -> str:
    one, five, _ = os.getloadavg()
    return f"{one:.1f} (1 min), {five:.1f} (5 min)"


def _cold() -> None:
    """Every way draws its samples from scratch (the driver's scene and nominal-plan caches emptied)."""
    sampling._scene.cache_clear()
    sampling.nominal_plan_length.cache_clear()


def _ray_campaign(spec, seed: int, runs: int, workers: int, folder: Path) -> tuple[BatchResult, float, float]:  # type: ignore[no-untyped-def]
    import ray

    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    t0 = time.perf_counter()
    ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False, logging_level=logging.ERROR)
    start = time.perf_counter() - t0
    try:
        result = run_batch(spec, seed, folder, runs, BatchOptions(workers=workers))
    finally:
        t0 = time.perf_counter()
        ray.shutdown()
        stop = time.perf_counter() - t0
    return result, start, stop


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    ap.add_argument("--runs", type=int, default=40)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--spec", default=str(ROOT / "worlds" / "batch_faults.toml"))
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    if 1 not in args.workers:
        ap.error("--workers must include 1 (the overhead and the scaling are measured against it)")
    logging.basicConfig(level=logging.ERROR)
    spec = load_spec(args.spec)
    load_before = _load()
    ways: list[dict] = []
    with tempfile.TemporaryDirectory(prefix="bench_batch-") as tmp:
        _cold()
        serial = run_batch(spec, args.seed, Path(tmp) / "serial", args.runs, BatchOptions(serial=True))
        ways.append({"way": "serial", "workers": 0, "wall_s": serial.wall_time_s, "ray_start_s": 0.0,
                     "ray_stop_s": 0.0})
        results = {0: serial}
        for k in args.workers:
            _cold()
            result, start, stop = _ray_campaign(spec, args.seed, args.runs, k, Path(tmp) / f"ray{k}")
            results[k] = result
            ways.append({"way": f"Ray, {k} worker{'s' if k > 1 else ''}", "workers": k, "wall_s": result.wall_time_s,
                         "ray_start_s": start, "ray_stop_s": stop})
    same = all(_rows(r) == _rows(serial) for r in results.values())
    for w in ways:
        w["runs_per_min"] = 60 * args.runs / w["wall_s"]
        tasks_s = sum(r["task_time_s"] for r in results[w["workers"]].rows)
        # wall time not spent inside a task, per task (per worker slot): dispatch, transfer, imports, driver
        w["outside_tasks_per_task_s"] = (max(w["workers"], 1) * w["wall_s"] - tasks_s) / args.runs
    run_s = serial.wall_time_s / args.runs
    overhead_s = (results[1].wall_time_s - serial.wall_time_s) / args.runs
    efficiency = {k: results[1].wall_time_s / (k * results[k].wall_time_s) for k in args.workers if k > 1}
    out = {
        "runs": args.runs, "seed": args.seed, "spec": str(args.spec), "same_rows": same,
        "ways": ways, "serial_run_s": run_s, "ray_overhead_per_task_s": overhead_s,
        "ray_overhead_share_of_a_run": overhead_s / run_s, "scaling_efficiency": efficiency,
        "load_before": load_before, "load_after": _load(), "machine": describe(("numpy", "dartpy", "ray")),
    }
    if args.json:
        print(json.dumps(out, indent=2))
        return 0 if same else 1
    print(summary())
    print(f"load average before {load_before}, after {out['load_after']}")
    print(f"fault campaign {Path(args.spec).name}, {args.runs} runs, seed {args.seed}: "
          f"same rows all ways: {'yes' if same else 'NO'}")
    print("| way | wall s | runs/min | outside tasks, ms per task | Ray start s | Ray shutdown s |")
    print("|---|---|---|---|---|---|")
    for w in ways:
        print(f"| {w['way']} | {w['wall_s']:.1f} | {w['runs_per_min']:.1f} | "
              f"{1000 * w['outside_tasks_per_task_s']:.0f} | {w['ray_start_s']:.1f} | {w['ray_stop_s']:.1f} |")
    print(f"Ray overhead per task (1 worker vs serial): {1000 * overhead_s:.0f} ms = "
          f"{100 * overhead_s / run_s:.1f} % of a {run_s:.2f} s run (target <= 5 %)")
    for k, e in efficiency.items():
        print(f"scaling efficiency at {k} workers: {100 * e:.0f} % (target >= 85 % at 2, on {k} free cores)")
    return 0 if same else 1


if __name__ == "__main__":
    raise SystemExit(main())
