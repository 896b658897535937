#!/usr/bin/env python
"""Reaching benchmark: random reachable poses, one fixed mid-range start, every solver.

Protocol (issue 4): N target poses are the forward kinematics of configurations
drawn uniformly within the joint ranges (seeded); every method starts from one
fixed configuration (mid-range; the LWA-4D's home pose); a target counts as
reached when the final pose is within 1 mm and 0.01 rad and every joint is
inside its range. A straight-line method succeeds only if it also stayed on the
line at every control step: within 1 mm of the segment and 0.01 rad of the
geodesic orientation at the same point (:func:`tools.line_deviation.line_deviation`,
the tolerances of the skills' dry runs); the table gives each line method's
worst deviation per run (median and maximum over the runs that reached).

The ``ceiling, position only`` row: the fraction of lines on which every
waypoint's position (every 2 cm) has a configuration inside the ranges with any
orientation: an upper bound for any method that keeps the position on the line,
whatever orientation path it takes (on the LWA-4D, 4.4 % of the seed-1 lines
cross the ball of 0.104 m around the shoulder that no configuration reaches).

The ``ceiling`` row: the fraction of lines on which every waypoint (every 2 cm
and 0.05 rad) has an IK solution inside the joint ranges (goal selection with
200 restarts per waypoint, seeded from the previous waypoint). Below that no
line method can succeed; it is an upper bound (a chain through those solutions
must also be continuous and start at the fixed start). Rows:

- ``plain line (report)``: the report's method, ``q̇ = J⁺(V + K e) + (I − J⁺J)h``
  along the straight line, mid-range pull, nothing else (a joint leaving its
  range is a failure);
- ``our line``: :func:`tooluse.motion.follow_path` (speed limits, range
  saturation in the null space), mid-range pull;
- ``our line + limit barrier``: the same with ``limit_barrier=True`` (the
  null-space weights grow near the limits);
- ``our line + goal posture``: the same with the null space pulled toward the
  goal configuration from goal selection (its IK time included);
- ``our planned line``: :func:`tooluse.motion.line_planning.chain_planner.plan_path` (global
  redundancy resolution: a joint chain along the line inside the ranges, with a
  start self-motion if needed), then ``follow_path`` tracking that chain in the
  null space (planning time included);
- ``goal selection``: :func:`tooluse.motion.solve_ik` (restarts near the start
  first, then random);
- peers measured in the same run: DART's InverseKinematics (1 and 20 attempts),
  ikpy, Robotics Toolbox ``ik_LM`` (1 search and 100 searches), when installed.

Usage::

    tools/bench_reach.py                       # LWA-4D and Panda (example-robot-data)
    tools/bench_reach.py --urdf FILE --base LINK --tip LINK [--package-dir NAME=DIR] [--lock JOINT ...]
    tools/bench_reach.py --n 500 --seed 1 --json
    tools/bench_reach.py --arm lwa4d --mid-start   # the LWA-4D from mid-range as well

Times are CPU times (``time.process_time``) per target.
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
from tools.line_deviation import line_deviation  # noqa: E402
from tooluse.motion.line_planning.chain_planner import RedundancyParams, plan_path  # noqa: E402
from tooluse.scene.packages import find_package_dir  # noqa: E402
from tooluse.sim.robot import DartArm, load_arm  # noqa: E402
from tooluse import machine  # noqa: E402

POS_TOL, ROT_TOL = 1e-3, 0.01
#: Staying on the line: the skills' dry-run tolerances (tooluse.skills.moves.dry_run_line).
LINE_POS_TOL, LINE_ROT_TOL = 1e-3, 0.01
#: Waypoint spacing and restarts of the ceiling.
CEILING_STEP_M, CEILING_STEP_RAD, CEILING_ATTEMPTS = 0.02, 0.05, 200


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


class Recorder:
    """``on_step`` that integrates ``q += q̇·dt`` and keeps every configuration."""

    def __init__(self, q0: np.ndarray) -> None:
        self.q = q0.copy()
        self.qs = [self.q]

    def __call__(self, qdot: np.ndarray, dt: float) -> np.ndarray:
        self.q = self.q + qdot * dt
        self.qs.append(self.q)
        return self.q


Outcome = tuple[np.ndarray, int, "list[np.ndarray] | None"]
"""(final q, iterations or steps, the joint trajectory of a line method, else None)."""


def plain_line(arm: DartArm, q0: np.ndarray, T: np.ndarray) -> Outcome:
    """The report's method: exact pinv, null-space centering, no limit handling."""
    p = ResolvedRateParams(**LINE_PARAMS)
    path = LinePath(arm.forward(q0), T, p.linear_speed, p.angular_speed)
    mid = 0.5 * (arm.lower + arm.upper)
    W = 1.0 / (0.5 * (arm.upper - arm.lower)) ** 2
    q = q0.copy()
    qs = [q]
    steps = math.ceil(path.duration / p.dt) + p.max_settle_steps
    for k in range(steps):
        t = k * p.dt
        e = pose_error(arm.forward(q), path.pose(t))
        V = path.twist(t) + p.feedback_gain * e
        J = arm.jacobian(q)
        Jp = np.linalg.pinv(J)
        q = q + (Jp @ V + (np.eye(q.size) - Jp @ J) @ (p.nullspace_gain * W * (mid - q))) * p.dt
        qs.append(q)
        if np.any(q < arm.lower) or np.any(q > arm.upper):
            return q, k + 1, qs
        if t > path.duration and np.linalg.norm(e[:3]) < 1e-4 and np.linalg.norm(e[3:]) < 1e-3:
            return q, k + 1, qs
    return q, steps, qs


