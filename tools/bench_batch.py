#!/usr/bin/env python3
"""Batch throughput: the same fault campaign serial, on a 1-worker and on a 2-worker local Ray.

    tools/bench_batch.py [--runs N] [--seed S] [--spec FILE] [--workers 1 2] [--plain] [--json]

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
- **scaling efficiency at K workers** = wall(1 worker) / (K * wall(K workers)),
  i.e. throughput at K / (K * throughput at 1), the same campaign on the same
  kind of process (target at 2: at least 85 %). It needs K free cores.

**Where the time goes** (a second table): every task's start and end on its
worker (the task is :func:`~tooluse.batch.task.run_sample` wrapped to return
them) give the mean task time and, per worker slot, the idle time before its
first task (drawing the samples, dispatch, the worker's imports), between tasks
(result transfer and the next dispatch) and after its last task (waiting for
the other slots' last tasks, then the driver's summary, plot and Parquet file);
the CPU seconds of the driver, the Ray daemons (GCS, raylet, agents) and the
workers during the campaign, and of every other process on the machine (from
``/proc/stat``: the honest measure of how free the cores were). Derived lines,
beside the criterion and never instead of it: the task-time ratio at K workers
(how much slower one task runs when K run at once), the scaling efficiency from
the first task's start to the last task's end (the campaign's fixed start and
end left out) and end to end (with Ray's start and shutdown).

``--plain`` adds the machine's own ceiling: the same samples on 1 and on K plain
processes (a spawned ``ProcessPoolExecutor``, already warm, no Ray, no results
folder), with their scaling efficiency. No scheduler can scale this workload
better than these processes do on this machine.

All ways must give the same rows (outcome, replans, sim time, faults): the tool
checks it and fails otherwise.
"""

from __future__ import annotations

import argparse
import json
import logging
import multiprocessing
import os
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tooluse.batch import sampling  # noqa: E402
from tooluse.batch.runner import BatchOptions, BatchResult, run_batch  # noqa: E402
from tooluse.batch.spec import load_spec  # noqa: E402
from tooluse.batch.task import VOLATILE_KEYS, run_sample  # noqa: E402
from tooluse.machine_info import describe, summary  # noqa: E402

TIMELINE_KEYS = ("t_start", "t_end", "cpu_s", "pid")
_TICK = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100


def timed_sample(sample, keep_report):  # type: ignore[no-untyped-def]
    """:func:`run_sample`, plus the task's start and end (epoch s), its CPU seconds and its process id."""
    t0, c0 = time.time(), time.process_time()
    row, report = run_sample(sample, keep_report)
    row.update(t_start=t0, t_end=time.time(), cpu_s=time.process_time() - c0, pid=os.getpid())
    return row, report


def _rows(rows: list[dict]) -> list[dict]:
    drop = (*VOLATILE_KEYS, *TIMELINE_KEYS)
    return [{k: v for k, v in r.items() if k not in drop} for r in sorted(rows, key=lambda r: r["index"])]


def _load() -> str:
    one, five, _ = os.getloadavg()
    return f"{one:.1f} (1 min), {five:.1f} (5 min)"


def _cold() -> None:
    """Every way draws its samples from scratch (the driver's scene and nominal-plan caches emptied)."""
    sampling._scene.cache_clear()
    sampling.nominal_plan_length.cache_clear()


# --- CPU seconds from /proc (Linux; elsewhere the CPU columns are empty) ---

def _stat(pid: int) -> list[str] | None:
    try:
        with open(f"/proc/{pid}/stat", encoding="utf-8") as f:
            return f.read().rsplit(")", 1)[1].split()  # after "pid (comm)": state, ppid, ...
    except (OSError, IndexError):
        return None


def _kind(pid: int) -> str:
    if pid == os.getpid():
        return "driver"
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            cmd = f.read()
    except OSError:
        return "ray"
    return "workers" if b"default_worker.py" in cmd or cmd.startswith(b"ray::") or b"multiprocessing" in cmd else "ray"


def _our_cpu() -> dict[int, tuple[str, float, int]]:
    """CPU seconds so far of this process and of all its descendants, with their kind and niceness."""
    if not os.path.isdir("/proc"):
        return {}
    parent = {}
    for name in os.listdir("/proc"):
        if name.isdigit() and (st := _stat(int(name))) is not None:
            parent[int(name)] = (int(st[1]), (int(st[11]) + int(st[12])) / _TICK, int(st[16]))
    ours, frontier = {os.getpid()}, [os.getpid()]
    while frontier:
        kids = [p for p, (pp, _, _) in parent.items() if pp in frontier and p not in ours]
        ours.update(kids)
        frontier = kids
    return {p: (_kind(p), parent[p][1], parent[p][2]) for p in ours if p in parent}


