#!/usr/bin/env python
"""Reaching benchmark: random reachable poses, one fixed mid-range start, every solver.

Protocol (issue 4): N target poses are the forward kinematics of configurations
drawn uniformly within the joint ranges (seeded); every method starts from the
mid-range configuration; a target counts as reached when the final pose is
within 1 mm and 0.01 rad and every joint is inside its range. Rows:

- ``plain line (report)``: the report's method, ``q̇ = J⁺(V + K e) + (I − J⁺J)h``
  along the straight line, mid-range pull, nothing else (a joint leaving its
  range is a failure);
- ``our line``: :func:`tooluse.motion.follow_path` (speed limits, range
  saturation in the null space), mid-range pull;
- ``our line + limit barrier``: the same with ``limit_barrier=True`` (the
  null-space weights grow near the limits);
- ``our line + goal posture``: the same with the null space pulled toward the
  goal configuration from goal selection (its IK time included);
- ``goal selection``: :func:`tooluse.motion.solve_ik` (restarts near the start
  first, then random);
- peers measured in the same run: DART's InverseKinematics (1 and 20 attempts),
  ikpy, Robotics Toolbox ``ik_LM`` (1 search and 100 searches), when installed.

Usage::

    tools/bench_reach.py                       # LWA-4D and Panda (example-robot-data)
    tools/bench_reach.py --urdf FILE --base LINK --tip LINK [--package-dir NAME=DIR] [--lock JOINT ...]
    tools/bench_reach.py --n 500 --seed 1 --json
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tooluse.geometry import orientation_error, pose_error, position_error  # noqa: E402
from tooluse.motion import LinePath, ResolvedRateParams, follow_path  # noqa: E402
from tooluse.motion.ik import IKParams, solve_ik  # noqa: E402
from tooluse.scene.packages import find_package_dir  # noqa: E402
from tooluse.sim.robot import DartArm, load_arm  # noqa: E402

POS_TOL, ROT_TOL = 1e-3, 0.01


@dataclass
class ArmSpec:
    name: str
    urdf: Path
    base: str | None
    tip: str
    package_dirs: dict[str, str]
    lock: tuple[str, ...]
    start_deg: tuple[float, ...] | None = None
    """The fixed start (degrees); ``None``: mid-range."""


def default_arms() -> list[ArmSpec]:
    # The LWA-4D's mid-range is q = 0, the arm stretched straight up: a singular start.
    # It starts from the demo scene's home pose instead.
    home = (0.0, 15.0, 0.0, 95.0, 0.0, 70.0, 0.0)
    arms = [ArmSpec("lwa4d", ROOT / "worlds/robots/lwa4d.urdf", None, "tcp", {}, (), home)]
    try:
        erd = find_package_dir("example-robot-data")
    except LookupError:
        print("example-robot-data not installed: Panda skipped", file=sys.stderr)
        return arms
    arms.append(
        ArmSpec(
            "panda",
            Path(erd) / "robots/panda_description/urdf/panda.urdf",
            "panda_link0",
            "panda_hand_tcp",
            {"example-robot-data": erd},
            ("panda_finger_joint1", "panda_finger_joint2"),
        )
    )
    return arms


def reached(arm: DartArm, q: np.ndarray, T: np.ndarray) -> bool:
    if np.any(q < arm.lower - 1e-9) or np.any(q > arm.upper + 1e-9):
        return False
    Tq = arm.forward(q)
    return position_error(Tq, T) <= POS_TOL and orientation_error(Tq, T) <= ROT_TOL


# ----------------------------------------------------------------------------- methods
LINE_PARAMS = dict(dt=0.01, linear_speed=0.25, angular_speed=1.0, max_time_factor=20.0,
                   max_settle_steps=300, position_tolerance=5e-4, orientation_tolerance=5e-3)


def plain_line(arm: DartArm, q0: np.ndarray, T: np.ndarray) -> tuple[np.ndarray, int]:
    """The report's method: exact pinv, null-space centering, no limit handling."""
    p = ResolvedRateParams(**LINE_PARAMS)
    path = LinePath(arm.forward(q0), T, p.linear_speed, p.angular_speed)
    mid = 0.5 * (arm.lower + arm.upper)
    W = 1.0 / (0.5 * (arm.upper - arm.lower)) ** 2
    q = q0.copy()
    steps = math.ceil(path.duration / p.dt) + p.max_settle_steps
    for k in range(steps):
        t = k * p.dt
        e = pose_error(arm.forward(q), path.pose(t))
        V = path.twist(t) + p.feedback_gain * e
        J = arm.jacobian(q)
        Jp = np.linalg.pinv(J)
        q = q + (Jp @ V + (np.eye(q.size) - Jp @ J) @ (p.nullspace_gain * W * (mid - q))) * p.dt
        if np.any(q < arm.lower) or np.any(q > arm.upper):
            return q, k + 1
        if t > path.duration and np.linalg.norm(e[:3]) < 1e-4 and np.linalg.norm(e[3:]) < 1e-3:
            return q, k + 1
    return q, steps


