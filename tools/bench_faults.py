#!/usr/bin/env python3
"""Fault campaign: seeded random faults injected into the screwdriver task.

    tools/bench_faults.py [--runs N] [--seed S] [--scene FILE] [--max-replans K] [--workers K | --serial]
                          [--address ADDR] [--out DIR [--resume]] [--json]

Each run injects one fault (kind, action, parameters drawn from the seed and the
run's index: the spec worlds/batch_faults.toml) and executes the whole task in
DART with monitoring and replanning, as one sample of ``tooluse batch`` (one Ray
task per run; ``--serial`` runs them here, one after the other). Before
running, each fault is classified *recoverable* or *unrecoverable* by a
physical rule that does not look at the outcome (``classify`` below): an
object pushed or dropped off the table, a block moved out of the arm's reach
before its screw is driven, or a place blocked that the goal needs, cannot be
recovered; everything else can. Success = every recoverable run completes and
every unrecoverable run fails with its cause in the report.
"""

from __future__ import annotations

import argparse
import dataclasses
import hashlib
import json
import logging
import math
import sys
import tempfile
from collections import Counter
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tooluse.batch.runner import BatchOptions, run_batch  # noqa: E402
from tooluse.batch.sampling import build_scene, draw_samples  # noqa: E402
from tooluse.batch.spec import BatchSpec, Case, load_spec  # noqa: E402
from tooluse.batch.task import cause_of  # noqa: E402
from tooluse.errors import ToolUseError  # noqa: E402
from tooluse.execution import FAULT_KINDS, Fault, plan_scene  # noqa: E402
from tooluse.execution.monitor import expected_after  # noqa: E402
from tooluse.scene import Scene  # noqa: E402

REACH_M = (0.25, 0.60)  # horizontal distance from the robot base the arm is known to reach on the table
SPEC = ROOT / "worlds" / "batch_faults.toml"


def nominal_facts(scene: Scene) -> tuple[list[str], list[frozenset]]:
    """The nominal plan and the facts expected before each of its actions (and after the last)."""
    planned = plan_scene(scene)
    facts = [planned.init_facts]
    for op in planned.plan.actions:
        facts.append(expected_after(op, facts[-1]))
    return [op.name for op in planned.plan.actions], facts


def _on_table(scene: Scene, p: np.ndarray) -> bool:
    t = scene.table
    return abs(p[0] - t.pose.xyz[0]) <= t.size[0] / 2 - 0.01 and abs(p[1] - t.pose.xyz[1]) <= t.size[1] / 2 - 0.01


def _reachable(scene: Scene, p: np.ndarray) -> bool:
    r = math.hypot(p[0] - scene.robot.pose.xyz[0], p[1] - scene.robot.pose.xyz[1])
    return _on_table(scene, p) and REACH_M[0] <= r <= REACH_M[1]


def classify(scene: Scene, fault: Fault, facts: frozenset, goal_atoms: frozenset) -> tuple[bool, str]:
    """(recoverable, why) from the fault and the nominal facts before its action."""
    loose = {a[1] for a in facts if a[0] == "at"}
    if fault.kind == "displace":
        if fault.target not in loose:
            return True, "target held or screwed in: nothing happens"
        T = next(o.pose for o in (*scene.screws, *scene.tools) if o.name == fault.target).matrix()
        p = T[:3, 3] + np.array(fault.offset)
        return (True, "lands within reach") if _reachable(scene, p) else (False, "pushed out of reach")
    if fault.kind == "move-block":
        screwed = any(a[0] == "screwed" for a in facts)
        T = scene.block(fault.target).pose.matrix()
        p = T[:3, 3] + np.array(fault.offset)
        if _reachable(scene, p) or screwed:
            return True, "block within reach (or its screw already driven)"
        return False, "block moved out of reach before its screw is driven"
    if fault.kind == "block":
        if any(a[0] == "at" and a[2] == fault.target for a in facts):
            return True, "place occupied: nothing happens"
        needed = any(a[0] == "at" and a[2] == fault.target and a not in facts for a in goal_atoms)
        return (False, "the goal needs the blocked place") if needed else (True, "place not needed")
    return True, f"{fault.kind} is recoverable on the table"


def campaign_spec(spec_file: str | Path, scene: str | None, max_replans: int) -> BatchSpec:
    """The fault campaign spec, on another scene or with another replan budget if asked."""
    spec = load_spec(spec_file)
    changes: dict[str, object] = {"max_replans": max_replans}
    if scene is not None:
        changes["cases"] = (Case(Path(scene).resolve()),)
    tag = f"{spec.digest} {scene} {max_replans}".encode()
    return dataclasses.replace(spec, digest=hashlib.sha256(tag).hexdigest(), **changes)  # type: ignore[arg-type]


