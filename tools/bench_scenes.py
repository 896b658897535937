#!/usr/bin/env python3
"""Randomized cluttered scenes: the executor's success against the reference upper bound.

    tools/bench_scenes.py [--arm lwa4d|panda] [--n N] [--seed S] [--workers K | --serial]
                          [--address ADDR] [--out DIR [--resume]] [--json]

Scene *i* is sample *i* of ``worlds/batch_clutter.toml`` (the clutter generator,
:mod:`tooluse.batch.clutter`) on the arm's demo scene, seed ``S``; each runs through the
real executor in DART as one task of ``tooluse batch`` (Ray; ``--serial``: here, one
after the other), and on the same scene the reference bound is computed offline
(:mod:`tooluse.batch.reach_bound`: every key pose of the plan has a collision-free IK
solution at some turn and every transit is connected). Printed: success rate (95 %
Wilson interval), success among the scenes under the bound, how the others failed
(before the arm moved or not), collisions and repeated failures, replans, planning
and refinement time (medians), the failure causes, and the machine. One scene alone:
``tooluse batch worlds/batch_clutter.toml --only I --seed S`` (``--arm panda``:
``worlds/batch_clutter_panda.toml``, the same draws on the Panda's scene).
"""

from __future__ import annotations

import argparse
import dataclasses
import hashlib
import json
import logging
import re
import statistics
import sys
import tempfile
from collections import Counter
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tooluse.batch.bounded_task import run_with_bound  # noqa: E402
from tooluse.batch.command import progress_bar  # noqa: E402
from tooluse.batch.runner import BatchOptions, run_batch  # noqa: E402
from tooluse.batch.spec import BatchSpec, Case, load_spec  # noqa: E402
from tooluse.batch.summary import wilson_interval  # noqa: E402
from tooluse.errors import ToolUseError  # noqa: E402
from tooluse.machine_info import describe, summary  # noqa: E402

SPEC = ROOT / "worlds" / "batch_clutter.toml"
ARMS = {"lwa4d": ROOT / "worlds" / "screwdriver.toml", "panda": ROOT / "worlds" / "screwdriver_panda.toml"}


def bench_spec(spec_file: str | Path, arm: str) -> BatchSpec:
    """The clutter spec on the arm's demo scene."""
    spec = load_spec(spec_file)
    tag = f"{spec.digest} {arm}".encode()
    return dataclasses.replace(spec, cases=(Case(ARMS[arm]),), digest=hashlib.sha256(tag).hexdigest())


_TAUGHT = re.compile(r"taught: (\([^()]*\)) (excluded|obstructs|blocked)[^;]*?(\([^()]*\))?(?:;|$)")


def cause_key(row: dict[str, Any]) -> tuple[str, str, str]:
    """(error type, failing action, when): for a plan ruled out by learnt knowledge, the action
    the first lesson excluded and the bodies it names stand for the failing action."""
    action = row["failing_action"]
    m = _TAUGHT.search(row["cause"] or "")
    if action is None and m is not None:
        action = f"{m.group(1)} {m.group(2)}" + (f" {m.group(3)}" if m.group(3) else "")
    return (row["error_type"], str(action), "after moving" if row["moved"] else "before moving")


def _median(values: list[float]) -> float | None:
    return statistics.median(values) if values else None


def _rate(k: int, n: int) -> dict[str, Any]:
    lo, hi = wilson_interval(k, n)
    return {"n": n, "k": k, "rate": k / n if n else None, "ci95": [lo, hi]}