def our_line(arm: DartArm, q0: np.ndarray, T: np.ndarray, q_goal=None, barrier=False) -> tuple[np.ndarray, int]:  # type: ignore[no-untyped-def]
    p = ResolvedRateParams(**LINE_PARAMS, limit_barrier=barrier)
    path = LinePath(arm.forward(q0), T, p.linear_speed, p.angular_speed)
    try:
        r = follow_path(arm, q0, path, p, q_goal=q_goal)
    except Exception:
        return q0, 0
    return r.q, r.steps


def our_line_barrier(arm: DartArm, q0: np.ndarray, T: np.ndarray) -> tuple[np.ndarray, int]:
    return our_line(arm, q0, T, barrier=True)


def our_line_posture(arm: DartArm, q0: np.ndarray, T: np.ndarray) -> tuple[np.ndarray, int]:
    ik = solve_ik(arm, T, q0, IKParams(clear_margin=0.0))
    q, steps = our_line(arm, q0, T, q_goal=ik.q if ik.success else None)
    return q, steps + ik.iterations


def goal_selection(arm: DartArm, q0: np.ndarray, T: np.ndarray) -> tuple[np.ndarray, int]:
    r = solve_ik(arm, T, q0, IKParams(clear_margin=0.0))
    return r.q, r.iterations


def dart_ik(attempts: int):  # type: ignore[no-untyped-def]
    import dartpy as dart

    def run(arm: DartArm, q0: np.ndarray, T: np.ndarray) -> tuple[np.ndarray, int]:
        ik = arm.tip_body.getOrCreateIK()
        goal = dart.dynamics.SimpleFrame(dart.dynamics.Frame.World(), "goal", dart.math.Isometry3(T))
        ik.setTarget(goal)  # `goal` stays referenced while solving
        ik.setDofs([int(i) for i in arm.dof_indices])  # getDofs() came back empty for our URDF arms
        ik.getErrorMethod().setBounds(np.full(6, -1e-5), np.full(6, 1e-5))
        ik.getSolver().setNumMaxIterations(100)
        rng = np.random.default_rng(0)
        q = q0
        for a in range(attempts):
            start = q0 if a == 0 else rng.uniform(arm.lower, arm.upper)
            arm.set_positions(start)
            ik.solveAndApply(True)
            q = arm.positions()
            if reached(arm, q, T):
                return q, a + 1
        return q, attempts

    return run


def strip_geometry(urdf: Path) -> str:
    """The URDF with visuals and collisions removed (peers need only the kinematics)."""
    root = ET.parse(urdf).getroot()
    for link in root.iter("link"):
        for tag in ("visual", "collision"):
            for el in link.findall(tag):
                link.remove(el)
    f = tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False)
    f.write(ET.tostring(root, encoding="unicode"))
    f.close()
    return f.name


def chain_elements(arm: DartArm) -> list[str]:
    """[link, joint, link, ...] from the root to the tip (for ikpy)."""
    out = []
    body = arm.tip_body
    while body is not None:
        out.append(body.getName())
        j = body.getParentJoint()
        if body.getParentBodyNode() is None:
            break
        out.append(j.getName())
        body = body.getParentBodyNode()
    return out[::-1]


def ikpy_solver(spec: ArmSpec, arm: DartArm):  # type: ignore[no-untyped-def]
    import warnings

    from ikpy.chain import Chain

    urdf = strip_geometry(spec.urdf)
    elements = chain_elements(arm)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        chain = Chain.from_urdf_file(urdf, base_elements=elements, symbolic=False)
    active = [link.name in arm.joint_names for link in chain.links]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        chain = Chain.from_urdf_file(urdf, base_elements=elements, active_links_mask=active, symbolic=False)
    idx = [i for i, a in enumerate(active) if a]

    def run(arm: DartArm, q0: np.ndarray, T: np.ndarray) -> tuple[np.ndarray, int]:
        init = np.zeros(len(chain.links))
        init[idx] = q0
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            sol = chain.inverse_kinematics(T[:3, 3], T[:3, :3], orientation_mode="all", initial_position=init)
        return np.asarray(sol)[idx], 1

    return run


