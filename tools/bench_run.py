#!/usr/bin/env python
"""Execution speed: the screwdriver task on each arm, kinematic and physics mode.

For every (scene, mode) it plans the task, executes the plan's skills and
reports: simulated seconds, wall seconds of the execution (the skills only:
no world building, planning, recording or plotting), the real-time factor
(simulated / wall seconds), the control steps and the median and p95 wall
time of one control step (controller + world step + contact check, timed
between consecutive steps), whether the goal holds at the end, and the cost
of the controller alone (follow_path on the kinematic model, no world step).

    tools/bench_run.py [--scene FILE ...] [--modes kinematic physics] [--json]

``tooluse run`` reports its own ``real_time_factor`` (over the whole run,
including planning and recording) in report.json.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tooluse.execution import control_params  # noqa: E402
from tooluse.execution.executor import plan_scene  # noqa: E402
from tooluse.perception import perceive  # noqa: E402
from tooluse.scene import load_scene  # noqa: E402
from tooluse.sim import SimWorld  # noqa: E402
from tooluse.skills import SKILLS, SkillContext  # noqa: E402

SCENES = [ROOT / "worlds/screwdriver.toml", ROOT / "worlds/screwdriver_panda.toml"]


def bench(scene_file: Path, physics: bool) -> dict:  # type: ignore[type-arg]
    scene = load_scene(scene_file)
    world = SimWorld(scene, physics=physics)
    planned = plan_scene(scene, world=world)
    stamps: list[float] = []
    ctx = SkillContext(world, scene, control_params(scene), on_step=lambda: stamps.append(time.perf_counter()))
    t_sim = world.time
    t0 = time.perf_counter()
    for op in planned.plan.actions:
        SKILLS[op.schema](ctx, *op.args)
    wall = time.perf_counter() - t0
    sim = world.time - t_sim
    steps_us = np.diff(np.array(stamps)) * 1e6
    ok = planned.task.is_goal(planned.task.state_from_atoms(perceive(world.snapshot(), scene)))
    return dict(scene=scene_file.stem, mode="physics" if physics else "kinematic", success=bool(ok),
                sim_s=sim, wall_s=wall, real_time_factor=sim / wall, control_steps=len(stamps),
                median_step_us=float(np.median(steps_us)), p95_step_us=float(np.percentile(steps_us, 95)))


def controller_step_us(scene_file: Path, repeats: int = 5) -> float:
    """Median µs per step of follow_path alone (kinematic model, no world): a 15 cm line."""
    from tooluse.motion import LinePath, follow_path

    scene = load_scene(scene_file)
    model = SimWorld(scene).kinematic_model()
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


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", type=Path, nargs="*", default=SCENES)
    ap.add_argument("--modes", nargs="*", default=["kinematic", "physics"], choices=["kinematic", "physics"])
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    rows = [bench(f, mode == "physics") for f in a.scene for mode in a.modes]
    for r, f in zip(rows, [f for f in a.scene for _ in a.modes]):
        r["controller_step_us"] = controller_step_us(f)
    if a.json:
        print(json.dumps(rows, indent=1))
        return 0
    print("| scene | mode | success | sim s | wall s | real-time factor | steps | median step µs "
          "| p95 step µs | controller alone µs/step |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['scene']} | {r['mode']} | {r['success']} | {r['sim_s']:.1f} | {r['wall_s']:.2f} "
              f"| {r['real_time_factor']:.1f}x | {r['control_steps']} | {r['median_step_us']:.0f} "
              f"| {r['p95_step_us']:.0f} | {r['controller_step_us']:.0f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