def tabulate(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """The benchmark's numbers from the result rows."""
    under = [r for r in rows if r["bound"]["feasible"]]
    ok = [r for r in rows if r["success"]]
    failed_under = [r for r in under if not r["success"]]
    plan_s = [r["planning_time_s"] for r in rows]
    refine_s = [r["refinement_time_s"] for r in rows if r.get("refinement_time_s") is not None]
    both = [r["planning_time_s"] + (r.get("refinement_time_s") or 0.0) for r in rows]
    causes = Counter(cause_key(r) for r in rows if not r["success"])
    return {
        "scenes": len(rows),
        "success": _rate(len(ok), len(rows)),
        "under_bound": _rate(len(under), len(rows)),
        "success_under_bound": _rate(sum(r["success"] for r in under), len(under)),
        "failed_under_bound_before_moving": sum(not r["moved"] for r in failed_under),
        "failed_under_bound_after_moving": sum(bool(r["moved"]) for r in failed_under),
        "success_outside_bound": sum(r["success"] for r in rows if not r["bound"]["feasible"]),
        "collisions_in_successful_runs": sum(r["collisions"] for r in ok),
        "collisions_all_runs": sum(r["collisions"] for r in rows),
        "runs_with_repeated_failures": sum(r["repeated_failures"] > 0 for r in rows),
        "replans_per_scene": sum(r["replans"] for r in rows) / max(len(rows), 1),
        "median_planning_s": _median(plan_s),
        "median_refinement_s": _median(refine_s),
        "median_planning_plus_refinement_s": _median(both),
        "median_bound_s": _median([r["bound"]["time_s"] for r in rows]),
        "causes": [{"error_type": e, "failing_action": a, "when": w, "count": n} for (e, a, w), n in causes.most_common()],
        "bound_refusals": Counter(r["bound"]["reason"].split(":")[0] + ": " + r["bound"]["reason"].split(": ", 1)[-1][:60]
                                  for r in rows if not r["bound"]["feasible"]).most_common(),
        "failed_under_bound": [{"index": r["index"], "error_type": r["error_type"], "moved": r["moved"],
                                "cause": (r["cause"] or "")[:200]} for r in failed_under],
    }


def _pct(rate: dict[str, Any]) -> str:
    if not rate["n"]:
        return "-"
    lo, hi = rate["ci95"]
    return f"{100 * rate['rate']:.1f} % ({rate['k']}/{rate['n']}; 95 % CI {100 * lo:.1f}-{100 * hi:.1f})"


def _s(v: float | None) -> str:
    return "-" if v is None else f"{v:.3f}"


def print_tables(t: dict[str, Any], arm: str, seed: int, wall_s: float, backend: str) -> None:
    print(summary(describe()))
    print(f"clutter scenes, {arm}, {t['scenes']} scenes, seed {seed}, {wall_s:.0f} s wall ({backend})")
    print("| | |\n|---|---|")
    for label, value in [
        ("success", _pct(t["success"])),
        ("under the reference bound", _pct(t["under_bound"])),
        ("success under the bound", _pct(t["success_under_bound"])),
        ("failed under the bound: before / after the arm moved",
         f"{t['failed_under_bound_before_moving']} / {t['failed_under_bound_after_moving']}"),
        ("successes outside the bound (the bound's sampling missed them)", str(t["success_outside_bound"])),
        ("collisions while executing: successful runs / all runs",
         f"{t['collisions_in_successful_runs']} / {t['collisions_all_runs']}"),
        ("runs that retried an identical failed motion", str(t["runs_with_repeated_failures"])),
        ("replans per scene", f"{t['replans_per_scene']:.2f}"),
        ("planning s (median)", _s(t["median_planning_s"])),
        ("refinement s (median)", _s(t["median_refinement_s"])),
        ("planning + refinement s (median)", _s(t["median_planning_plus_refinement_s"])),
        ("bound s per scene (median, offline)", _s(t["median_bound_s"])),
    ]:
        print(f"| {label} | {value} |")
    if t["causes"]:
        print("\nfailure causes (error type, failing action, when):")
        for c in t["causes"]:
            print(f"  {c['count']:3d}  {c['error_type']}  {c['failing_action']}  {c['when']}")
    if t["bound_refusals"]:
        print("\nwhy scenes are outside the bound:")
        for reason, n in t["bound_refusals"]:
            print(f"  {n:3d}  {reason}")
    for r in t["failed_under_bound"]:
        print(f"  failed under the bound: scene {r['index']} ({r['error_type']}, "
              f"{'after' if r['moved'] else 'before'} moving): {r['cause']}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    ap.add_argument("--arm", choices=sorted(ARMS), default="lwa4d")
    ap.add_argument("--n", type=int, default=200, help="scenes (samples 0 .. N-1)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--spec", default=str(SPEC), help="the clutter spec (default worlds/batch_clutter.toml)")
    ap.add_argument("--workers", type=int, help="local Ray CPUs (default: all)")
    ap.add_argument("--address", help="a running Ray cluster (auto, HOST:PORT, ray://HOST:PORT)")
    ap.add_argument("--serial", action="store_true", help="no Ray: the scenes one after the other here")
    ap.add_argument("--out", help="keep the batch folder here (default: a temporary folder)")
    ap.add_argument("--resume", action="store_true", help="finish the batch in --out")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.ERROR, format="%(name)s: %(message)s")
    backend = "serial" if args.serial else (args.address or f"local Ray, {args.workers or 'all'} CPUs")
    try:
        spec = bench_spec(args.spec, args.arm)
        with tempfile.TemporaryDirectory(prefix="bench_scenes-") as tmp:
            options = BatchOptions(workers=args.workers, address=args.address, serial=args.serial, resume=args.resume)
            result = run_batch(spec, args.seed, args.out or tmp, args.n, options, progress=progress_bar(sys.stderr),
                               task=run_with_bound)
    except ToolUseError as exc:
        print(f"bench_scenes: error: {exc}", file=sys.stderr)
        return exc.exit_code
    t = tabulate(result.rows)
    if args.json:
        print(json.dumps({"arm": args.arm, "seed": args.seed, "backend": backend, "wall_time_s": result.wall_time_s,
                          "machine": describe(("numpy", "dartpy", "ray", "ompl")), **t, "rows": result.rows},
                         indent=2, default=str))
        return 0
    print_tables(t, args.arm, args.seed, result.wall_time_s, backend)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
