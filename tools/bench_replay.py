#!/usr/bin/env python
"""Replay speed: executing motions found on a fork from their command log vs running the skills.

For every scene it plans the task, then, in the same process and kinematic mode:

1. **skills**: a fresh world runs the plan's skills (goal selection, IK, dry runs,
   transit planning, the resolved-rate loop, a contact check per step) with the
   trajectory recorder attached, as ``tooluse run`` does;
2. **skills, logged on a fork**: the same on ``world.fork()`` while it logs its
   commands (``world.logging()``, a mark per action): what a refinement costs;
3. **replay**: a fresh world replays that log (``world.replay(log, on_step=recorder.record)``)
   with the recorder attached: what executing a refined plan costs;
4. **bare replay**: the same without a recorder (the replay's own cost).

It checks that the replayed trajectory equals the skills' bit for bit and prints the
wall and CPU seconds of each (the median of ``--repeat`` runs), the number of control
steps, µs per step and the ratio skills / replay, with the machine it ran on.

    tools/bench_replay.py [--scene FILE ...] [--repeat N] [--json]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tooluse import machine_info  # noqa: E402
from tooluse.errors import ToolUseError  # noqa: E402
from tooluse.execution import control_params  # noqa: E402
from tooluse.execution.executor import plan_scene  # noqa: E402
from tooluse.execution.recorder import Recorder  # noqa: E402
from tooluse.scene import load_scene  # noqa: E402
from tooluse.sim import SimWorld  # noqa: E402
from tooluse.sim.command_log import CommandLog  # noqa: E402
from tooluse.skills import SKILLS, SkillContext  # noqa: E402

SCENES = [ROOT / "worlds" / "screwdriver.toml", ROOT / "worlds" / "screwdriver_panda.toml"]


def _timed(fn: Callable[[], Any]) -> tuple[float, float, Any]:
    wall, cpu = time.perf_counter(), time.process_time()
    out = fn()
    return time.perf_counter() - wall, time.process_time() - cpu, out


def _skills(world: SimWorld, ops: list[Any], log_marks: bool) -> tuple[Recorder, CommandLog | None]:
    """The plan's skills on ``world`` with the recorder (and, ``log_marks``, logging)."""
    scene = world.scene
    recorder = Recorder(world)
    ctx = SkillContext(world, scene, control_params(scene), on_step=recorder.record)

    def actions() -> None:
        for op in ops:
            if log_marks:
                log.mark(op.name)
            recorder.begin_action(op.name)
            world.update_controlled_frame()
            SKILLS[op.schema](ctx, *op.args)

    if not log_marks:
        actions()
        return recorder, None
    with world.logging() as log:
        actions()
    return recorder, log


def _replay(world: SimWorld, log: CommandLog) -> Recorder:
    recorder = Recorder(world)
    world.replay(log, on_step=recorder.record, on_mark=recorder.begin_action)
    return recorder


def bench(scene_file: Path, repeat: int) -> dict[str, Any]:
    scene = load_scene(scene_file)
    ops = list(plan_scene(scene).plan.actions)
    runs: dict[str, list[tuple[float, float]]] = {"skills": [], "logged": [], "replay": [], "bare": []}
    identical = True
    steps = 0
    for _ in range(repeat):
        plain_world, fork, target, bare = SimWorld(scene), SimWorld(scene).fork(), SimWorld(scene), SimWorld(scene)
        w_s, c_s, (plain, _) = _timed(lambda: _skills(plain_world, ops, False))
        w_l, c_l, (_, log) = _timed(lambda: _skills(fork, ops, True))
        w_r, c_r, replayed = _timed(lambda: _replay(target, log))
        w_b, c_b, _ = _timed(lambda: bare.replay(log))
        for key, (w, c) in (("skills", (w_s, c_s)), ("logged", (w_l, c_l)), ("replay", (w_r, c_r)),
                            ("bare", (w_b, c_b))):
            runs[key].append((w, c))
        A, B = plain.arrays(), replayed.arrays()
        identical &= all(np.array_equal(A[k], B[k], equal_nan=A[k].dtype.kind == "f") for k in A)
        steps = replayed.n_steps - 1
    med = {k: (statistics.median(w for w, _ in v), statistics.median(c for _, c in v)) for k, v in runs.items()}
    return {
        "scene": str(scene_file.relative_to(ROOT)) if scene_file.is_relative_to(ROOT) else str(scene_file),
        "actions": len(ops), "steps": steps, "repeat": repeat, "bit_identical": bool(identical),
        **{f"{k}_wall_s": round(w, 4) for k, (w, _) in med.items()},
        **{f"{k}_cpu_s": round(c, 4) for k, (_, c) in med.items()},
        "replay_us_per_step": round(1e6 * med["replay"][0] / max(steps, 1), 2),
        "skills_us_per_step": round(1e6 * med["skills"][0] / max(steps, 1), 2),
        "ratio_wall": round(med["skills"][0] / med["replay"][0], 2),
        "ratio_cpu": round(med["skills"][1] / med["replay"][1], 2),
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scene", type=Path, action="append", help="scene file (default: both demo arms)")
    ap.add_argument("--repeat", type=int, default=3, help="runs per measurement (the median is reported)")
    ap.add_argument("--json", action="store_true", help="print the rows as JSON")
    args = ap.parse_args(argv)
    if args.repeat < 1:
        ap.error("--repeat: expected at least 1")
    try:
        rows = [bench(path.resolve(), args.repeat) for path in (args.scene or SCENES)]
    except ToolUseError as exc:
        print(f"bench_replay: error: {exc}", file=sys.stderr)
        return exc.exit_code
    info = machine_info.describe()
    if args.json:
        print(json.dumps([{**r, "machine": info} for r in rows], indent=1))
        return 0
    print(machine_info.summary(info))
    print(f"{'scene':30} {'steps':>6} {'skills s':>9} {'logged s':>9} {'replay s':>9} {'bare s':>7} "
          f"{'µs/step':>8} {'ratio':>6} {'cpu ratio':>9}  identical")
    for r in rows:
        print(f"{r['scene']:30} {r['steps']:>6} {r['skills_wall_s']:>9.3f} {r['logged_wall_s']:>9.3f} "
              f"{r['replay_wall_s']:>9.3f} {r['bare_wall_s']:>7.3f} {r['replay_us_per_step']:>8.1f} "
              f"{r['ratio_wall']:>6.1f} {r['ratio_cpu']:>9.1f}  {r['bit_identical']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