def _progress(p) -> None:  # type: ignore[no-untyped-def]
    if p.done != getattr(_progress, "shown", None):
        _progress.shown = p.done  # type: ignore[attr-defined]
        print(f"\r[{p.done}/{p.total}] {p.failed} failed", end="", file=sys.stderr, flush=True)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    ap.add_argument("--runs", type=int, default=100)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--spec", default=str(SPEC), help="the campaign spec (default worlds/batch_faults.toml)")
    ap.add_argument("--scene", help="run the campaign on this scene instead of the spec's")
    ap.add_argument("--max-replans", type=int, default=3)
    ap.add_argument("--workers", type=int, help="local Ray CPUs (default: all)")
    ap.add_argument("--address", help="a running Ray cluster (auto, HOST:PORT, ray://HOST:PORT)")
    ap.add_argument("--serial", action="store_true", help="no Ray: the runs one after the other in this process")
    ap.add_argument("--out", help="keep the batch folder here (default: a temporary folder)")
    ap.add_argument("--resume", action="store_true", help="finish the batch in --out")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("-v", "--verbose", action="store_true", help="log faults and replans")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.WARNING if args.verbose else logging.ERROR, format="%(name)s: %(message)s")
    try:
        spec = campaign_spec(args.spec, args.scene, args.max_replans)
        samples = draw_samples(spec, args.seed, args.runs)
        scene = build_scene(samples[0])
        plan, facts = nominal_facts(scene)
        goal_atoms = plan_scene(scene).task.goal
        with tempfile.TemporaryDirectory(prefix="bench_faults-") as tmp:
            options = BatchOptions(workers=args.workers, address=args.address, serial=args.serial, resume=args.resume)
            result = run_batch(spec, args.seed, args.out or tmp, args.runs, options, progress=_progress)
    except ToolUseError as exc:
        print(f"bench_faults: error: {exc}", file=sys.stderr)
        return exc.exit_code
    rows = []
    for sample, row in zip(samples, result.rows):
        fault = sample.fault
        assert fault is not None and row["index"] == sample.index
        recoverable, why = classify(scene, fault, facts[fault.at - 1], goal_atoms)
        rows.append(
            {
                "run": row["index"],
                "fault": row["fault"],
                "recoverable": recoverable,
                "why": why,
                "success": row["success"],
                "replans": row["replans"],
                "error": row["error"],
                "error_type": row["error_type"],
                "sim_time_s": round(row["sim_time_s"], 3),
            }
        )
    print(file=sys.stderr)
    rec = [r for r in rows if r["recoverable"]]
    unrec = [r for r in rows if not r["recoverable"]]
    summary = {
        "runs": len(rows),
        "recoverable": len(rec),
        "recovered": sum(r["success"] for r in rec),
        "unrecoverable": len(unrec),
        "reported_with_cause": sum((not r["success"]) and bool(r["error"]) for r in unrec),
        "replans_per_run": round(sum(r["replans"] for r in rows) / max(len(rows), 1), 2),
        "wall_time_s": round(result.wall_time_s, 1),
        "backend": "serial" if args.serial else (args.address or f"local Ray, {args.workers or 'all'} CPUs"),
        "seed": args.seed,
        "rows": rows,
    }
    if args.json:
        print(json.dumps(summary, indent=2))
        return 0
    print(f"fault campaign: {summary['runs']} runs, seed {args.seed}, {summary['wall_time_s']} s wall "
          f"({summary['backend']})")
    print(f"| kind | runs | recoverable | recovered | unrecoverable | reported with cause | replans/run |")
    print("|---|---|---|---|---|---|---|")
    for kind in (*FAULT_KINDS, "all"):
        rs = rows if kind == "all" else [r for r in rows if r["fault"]["kind"] == kind]
        if not rs:
            continue
        rc = [r for r in rs if r["recoverable"]]
        ur = [r for r in rs if not r["recoverable"]]
        print(
            f"| {kind} | {len(rs)} | {len(rc)} | {sum(r['success'] for r in rc)} | {len(ur)} | "
            f"{sum((not r['success']) and bool(r['error']) for r in ur)} | "
            f"{sum(r['replans'] for r in rs) / len(rs):.2f} |"
        )
    reasons = Counter((cause_of(r["error"]) or "")[:110] for r in rows if not r["success"])
    if reasons:
        print("\nfailure reasons:")
        for reason, n in reasons.most_common():
            print(f"  {n:3d}  {reason}")
    surprises = [r for r in rec if not r["success"]] + [r for r in unrec if r["success"]]
    for r in surprises:
        print(f"  unexpected: run {r['run']} {r['fault']} recoverable={r['recoverable']} -> {r['error']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