def _machine_busy_s() -> float:
    """CPU seconds every process of the machine has used since boot (all cores; idle and iowait excluded)."""
    try:
        with open("/proc/stat", encoding="utf-8") as f:
            user, nice, system, _idle, _iowait, irq, softirq, steal = map(int, f.readline().split()[1:9])
    except (OSError, ValueError):
        return 0.0
    return (user + nice + system + irq + softirq + steal) / _TICK


class _Meter:
    """Wall clock and CPU seconds by kind (driver, ray daemons, workers, others) over one campaign."""

    def __enter__(self) -> _Meter:
        self.cpu0, self.busy0, self.t0 = _our_cpu(), _machine_busy_s(), time.time()
        return self

    def __exit__(self, *exc: object) -> None:
        self.t1 = time.time()
        cpu1, busy = _our_cpu(), _machine_busy_s() - self.busy0
        self.cpu = {"driver": 0.0, "ray": 0.0, "workers": 0.0}
        self.nice: dict[str, int] = {}  # the highest niceness of each kind (Ray starts its workers at +15)
        for pid, (kind, t, nice) in cpu1.items():
            self.cpu[kind] += t - self.cpu0.get(pid, (kind, 0.0, 0))[1]
            self.nice[kind] = max(nice, self.nice.get(kind, nice))
        self.cpu["others"] = max(0.0, busy - sum(self.cpu.values())) if busy else 0.0


def _timeline(rows: list[dict], meter: _Meter, slots: int) -> dict[str, Any]:
    """Mean task time and each worker slot's idle time: before its first task, between tasks, after its last."""
    timed = [r for r in rows if "t_start" in r]
    by_pid: dict[int, list[dict]] = {}
    for r in sorted(timed, key=lambda r: r["t_start"]):
        by_pid.setdefault(r["pid"], []).append(r)
    busy = sum(r["t_end"] - r["t_start"] for r in timed)
    warm = [r for tasks in by_pid.values() for r in tasks[1:]] or timed  # each process's second task on
    before = sum(tasks[0]["t_start"] - meter.t0 for tasks in by_pid.values())
    between = sum(b["t_start"] - a["t_end"] for tasks in by_pid.values() for a, b in zip(tasks, tasks[1:]))
    after = sum(meter.t1 - tasks[-1]["t_end"] for tasks in by_pid.values())
    wall = meter.t1 - meter.t0
    first, last = min(r["t_start"] for r in timed), max(r["t_end"] for r in timed)
    return {
        "processes": len(by_pid), "mean_task_s": busy / len(timed),
        "mean_warm_task_s": sum(r["t_end"] - r["t_start"] for r in warm) / len(warm),
        "mean_warm_task_cpu_s": sum(r["cpu_s"] for r in warm) / len(warm),
        "idle_before_first_s": before,
        "idle_between_per_task_s": between / len(timed), "idle_after_last_s": after,
        "idle_unused_slots_s": (slots - len(by_pid)) * wall, "driver_after_last_task_s": meter.t1 - last,
        "first_to_last_s": last - first, "cpu_s": meter.cpu, "niceness": meter.nice,
    }


# --- the ways ---

def _ray_campaign(spec, seed: int, runs: int, workers: int, folder: Path) -> tuple[BatchResult, _Meter, float, float]:  # type: ignore[no-untyped-def]
    import ray

    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    t0 = time.perf_counter()
    ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False, logging_level=logging.ERROR)
    start = time.perf_counter() - t0
    try:
        with _Meter() as meter:  # (before the shutdown: the workers' CPU times go with their processes)
            result = run_batch(spec, seed, folder, runs, BatchOptions(workers=workers), task=timed_sample)
    finally:
        t0 = time.perf_counter()
        ray.shutdown()
        stop = time.perf_counter() - t0
    return result, meter, start, stop


def _warm(_: int) -> int:
    """A plain process's start: what a Ray worker's first task imports, then a pause so each process gets one."""
    logging.basicConfig(level=logging.ERROR)
    import tooluse.execution  # noqa: F401

    time.sleep(1.0)
    return os.getpid()