def our_line(arm: DartArm, q0: np.ndarray, T: np.ndarray, q_goal=None, barrier=False) -> Outcome:  # type: ignore[no-untyped-def]
    p = ResolvedRateParams(**LINE_PARAMS, limit_barrier=barrier)
    path = LinePath(arm.forward(q0), T, p.linear_speed, p.angular_speed)
    rec = Recorder(q0)
    try:
        r = follow_path(arm, q0, path, p, on_step=rec, q_goal=q_goal)
    except Exception:
        return q0, 0, rec.qs
    return r.q, r.steps, rec.qs


def our_line_barrier(arm: DartArm, q0: np.ndarray, T: np.ndarray) -> Outcome:
    return our_line(arm, q0, T, barrier=True)


def our_line_posture(arm: DartArm, q0: np.ndarray, T: np.ndarray) -> Outcome:
    ik = solve_ik(arm, T, q0, IKParams(clear_margin=0.0))
    q, steps, qs = our_line(arm, q0, T, q_goal=ik.q if ik.success else None)
    return q, steps + ik.iterations, qs


#: The dense chain search of the ``--dense-ceiling`` row: small steps, a wide beam, no margin.
DENSE = RedundancyParams(branches=4, beam_width=100, null_step=0.1, merge_distance=0.02,
                         position_step=0.02, rotation_step=0.06, limit_margin=0.0,
                         max_trace_length=40.0, trace_step=0.1)


def our_planned_line(arm: DartArm, q0: np.ndarray, T: np.ndarray,
                     redundancy: RedundancyParams | None = None) -> Outcome:
    p = ResolvedRateParams(**LINE_PARAMS)
    path = LinePath(arm.forward(q0), T, p.linear_speed, p.angular_speed)
    rec = Recorder(q0)
    try:
        planned = plan_path(arm, q0, path, redundancy or RedundancyParams())
        r = follow_path(arm, q0, planned.path, p, on_step=rec, posture=planned.posture)
    except Exception:
        return q0, 0, rec.qs
    return r.q, r.steps, rec.qs


def goal_selection(arm: DartArm, q0: np.ndarray, T: np.ndarray) -> Outcome:
    r = solve_ik(arm, T, q0, IKParams(clear_margin=0.0))
    return r.q, r.iterations, None


def line_ceiling(arm: DartArm, q0: np.ndarray, T: np.ndarray) -> Outcome:
    """Does every waypoint of the line have an IK solution inside the ranges? (q: the last one found)"""
    path = LinePath(arm.forward(q0), T, 1.0, 1.0)
    m = max(1, math.ceil(max(path.distance / CEILING_STEP_M, path.angle / CEILING_STEP_RAD)))
    params = IKParams(clear_margin=0.0, max_attempts=CEILING_ATTEMPTS)
    q, its = q0, 0
    for k in range(m + 1):
        W = path.pose(path.duration * k / m)
        r = solve_ik(arm, W, q, params, rng=k)
        its += r.iterations
        if not r.success:
            return q0, its, None  # q0 is not at T: counted as not reached
        q = r.q
    return q, its, None


class PositionOnly:
    """The arm as a model whose orientation never errs: goal selection then solves for position only.

    ``forward`` keeps the position and reports a fixed rotation (the goal's), and the
    Jacobian's angular rows are zero, so :func:`solve_ik` (its restarts, limit handling and
    capped steps) looks for any orientation.
    """

    def __init__(self, arm: DartArm, R_fixed: np.ndarray) -> None:
        self.arm, self.R = arm, R_fixed
        for name in ("n_dofs", "joint_names", "lower", "upper", "velocity_limits", "frame_name"):
            setattr(self, name, getattr(arm, name))

    def forward(self, q: np.ndarray) -> np.ndarray:
        T = self.arm.forward(q).copy()
        T[:3, :3] = self.R
        return T

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        J = self.arm.jacobian(q).copy()
        J[3:] = 0.0
        return J


