#!/usr/bin/env python
"""Execution speed: the screwdriver task on each arm, kinematic and physics mode.

For every (scene, mode) it plans the task and executes the plan's skills with
the trajectory recorder attached (what ``tooluse run`` does), three ways:

1. **clean run** (no instrumentation): simulated seconds, wall and CPU seconds
   of the skills (no world building, planning, saving or plotting), the
   real-time factor (simulated / wall seconds; and simulated / CPU seconds,
   steadier on a shared machine), the control steps and the median and p95
   wall time of one control step (controller + world step + contact check +
   recorder, timed between consecutive steps);
2. **breakdown** (a second run with timers around the parts): CPU µs per
   control step spent in the world step (joints, carried objects, screw
   joints; physics: DART's dynamics), the contact check, the recorder,
   motion planning inside the skills (goal selection, dry runs of lines and
   joint paths on the kinematic copy) and the controller (the rest: the
   resolved-rate loop, paths, Jacobians). The timers cost about a
   microsecond each, subtracted;
3. **tooluse run**: ``python -m tooluse run SCENE`` in a subprocess, as a user
   runs it; its report.json ``metrics.real_time_factor`` (simulated seconds per
   wall second of the whole run: world building, planning, execution,
   recording), and the wall and CPU time of the whole process (with imports,
   saving the trajectory and plotting the summary; its CPU time gives a
   load-independent, conservative factor).

Also: the cost of the controller alone (follow_path on the kinematic model,
no world step), and whether the goal holds at the end.

    tools/bench_run.py [--scene FILE ...] [--modes kinematic physics] [--repeat N]
                       [--no-cli] [--json]

With ``--repeat N`` every measurement is taken N times and the median reported.
"""

from __future__ import annotations

import argparse
import json
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import tooluse.skills.moves as moves  # noqa: E402
import tooluse.skills.transits as transits  # noqa: E402
import tooluse.skills.turns as turns  # noqa: E402
from tooluse.execution import control_params  # noqa: E402
from tooluse.execution.executor import plan_scene  # noqa: E402
from tooluse.execution.recorder import Recorder  # noqa: E402
from tooluse.perception import perceive  # noqa: E402
from tooluse.scene import load_scene  # noqa: E402
from tooluse.sim import SimWorld  # noqa: E402
from tooluse import machine_info  # noqa: E402
from tooluse.skills import SKILLS, SkillContext  # noqa: E402

SCENES = [ROOT / "worlds/screwdriver.toml", ROOT / "worlds/screwdriver_panda.toml"]
PARTS = ("controller", "world_step", "contact_check", "recorder", "motion_planning")


def _setup(scene_file: Path, physics: bool):  # type: ignore[no-untyped-def]
    scene = load_scene(scene_file)
    world = SimWorld(scene, physics=physics)
    planned = plan_scene(scene, world=world)
    return scene, world, planned, Recorder(world)


def clean_run(scene_file: Path, physics: bool) -> dict:  # type: ignore[type-arg]
    """The skills with the recorder, no instrumentation: times, steps, per-step wall times."""
    scene, world, planned, recorder = _setup(scene_file, physics)
    stamps: list[float] = []
    record, stamp = recorder.record, stamps.append
    clock = time.perf_counter

    def on_step() -> None:
        record()
        stamp(clock())

    ctx = SkillContext(world, scene, control_params(scene), on_step=on_step)
    t_sim = world.time
    c0, t0 = time.process_time(), clock()
    for op in planned.plan.actions:
        SKILLS[op.schema](ctx, *op.args)
    wall, cpu = clock() - t0, time.process_time() - c0
    sim = world.time - t_sim
    steps_us = np.diff(np.array(stamps)) * 1e6
    ok = planned.task.is_goal(planned.task.state_from_atoms(perceive(world.snapshot(), scene)))
    return dict(success=bool(ok), sim_s=sim, wall_s=wall, cpu_s=cpu, real_time_factor=sim / wall,
                cpu_real_time_factor=sim / cpu, control_steps=len(stamps),
                median_step_us=float(np.median(steps_us)), p95_step_us=float(np.percentile(steps_us, 95)))