def _plain_campaign(samples: list, processes: int) -> tuple[list[dict], _Meter]:
    with ProcessPoolExecutor(processes, mp_context=multiprocessing.get_context("spawn")) as pool:
        started = set(pool.map(_warm, range(processes)))
        if len(started) != processes:
            raise RuntimeError(f"--plain: {len(started)} of {processes} processes started")
        with _Meter() as meter:
            rows = [f.result()[0] for f in as_completed([pool.submit(timed_sample, s, False) for s in samples])]
    return rows, meter


def _way(name: str, workers: int, rows: list[dict], meter: _Meter, start: float = 0.0, stop: float = 0.0) -> dict:
    return {"way": name, "workers": workers, "wall_s": meter.t1 - meter.t0, "ray_start_s": start, "ray_stop_s": stop,
            "tasks_s": sum(r["task_time_s"] for r in rows), **_timeline(rows, meter, max(workers, 1))}


def _campaigns(args: argparse.Namespace, spec: Any, tmp: Path) -> tuple[list[dict], dict[str, list[dict]]]:
    ways, rows = [], {}
    _cold()
    with _Meter() as meter:
        serial = run_batch(spec, args.seed, tmp / "serial", args.runs, BatchOptions(serial=True), task=timed_sample)
    ways.append(_way("serial", 0, serial.rows, meter))
    rows["serial"] = serial.rows
    for k in args.workers:
        _cold()
        result, meter, start, stop = _ray_campaign(spec, args.seed, args.runs, k, tmp / f"ray{k}")
        ways.append(_way(f"Ray, {k} worker{'s' if k > 1 else ''}", k, result.rows, meter, start, stop))
        rows[ways[-1]["way"]] = result.rows
    if args.plain:
        samples = sampling.draw_samples(spec, args.seed, args.runs)
        for k in args.workers:
            plain, meter = _plain_campaign(samples, k)
            ways.append({**_way(f"plain processes, {k}", k, plain, meter), "plain": True})
            rows[ways[-1]["way"]] = plain
    return ways, rows


def _ratios(ways: list[dict], runs: int) -> dict[str, Any]:
    serial = ways[0]
    ray = {w["workers"]: w for w in ways if w["workers"] and not w.get("plain")}
    plain = {w["workers"]: w for w in ways if w.get("plain")}
    run_s = serial["wall_s"] / runs
    overhead_s = (ray[1]["wall_s"] - serial["wall_s"]) / runs

    def efficiency(by: dict[int, dict], key: Any) -> dict[int, float]:
        return {k: key(by[1]) / (k * key(by[k])) for k in by if k > 1}

    def ratio(by: dict[int, dict], key: str) -> dict[int, float]:
        return {k: by[k][key] / by[1][key] for k in by if k > 1 and by[1][key] > 0}

    return {
        "serial_run_s": run_s, "ray_overhead_per_task_s": overhead_s, "ray_overhead_share_of_a_run": overhead_s / run_s,
        "scaling_efficiency": efficiency(ray, lambda w: w["wall_s"]),
        "task_time_ratio": ratio(ray, "mean_warm_task_s"), "task_cpu_ratio": ratio(ray, "mean_warm_task_cpu_s"),
        "first_to_last_task_scaling_efficiency": efficiency(ray, lambda w: w["first_to_last_s"]),
        "end_to_end_scaling_efficiency": efficiency(ray, lambda w: w["ray_start_s"] + w["wall_s"] + w["ray_stop_s"]),
        "plain_scaling_efficiency": efficiency(plain, lambda w: w["wall_s"]) if 1 in plain else {},
        "plain_task_time_ratio": ratio(plain, "mean_warm_task_s") if 1 in plain else {},
        "plain_task_cpu_ratio": ratio(plain, "mean_warm_task_cpu_s") if 1 in plain else {},
    }