def position_ceiling(arm: DartArm, q0: np.ndarray, T: np.ndarray) -> Outcome:
    """Is every waypoint's *position* reachable (any orientation)? Then goal selection for ``T``.

    An upper bound for any method that keeps the position on the straight line, whatever
    it does with the orientation on the way (on the LWA-4D, lines through the ball of
    0.104 m around the shoulder fail here: see :data:`LWA4D_SHOULDER_BALL_M`).
    """
    path = LinePath(arm.forward(q0), T, 1.0, 1.0)
    m = max(1, math.ceil(path.distance / CEILING_STEP_M))
    model = PositionOnly(arm, T[:3, :3])
    params = IKParams(clear_margin=0.0, max_attempts=CEILING_ATTEMPTS)
    q, its = q0, 0
    for k in range(m + 1):
        W = T.copy()
        W[:3, 3] = path.pose(path.duration * k / m)[:3, 3]
        r = solve_ik(model, W, q, params, rng=k)
        its += r.iterations
        if not r.success:
            return q0, its, None
        q = r.q
    q_goal, n, _ = goal_selection(arm, q, T)
    return q_goal, its + n, None


#: No LWA-4D configuration puts the TCP closer than this to the shoulder (the point where
#: joints 1-3 meet, 0.24 m above the base): the elbow's range (±123.8°) keeps the wrist
#: point (joints 6/7) at least sqrt(a² + b² − 2ab·cos 56.2°) = 0.3067 m from the shoulder
#: (upper arm a = 0.328 m, forearm b = 0.323 m), and the TCP is 0.2024 m from the wrist point.
LWA4D_SHOULDER_BALL_M = 0.3067 - 0.2024


def dart_ik(attempts: int):  # type: ignore[no-untyped-def]
    import dartpy as dart

    def run(arm: DartArm, q0: np.ndarray, T: np.ndarray) -> Outcome:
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
                return q, a + 1, None
        return q, attempts, None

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

    def run(arm: DartArm, q0: np.ndarray, T: np.ndarray) -> Outcome:
        init = np.zeros(len(chain.links))
        init[idx] = q0
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            sol = chain.inverse_kinematics(T[:3, 3], T[:3, :3], orientation_mode="all", initial_position=init)
        return np.asarray(sol)[idx], 1, None

    return run


def rtb_solver(spec: ArmSpec, arm: DartArm, searches: int):  # type: ignore[no-untyped-def]
    import roboticstoolbox as rtb
    from roboticstoolbox.models.URDF.URDFRobot import URDF_file

    elinks, name, _ = URDF_file(strip_geometry(spec.urdf))
    ets = rtb.Robot(elinks, name=name).ets(end=spec.tip)

    def run(arm: DartArm, q0: np.ndarray, T: np.ndarray) -> Outcome:
        s = ets.ik_LM(T, q0=q0, ilimit=30, slimit=searches, tol=1e-8, joint_limits=True)
        return np.asarray(s.q, dtype=float), int(s.iterations), None

    return run


# ----------------------------------------------------------------------------- main
def max_line_deviation(arm: DartArm, qs: list[np.ndarray], T0: np.ndarray, T: np.ndarray) -> tuple[float, float]:
    """The worst (position m, orientation rad) deviation from the line over a joint trajectory."""
    frames = np.array([arm.forward(q) for q in qs])
    dev = line_deviation(T0, T, frames, LINE_POS_TOL, LINE_ROT_TOL)
    return float(dev.position_m.max()), float(dev.orientation_rad.max())


