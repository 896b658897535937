#!/usr/bin/env python3
"""Fault campaign: seeded random faults injected into the screwdriver task.

    tools/bench_faults.py [--runs N] [--seed S] [--scene FILE] [--max-replans K] [--json]

Each run injects one fault (kind, action, parameters drawn from the seed)
and executes the whole task in DART with monitoring and replanning. Before
running, each fault is classified *recoverable* or *unrecoverable* by a
physical rule that does not look at the outcome (``classify`` below): an
object pushed or dropped off the table, a block moved out of the arm's reach
before its screw is driven, or a place blocked that the goal needs, cannot be
recovered; everything else can. Success = every recoverable run completes and
every unrecoverable run fails with its cause in the report.
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import sys
import time
from collections import Counter
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tooluse.errors import ToolUseError  # noqa: E402
from tooluse.execution import FAULT_KINDS, Fault, RunOptions, plan_scene, run_scene  # noqa: E402
from tooluse.execution.monitor import expected_after  # noqa: E402
from tooluse.scene import Scene, load_scene  # noqa: E402

REACH_M = (0.25, 0.60)  # horizontal distance from the robot base the arm is known to reach on the table
SMALL_M = 0.06  # small displacements
BLOCK_SMALL_M = 0.03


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


def draw_fault(rng: np.random.Generator, scene: Scene, n_actions: int) -> Fault:
    kind = str(rng.choice(FAULT_KINDS))
    at = int(rng.integers(1, n_actions + 1))
    far = bool(rng.uniform() < 0.25)
    if kind == "displace":
        target = str(rng.choice([s.name for s in scene.screws] + [t.name for t in scene.tools]))
        if far:
            a = float(rng.uniform(-0.5, 0.5))
            offset = (0.7 * math.cos(a), 0.7 * math.sin(a), 0.0)  # off the far edge of the table
        else:
            r, a = SMALL_M * math.sqrt(float(rng.uniform())), float(rng.uniform(0, 2 * math.pi))
            offset = (r * math.cos(a), r * math.sin(a), 0.0)
        return Fault(kind, at, target, tuple(round(v, 4) for v in offset))
    if kind == "move-block":
        block = scene.blocks[int(rng.integers(len(scene.blocks)))].name
        if far:
            offset = (0.8, 0.0, 0.0)
        else:
            r, a = BLOCK_SMALL_M * math.sqrt(float(rng.uniform())), float(rng.uniform(0, 2 * math.pi))
            offset = (r * math.cos(a), r * math.sin(a), 0.0)
        return Fault(kind, at, block, tuple(round(v, 4) for v in offset))
    if kind == "slip":
        return Fault(kind, at, distance=round(float(rng.uniform(-0.008, 0.008)), 4))
    if kind == "block":
        return Fault(kind, at, str(rng.choice([p.name for p in scene.places])))
    return Fault(kind, at)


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


def _cause(error: str) -> str:
    """The part of an error that says why: after 'last problem:' or 'cannot recover:'."""
    for marker in ("last problem: ", "cannot recover: "):
        if marker in error:
            error = error.split(marker, 1)[1]
    return error[:110]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    ap.add_argument("--runs", type=int, default=100)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--scene", default=str(ROOT / "worlds" / "screwdriver.toml"))
    ap.add_argument("--max-replans", type=int, default=3)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("-v", "--verbose", action="store_true", help="log faults and replans")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.WARNING if args.verbose else logging.ERROR, format="%(name)s: %(message)s")
    scene = load_scene(args.scene)
    plan, facts = nominal_facts(scene)
    goal_atoms = plan_scene(scene).task.goal
    rows = []
    t0 = time.perf_counter()
    for k in range(args.runs):
        rng = np.random.default_rng([args.seed, k])
        fault = draw_fault(rng, scene, len(plan))
        recoverable, why = classify(scene, fault, facts[fault.at - 1], goal_atoms)
        options = RunOptions(max_replans=args.max_replans, faults=(fault,), seed=args.seed)
        try:
            report = run_scene(scene, options=options)
        except ToolUseError as exc:
            report = exc.report  # type: ignore[attr-defined]
        rows.append(
            {
                "run": k,
                "fault": fault.to_dict(),
                "recoverable": recoverable,
                "why": why,
                "success": report.success,
                "replans": len(report.replans),
                "error": report.error,
                "error_type": report.error_type,
                "sim_time_s": round(report.sim_time_s, 3),
            }
        )
        print(f"\r[{k + 1}/{args.runs}] {fault.kind}@{fault.at}: {'ok' if report.success else 'failed'}   ",
              end="", file=sys.stderr, flush=True)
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
        "wall_time_s": round(time.perf_counter() - t0, 1),
        "seed": args.seed,
        "rows": rows,
    }
    if args.json:
        print(json.dumps(summary, indent=2))
        return 0
    print(f"fault campaign: {summary['runs']} runs, seed {args.seed}, {summary['wall_time_s']} s wall")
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
    reasons = Counter(_cause(r["error"] or "") for r in rows if not r["success"])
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