def _timer_cost() -> float:
    clock = time.process_time
    n = 20000
    t0 = clock()
    for _ in range(n):
        clock()
        clock()
    return (clock() - t0) / n


def breakdown_run(scene_file: Path, physics: bool) -> dict:  # type: ignore[type-arg]
    """CPU µs per control step in each part (timers around the parts; their cost subtracted)."""
    scene, world, planned, recorder = _setup(scene_file, physics)
    clock, cost = time.process_time, _timer_cost()
    spent = dict.fromkeys(("step", "check", "recorder", "planning"), 0.0)
    depth = [0]  # planning calls nest (a transit's IK inside a dry run): time the outer one

    def timed(fn: Callable, key: str, nested: bool = False) -> Callable:  # type: ignore[type-arg]
        def wrapper(*args, **kwargs):  # type: ignore[no-untyped-def]
            if nested:
                depth[0] += 1
                if depth[0] > 1:
                    try:
                        return fn(*args, **kwargs)
                    finally:
                        depth[0] -= 1
            t0 = clock()
            try:
                return fn(*args, **kwargs)
            finally:
                spent[key] += clock() - t0 - cost
                if nested:
                    depth[0] -= 1

        return wrapper

    world.step = timed(world.step, "step")  # type: ignore[method-assign]
    if physics:
        world.collisions.check = timed(world.collisions.check, "check")  # type: ignore[method-assign]
    else:  # a step's check, skipped where the certified clearance rules a contact out
        world.collisions.check_step = timed(world.collisions.check_step, "check")  # type: ignore[method-assign]
    world.path_collision = timed(world.path_collision, "planning", nested=True)  # type: ignore[method-assign]
    # goal selection (transits, turn choice) and line dry runs count as planning
    patched = [(transits, "solve_ik"), (turns, "solve_ik"), (moves, "dry_run_line")]
    saved = [getattr(module, name) for module, name in patched]
    for module, name in patched:
        setattr(module, name, timed(getattr(module, name), "planning", nested=True))
    steps = [0]
    record = timed(recorder.record, "recorder")

    def on_step() -> None:
        record()
        steps[0] += 1

    ctx = SkillContext(world, scene, control_params(scene), on_step=on_step)
    try:
        t0 = clock()
        for op in planned.plan.actions:
            SKILLS[op.schema](ctx, *op.args)
        total = clock() - t0
    finally:
        for (module, name), original in zip(patched, saved):
            setattr(module, name, original)
    n = max(steps[0], 1)
    us = {k: v / n * 1e6 for k, v in spent.items()}
    out = {
        "world_step": us["step"] - us["check"],
        "contact_check": us["check"],
        "recorder": us["recorder"],
        "motion_planning": us["planning"],
    }
    out["controller"] = total / n * 1e6 - sum(out.values())
    return {k: out[k] for k in PARTS}


def cli_run(scene_file: Path, physics: bool) -> dict:  # type: ignore[type-arg]
    """``python -m tooluse run`` in a subprocess: its report's real-time factor and the process wall time."""
    with tempfile.TemporaryDirectory(prefix="bench-run-") as tmp:
        cmd = [sys.executable, "-m", "tooluse", "run", str(scene_file), "--out", tmp]
        if physics:
            cmd.append("--physics")
        t0, c0 = time.perf_counter(), _children_cpu()
        proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
        process_s, process_cpu_s = time.perf_counter() - t0, _children_cpu() - c0
        if proc.returncode != 0:
            raise SystemExit(f"{' '.join(cmd)} failed ({proc.returncode}): {proc.stderr.strip()[-500:]}")
        report = json.loads((Path(tmp) / "report.json").read_text(encoding="utf-8"))
    sim = float(report["sim_time_s"])
    return dict(cli_real_time_factor=float(report["metrics"]["real_time_factor"]),
                cli_run_wall_s=float(report["wall_time_s"]), cli_process_s=process_s,
                cli_process_cpu_s=process_cpu_s, cli_process_cpu_real_time_factor=sim / process_cpu_s)


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def controller_step_us(scene_file: Path, repeats: int = 5) -> float:
    """Median µs per step of follow_path alone (kinematic model, no world): a 15 cm line."""
    from tooluse.motion import LinePath, follow_path

    scene = load_scene(scene_file)
    model = SimWorld(scene).kinematic_copy()
    q0 = model.positions()
    T0 = model.forward(q0).copy()
    T1 = T0.copy()
    T1[:3, 3] += [0.05, 0.1, -0.1]
    p = control_params(scene)
    per_step = []
    for _ in range(repeats):
        path = LinePath(T0, T1, p.linear_speed, p.angular_speed)
        t0 = time.perf_counter()
        r = follow_path(model, q0, path, p)
        per_step.append((time.perf_counter() - t0) / r.steps * 1e6)
    return float(np.median(per_step))