def bench_arm(spec: ArmSpec, n: int, seed: int, only: set[str] | None,  # type: ignore[type-arg]
              dense: bool = False) -> list[dict]:
    arm = load_arm(spec.urdf, base_link=spec.base, tip_link=spec.tip,
                   package_dirs=spec.package_dirs, locked_joints=spec.lock)
    rng = np.random.default_rng(seed)
    targets = [arm.forward(rng.uniform(arm.lower, arm.upper)).copy() for _ in range(n)]
    q0 = 0.5 * (arm.lower + arm.upper) if spec.start_deg is None else np.radians(spec.start_deg)
    T0 = arm.forward(q0).copy()
    methods = {
        "ceiling, position only (any orientation)": position_ceiling,
        "ceiling (every waypoint has IK)": line_ceiling,
        "our planned line": our_planned_line,
        "our line": our_line,
        "plain line (report)": plain_line,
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
    per_target: dict[str, list[bool]] = {}
    if dense:
        # a lower bound of the lines with a chain: ours found one, or the dense search
        # does (tried only where every waypoint has IK; elsewhere no chain exists)
        def dense_chain(arm: DartArm, q0: np.ndarray, T: np.ndarray) -> Outcome:
            i = next(k for k, t in enumerate(targets) if t is T)
            if not per_target["ceiling (every waypoint has IK)"][i]:
                return q0, 0, None
            if per_target["our planned line"][i]:
                return per_target_q[i], 0, None
            return our_planned_line(arm, q0, T, DENSE)

        methods["chain found (ours or dense search)"] = dense_chain
        only = None if only is None else only | {"ceiling", "our planned line", "chain found"}
    per_target_q: list[np.ndarray] = []
    for label, fn in methods.items():
        if only and not any(o in label for o in only):
            continue
        flags: list[bool] = []
        qs_final: list[np.ndarray] = []
        ok = got_there = off_line = 0
        times, iters, pos_devs, rot_devs = [], [], [], []
        for T in targets:
            arm.set_positions(q0)
            t0 = time.process_time()
            q, it, qs = fn(arm, q0.copy(), T)
            times.append(time.process_time() - t0)
            iters.append(it)
            hit = reached(arm, np.asarray(q, dtype=float), T)
            got_there += hit
            if qs is not None and hit:
                dp, dr = max_line_deviation(arm, qs, T0, T)
                pos_devs.append(dp)
                rot_devs.append(dr)
                if dp > LINE_POS_TOL or dr > LINE_ROT_TOL:
                    off_line += 1
                    hit = False
            ok += hit
            flags.append(bool(hit))
            qs_final.append(np.asarray(q, dtype=float))
        per_target[label] = flags
        if label == "our planned line":
            per_target_q[:] = qs_final
        ms = np.array(times) * 1e3
        line = bool(pos_devs)
        rows.append(dict(
            arm=spec.name, solver=label, n=n, success_rate=ok / n, reached_rate=got_there / n,
            left_line=off_line if line else None,
            median_line_dev_mm=float(np.median(pos_devs)) * 1e3 if line else None,
            max_line_dev_mm=float(np.max(pos_devs)) * 1e3 if line else None,
            max_line_dev_rad=float(np.max(rot_devs)) if line else None,
            median_ms=float(np.median(ms)), p95_ms=float(np.percentile(ms, 95)),
            median_iterations=float(np.median(iters)),
        ))
        print(f"  {spec.name:6s} {label:32s} {100 * ok / n:6.1f} %  {rows[-1]['median_ms']:8.2f} ms CPU  "
              f"{json.dumps(rows[-1])}", file=sys.stderr, flush=True)
    return rows


def _cell(value: float | None, fmt: str) -> str:
    return "–" if value is None else format(value, fmt)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--urdf", type=Path)
    ap.add_argument("--base")
    ap.add_argument("--tip", default="tcp")
    ap.add_argument("--package-dir", action="append", default=[], metavar="NAME=DIR")
    ap.add_argument("--lock", nargs="*", default=[], metavar="JOINT")
    ap.add_argument("--arm", choices=("lwa4d", "panda"), help="only this one of the default arms")
    ap.add_argument("--mid-start", action="store_true",
                    help="start the LWA-4D at mid-range too (its singular straight-up pose) instead of its home pose")
    ap.add_argument("--n", type=int, default=500)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--only", nargs="*", help="run only the solvers whose label contains one of these")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--dense-ceiling", action="store_true",
                    help="add the row: lines with a chain found by ours or a dense search (slow)")
    a = ap.parse_args(argv)
    if a.urdf is not None:
        pkgs = dict(item.split("=", 1) for item in a.package_dir)
        arms = [ArmSpec(a.urdf.stem, a.urdf.resolve(), a.base, a.tip,
                        {k: str(Path(v).resolve()) for k, v in pkgs.items()}, tuple(a.lock))]
    else:
        arms = [spec for spec in default_arms() if a.arm is None or spec.name == a.arm]
        if a.mid_start:
            for spec in arms:
                if spec.start_deg is not None:
                    spec.name, spec.start_deg = f"{spec.name}, mid-range start", None
    rows = [r for spec in arms
            for r in bench_arm(spec, a.n, a.seed, set(a.only) if a.only else None, a.dense_ceiling)]
    info = machine.describe()
    if a.json:
        print(json.dumps([{**r, "machine": info} for r in rows], indent=1))
        return 0
    print(machine.summary(info))
    print()
    print("| arm | solver | success % | reached % | left the line | line dev. median / max mm "
          "| max rad | median ms | p95 ms | median iterations |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['arm']} | {r['solver']} | {100 * r['success_rate']:.1f} | {100 * r['reached_rate']:.1f} "
              f"| {_cell(r['left_line'], 'd')} | {_cell(r['median_line_dev_mm'], '.3f')} / "
              f"{_cell(r['max_line_dev_mm'], '.3f')} | {_cell(r['max_line_dev_rad'], '.4f')} "
              f"| {r['median_ms']:.2f} | {r['p95_ms']:.2f} | {r['median_iterations']:.0f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
