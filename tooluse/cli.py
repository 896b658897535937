"""The ``tooluse`` command: plan | run | check | validate.

The only place that configures logging and prints. Exit codes: 0 success,
1 execution failed, 2 bad input, 3 no plan exists, 4 a limit was reached.
A user error prints one line on stderr (``tooluse: error: ...``), never a traceback.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
import time
from pathlib import Path
from typing import Any

from tooluse import __version__
from tooluse.errors import InputError, ToolUseError

__all__ = ["main", "build_parser"]

log = logging.getLogger("tooluse")


def _add_world_plan_args(p: argparse.ArgumentParser) -> None:
    from tooluse.planning import HEURISTICS, SEARCHES

    p.add_argument("--search", default="gbfs", choices=sorted(SEARCHES), help="search algorithm")
    p.add_argument("--heuristic", default="hff", choices=sorted(HEURISTICS), help="heuristic")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="tooluse", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"tooluse {__version__}")
    parser.add_argument("-v", "--verbose", action="count", default=0, help="more log output")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("plan", help="perceive a scene and plan (dry run), or plan plain PDDL files")
    p.add_argument("world", nargs="?", help="scene file (TOML)")
    p.add_argument("--goal", help='goal formula, e.g. "(screwed screw1 hole1)"; default: the scene\'s')
    p.add_argument("--problem-out", metavar="P.pddl", help="also write the PDDL problem file")
    p.add_argument("--domain", help="PDDL domain file (plain PDDL mode, with --problem)")
    p.add_argument("--problem", help="PDDL problem file (plain PDDL mode, with --domain)")
    p.add_argument("-o", "--output", metavar="PLANFILE", help="write the plan here instead of stdout")
    p.add_argument("--time-limit", type=float, metavar="S", help="search time limit in seconds")
    p.add_argument("--json", action="store_true", help="machine-readable output")
    _add_world_plan_args(p)

    p = sub.add_parser("run", help="plan and execute in DART, write a report")
    p.add_argument("world", help="scene file (TOML)")
    p.add_argument("--goal", help="goal formula; default: the scene's")
    p.add_argument("--out", metavar="DIR", help="output folder (default runs/<timestamp>)")
    p.add_argument("--json", action="store_true", help="print the report as JSON")

    p = sub.add_parser("check", help="load a scene, build its DART world, print the perceived facts")
    p.add_argument("world", help="scene file (TOML)")
    p.add_argument("--json", action="store_true")

    p = sub.add_parser("validate", help="check an IPC plan file against a PDDL domain and problem")
    p.add_argument("domain")
    p.add_argument("problem")
    p.add_argument("plan")
    return parser


def _read(path: str, what: str) -> str:
    try:
        return Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise InputError(f"{path}: cannot read {what}: {exc.strerror or exc}") from None


def _emit(data: dict[str, Any]) -> None:
    print(json.dumps(data, indent=2))


def cmd_plan(args: argparse.Namespace) -> int:
    from tooluse import planning

    if args.domain or args.problem:
        if not (args.domain and args.problem) or args.world:
            raise InputError("plain PDDL mode needs both --domain and --problem, and no scene file")
        domain = planning.parse_domain(_read(args.domain, "domain"), args.domain)
        problem = planning.parse_problem(_read(args.problem, "problem"), args.problem, domain)
        task = planning.ground(domain, problem)
        result = planning.plan(task, search=args.search, heuristic=args.heuristic, time_limit=args.time_limit)
        text = planning.write_plan(result.actions)
        if args.output:
            Path(args.output).write_text(text, encoding="utf-8")
        if args.json:
            _emit({"plan": [op.name for op in result.actions], "cost": result.cost, "stats": _stats(result)})
        elif not args.output:
            sys.stdout.write(text)
        return 0
    if not args.world:
        raise InputError("plan needs a scene file, or --domain and --problem")
    from tooluse.execution import plan_scene
    from tooluse.scene import load_scene

    scene = load_scene(args.world)
    planned = plan_scene(scene, args.goal, search=args.search, heuristic=args.heuristic)
    if args.problem_out:
        Path(args.problem_out).write_text(planning.write_problem(planned.problem), encoding="utf-8")
    if args.output:
        Path(args.output).write_text(planning.write_plan(planned.plan.actions), encoding="utf-8")
    if args.json:
        _emit(
            {
                "goal": planned.goal,
                "initial_facts": sorted(planning.format_atom(a) for a in planned.init_facts),
                "plan": [op.name for op in planned.plan.actions],
                "cost": planned.plan.cost,
                "planning_time_s": planned.planning_time_s,
                "stats": _stats(planned.plan),
            }
        )
    else:
        sys.stdout.write(planning.write_plan(planned.plan.actions))
    return 0


def _stats(plan: Any) -> dict[str, Any]:
    stats = getattr(plan, "stats", None)
    if stats is None:
        return {}
    if isinstance(stats, dict):
        return dict(stats)
    return {k: v for k, v in vars(stats).items() if not k.startswith("_")} if hasattr(stats, "__dict__") else dict(stats._asdict())


def cmd_run(args: argparse.Namespace) -> int:
    from tooluse.execution import run_scene
    from tooluse.scene import load_scene

    scene = load_scene(args.world)
    out = Path(args.out) if args.out else Path("runs") / time.strftime("%Y%m%d-%H%M%S")

    def progress(i: int, n: int, action: str, sim_time: float) -> None:
        if not args.json:
            print(f"[{i}/{n}] {action}  (sim t = {sim_time:.2f} s)", file=sys.stderr, flush=True)

    try:
        report = run_scene(scene, args.goal, out, progress=progress)
    except ToolUseError:
        print(f"tooluse: report written to {out / 'report.json'}", file=sys.stderr)
        raise
    if args.json:
        _emit(report.to_dict())
    else:
        m = report.metrics
        depth = ", ".join(f"{k} {v * 1000:.2f} mm" for k, v in m.screw_depth_m.items() if v is not None)
        print(f"success: {report.success}; {len(report.plan)} actions")
        print(
            f"simulated {report.sim_time_s:.1f} s in {report.wall_time_s:.1f} s wall "
            f"(real-time factor {m.real_time_factor:.1f}x); ratchet strokes {m.ratchet_strokes}; "
            f"screw depth {depth or '-'}; collisions {m.collisions}; "
            f"joint-limit violations {m.joint_limit_violations}"
        )
        print(f"report: {out / 'report.json'}  trajectory: {out / 'trajectory.npz'}  summary: {out / 'summary.png'}")
    return 0 if report.success else 1


def cmd_check(args: argparse.Namespace) -> int:
    from tooluse import planning
    from tooluse.perception import perceive
    from tooluse.scene import load_scene
    from tooluse.sim import SimWorld

    scene = load_scene(args.world)
    world = SimWorld(scene)
    facts = sorted(planning.format_atom(a) for a in perceive(world.snapshot(), scene))
    contacts = world.collisions_now()
    if args.json:
        _emit({"scene": str(scene.file), "facts": facts, "contacts": [vars(c) for c in contacts]})
    else:
        print(f"{scene.file}: {len(scene.screws)} screws, {len(scene.holes)} holes, {len(scene.tools)} tools")
        for f in facts:
            print(f"  {f}")
        for c in contacts:
            print(f"  contact at home pose: {c.body_a} - {c.body_b} ({c.depth:.4f} m)")
    return 0 if not contacts else 1


def cmd_validate(args: argparse.Namespace) -> int:
    from tooluse import planning

    domain = planning.parse_domain(_read(args.domain, "domain"), args.domain)
    problem = planning.parse_problem(_read(args.problem, "problem"), args.problem, domain)
    steps = planning.read_plan(_read(args.plan, "plan"), args.plan)
    task = planning.ground(domain, problem)
    result = planning.validate_plan(task, steps)
    if result.valid:
        print(f"{args.plan}: valid plan, {len(steps)} steps")
        return 0
    print(f"{args.plan}: invalid plan: {result.reason}")
    return 1


COMMANDS = {"plan": cmd_plan, "run": cmd_run, "check": cmd_check, "validate": cmd_validate}


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    logging.basicConfig(
        level=logging.WARNING - 10 * min(args.verbose, 2),
        format="%(levelname)s %(name)s: %(message)s",
    )
    try:
        return COMMANDS[args.command](args)
    except ToolUseError as exc:
        print(f"tooluse: error: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print("tooluse: interrupted", file=sys.stderr)
        return 130