def _print(out: dict, args: argparse.Namespace) -> None:
    print(summary())
    print(f"load average before {out['load_before']}, after {out['load_after']}")
    print(f"fault campaign {Path(args.spec).name}, {args.runs} runs, seed {args.seed}: "
          f"same rows all ways: {'yes' if out['same_rows'] else 'NO'}")
    print("| way | wall s | runs/min | outside tasks, ms per task | Ray start s | Ray shutdown s |")
    print("|---|---|---|---|---|---|")
    for w in out["ways"]:
        start, stop = (f"{w['ray_start_s']:.1f}", f"{w['ray_stop_s']:.1f}") if w["ray_start_s"] else ("–", "–")
        print(f"| {w['way']} | {w['wall_s']:.1f} | {w['runs_per_min']:.1f} | "
              f"{1000 * w['outside_tasks_per_task_s']:.0f} | {start} | {stop} |")
    print()
    print("| way | task s (CPU s), a worker's first left out | idle before first task, s | between tasks, ms/task | after last task, s "
          "| CPU s: driver / Ray daemons / workers | CPU s of other processes |")
    print("|---|---|---|---|---|---|---|")
    for w in out["ways"]:
        c = w["cpu_s"]
        print(f"| {w['way']} | {w['mean_warm_task_s']:.3f} ({w['mean_warm_task_cpu_s']:.3f}) | "
              f"{w['idle_before_first_s']:.2f} | "
              f"{1000 * w['idle_between_per_task_s']:.0f} | {w['idle_after_last_s']:.2f} | "
              f"{c['driver']:.1f} / {c['ray']:.1f} / {c['workers']:.1f} | {c['others']:.1f} |")
    print("niceness of the processes (other processes preempt the higher ones): "
          + "; ".join(f"{w['way']}: " + ", ".join(f"{k} {v:+d}" for k, v in w["niceness"].items()) for w in out["ways"]))
    busy = [w["others_cpu_share"] for w in out["ways"]]
    if max(busy) > 0.05:
        print("the cores were not free: other processes used " + ", ".join(f"{100 * b:.0f} %" for b in busy)
              + f" of the machine's {os.cpu_count()} cores during these ways; the scaling numbers say little")
    print()
    s = out["serial_run_s"]
    print(f"Ray overhead per task (1 worker vs serial): {1000 * out['ray_overhead_per_task_s']:.0f} ms = "
          f"{100 * out['ray_overhead_share_of_a_run']:.1f} % of a {s:.2f} s run (target <= 5 %)")
    for k, e in out["scaling_efficiency"].items():
        print(f"scaling efficiency at {k} workers: {100 * e:.0f} % (target >= 85 % at 2, on {k} free cores)")
        print(f"  one task (a worker's first left out) at {k} workers takes {out['task_time_ratio'][k]:.2f}x its time "
              f"and {out['task_cpu_ratio'][k]:.2f}x its CPU time at 1 worker; "
              f"efficiency from the first task's start to the last one's end: "
              f"{100 * out['first_to_last_task_scaling_efficiency'][k]:.0f} %; "
              f"end to end, with Ray's start and shutdown: {100 * out['end_to_end_scaling_efficiency'][k]:.0f} %")
        if k in out["plain_scaling_efficiency"]:
            print(f"  the machine's ceiling, {k} plain warm processes (no Ray): "
                  f"{100 * out['plain_scaling_efficiency'][k]:.0f} %, one task {out['plain_task_time_ratio'][k]:.2f}x "
                  f"its time and {out['plain_task_cpu_ratio'][k]:.2f}x its CPU time on 1 process")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    ap.add_argument("--runs", type=int, default=40)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--spec", default=str(ROOT / "worlds" / "batch_faults.toml"))
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--plain", action="store_true", help="also run the samples on plain warm processes (no Ray)")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    if 1 not in args.workers:
        ap.error("--workers must include 1 (the overhead and the scaling are measured against it)")
    logging.basicConfig(level=logging.ERROR)
    spec = load_spec(args.spec)
    load_before = _load()
    with tempfile.TemporaryDirectory(prefix="bench_batch-") as tmp:
        ways, rows = _campaigns(args, spec, Path(tmp))
    same = all(_rows(r) == _rows(rows["serial"]) for r in rows.values())
    for w in ways:
        w["runs_per_min"] = 60 * args.runs / w["wall_s"]
        w["others_cpu_share"] = w["cpu_s"]["others"] / ((os.cpu_count() or 1) * w["wall_s"])  # 0: free cores
        # wall time not spent inside a task, per task (per worker slot): dispatch, transfer, imports, driver
        w["outside_tasks_per_task_s"] = (max(w["workers"], 1) * w["wall_s"] - w["tasks_s"]) / args.runs
    out = {
        "runs": args.runs, "seed": args.seed, "spec": str(args.spec), "same_rows": same, "ways": ways,
        **_ratios(ways, args.runs), "load_before": load_before, "load_after": _load(),
        "machine": describe(("numpy", "dartpy", "ray")),
    }
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        _print(out, args)
    return 0 if same else 1


if __name__ == "__main__":
    raise SystemExit(main())