def _median_of(runs: list[dict]) -> dict:  # type: ignore[type-arg]
    out = dict(runs[0])
    for key, value in runs[0].items():
        if isinstance(value, float):
            out[key] = float(statistics.median(r[key] for r in runs))
    if "success" in out:
        out["success"] = all(r["success"] for r in runs)
    return out


def bench(scene_file: Path, physics: bool, repeat: int, cli: bool) -> dict:  # type: ignore[type-arg]
    row: dict = dict(scene=scene_file.stem, mode="physics" if physics else "kinematic")  # type: ignore[type-arg]
    row.update(_median_of([clean_run(scene_file, physics) for _ in range(repeat)]))
    row["breakdown_cpu_us_per_step"] = _median_of([breakdown_run(scene_file, physics) for _ in range(repeat)])
    if cli:
        row.update(_median_of([cli_run(scene_file, physics) for _ in range(repeat)]))
    row["controller_step_us"] = controller_step_us(scene_file)
    return row


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", type=Path, nargs="*", default=SCENES)
    ap.add_argument("--modes", nargs="*", default=["kinematic", "physics"], choices=["kinematic", "physics"])
    ap.add_argument("--repeat", type=int, default=1, help="measure N times, report the median (default 1)")
    ap.add_argument("--no-cli", action="store_true", help="skip the `tooluse run` subprocess runs")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    if a.repeat < 1:
        ap.error(f"--repeat: expected a positive number of runs, got {a.repeat}")
    rows = [bench(f, mode == "physics", a.repeat, not a.no_cli) for f in a.scene for mode in a.modes]
    info = machine_info.describe()
    if a.json:
        print(json.dumps([{**r, "machine": info} for r in rows], indent=1))
        return 0
    print(machine_info.summary(info))
    print()
    print("| scene | mode | success | sim s | wall s | CPU s | real-time factor (wall / CPU) | steps "
          "| median step µs | p95 step µs | `tooluse run` factor (report / process CPU) "
          "| controller alone µs/step |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        cli = (f"{r['cli_real_time_factor']:.1f}x / {r['cli_process_cpu_real_time_factor']:.1f}x"
               if "cli_real_time_factor" in r else "-")
        print(f"| {r['scene']} | {r['mode']} | {r['success']} | {r['sim_s']:.1f} | {r['wall_s']:.2f} "
              f"| {r['cpu_s']:.2f} | {r['real_time_factor']:.1f}x / {r['cpu_real_time_factor']:.1f}x "
              f"| {r['control_steps']} | {r['median_step_us']:.0f} | {r['p95_step_us']:.0f} | {cli} "
              f"| {r['controller_step_us']:.0f} |")
    print()
    print("CPU µs per control step: " + ", ".join(PARTS))
    print()
    print("| scene | mode | " + " | ".join(PARTS) + " | total |")
    print("|---|---|" + "---|" * (len(PARTS) + 1))
    for r in rows:
        b = r["breakdown_cpu_us_per_step"]
        print(f"| {r['scene']} | {r['mode']} | " + " | ".join(f"{b[k]:.1f}" for k in PARTS)
              + f" | {sum(b[k] for k in PARTS):.1f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