def rtb_solver(spec: ArmSpec, arm: DartArm, searches: int):  # type: ignore[no-untyped-def]
    import roboticstoolbox as rtb
    from roboticstoolbox.models.URDF.URDFRobot import URDF_file

    elinks, name, _ = URDF_file(strip_geometry(spec.urdf))
    ets = rtb.Robot(elinks, name=name).ets(end=spec.tip)

    def run(arm: DartArm, q0: np.ndarray, T: np.ndarray) -> tuple[np.ndarray, int]:
        s = ets.ik_LM(T, q0=q0, ilimit=30, slimit=searches, tol=1e-8, joint_limits=True)
        return np.asarray(s.q, dtype=float), int(s.iterations)

    return run


# ----------------------------------------------------------------------------- main
def bench_arm(spec: ArmSpec, n: int, seed: int, only: set[str] | None) -> list[dict]:  # type: ignore[type-arg]
    arm = load_arm(spec.urdf, base_link=spec.base, tip_link=spec.tip,
                   package_dirs=spec.package_dirs, locked_joints=spec.lock)
    rng = np.random.default_rng(seed)
    targets = [arm.forward(rng.uniform(arm.lower, arm.upper)).copy() for _ in range(n)]
    q0 = 0.5 * (arm.lower + arm.upper) if spec.start_deg is None else np.radians(spec.start_deg)
    methods = {
        "plain line (report)": plain_line,
        "our line": our_line,
        "our line + limit barrier": our_line_barrier,
        "our line + goal posture": our_line_posture,
        "goal selection": goal_selection,
        "DART IK, 1 attempt": dart_ik(1),
        "DART IK, 20 attempts": dart_ik(20),
    }
    try:
        methods["ikpy"] = ikpy_solver(spec, arm)
    except Exception as exc:  # not installed or cannot read the URDF
        print(f"ikpy skipped: {exc}", file=sys.stderr)
    try:
        methods["RTB ik_LM, 1 search"] = rtb_solver(spec, arm, 1)
        methods["RTB ik_LM, 100 searches"] = rtb_solver(spec, arm, 100)
    except Exception as exc:
        print(f"Robotics Toolbox skipped: {exc}", file=sys.stderr)
    rows = []
    for label, fn in methods.items():
        if only and not any(o in label for o in only):
            continue
        ok, times, iters = 0, [], []
        for T in targets:
            arm.set_positions(q0)
            t0 = time.perf_counter()
            q, it = fn(arm, q0.copy(), T)
            times.append(time.perf_counter() - t0)
            iters.append(it)
            ok += reached(arm, np.asarray(q, dtype=float), T)
        ms = np.array(times) * 1e3
        rows.append(dict(arm=spec.name, solver=label, n=n, success_rate=ok / n,
                         median_ms=float(np.median(ms)), p95_ms=float(np.percentile(ms, 95)),
                         median_iterations=float(np.median(iters))))
        print(f"  {spec.name:6s} {label:26s} {100 * ok / n:6.1f} %  {rows[-1]['median_ms']:8.2f} ms",
              file=sys.stderr)
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--urdf", type=Path)
    ap.add_argument("--base")
    ap.add_argument("--tip", default="tcp")
    ap.add_argument("--package-dir", action="append", default=[], metavar="NAME=DIR")
    ap.add_argument("--lock", nargs="*", default=[], metavar="JOINT")
    ap.add_argument("--n", type=int, default=500)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--only", nargs="*", help="run only the solvers whose label contains one of these")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    if a.urdf is not None:
        pkgs = dict(item.split("=", 1) for item in a.package_dir)
        arms = [ArmSpec(a.urdf.stem, a.urdf.resolve(), a.base, a.tip,
                        {k: str(Path(v).resolve()) for k, v in pkgs.items()}, tuple(a.lock))]
    else:
        arms = default_arms()
    rows = [r for spec in arms for r in bench_arm(spec, a.n, a.seed, set(a.only) if a.only else None)]
    if a.json:
        print(json.dumps(rows, indent=1))
        return 0
    print("| arm | solver | success % | median ms | p95 ms | median iterations |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['arm']} | {r['solver']} | {100 * r['success_rate']:.1f} | {r['median_ms']:.2f} "
              f"| {r['p95_ms']:.2f} | {r['median_iterations']:.0f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
