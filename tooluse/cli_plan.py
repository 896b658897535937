"""The symbolic commands of ``tooluse``: plan (a scene, or plain PDDL files), validate, check;
with the helpers they share with ``run`` (planner limits and progress, reading inputs, JSON out)."""

from __future__ import annotations

import argparse
import json
import sys
import time
from typing import Any

from tooluse.cli_options import error_line
from tooluse.errors import InputError
from tooluse.files import check_output_file, write_text

__all__ = ["cmd_plan", "cmd_validate", "cmd_check", "planner_limits", "read_input", "emit_json"]


def planner_limits(args: argparse.Namespace) -> dict[str, Any]:
    """Keyword arguments for tooluse.planning.plan from the command line."""
    for name in ("time_limit", "memory_limit"):
        value = getattr(args, name, None)
        if value is not None and not value > 0:
            raise InputError(f"--{name.replace('_', '-')}: expected a positive number, got {value}")
    return {
        "config": args.config,
        "time_limit": args.time_limit,
        "memory_limit": args.memory_limit,
        "progress": plan_progress(),
    }


def read_input(path: str, what: str) -> str:
    from tooluse.planning.api import read_text

    try:
        return read_text(path)
    except InputError as exc:
        raise InputError(f"{path}: cannot read {what}: {getattr(exc, 'reason', exc)}") from None


def emit_json(data: dict[str, Any]) -> None:
    print(json.dumps(data, indent=2))


def cmd_plan(args: argparse.Namespace) -> int:
    from tooluse import planning

    check_plan_outputs(args)  # fail before planning
    if args.domain or args.problem:
        if not (args.domain and args.problem) or args.world:
            raise InputError("plain PDDL mode needs both --domain and --problem, and no scene file")
        for path in (args.domain, args.problem):
            read_input(path, "PDDL file")  # a missing file is one line naming it
        task, result = planning.solve_files(
            args.domain, args.problem, search=args.search, heuristic=args.heuristic, **planner_limits(args)
        )
        print_stats(args, result)
        if args.graph:
            draw_graph(task, result.actions, args.graph)
        text = planning.write_plan(result.actions)
        if args.output:
            write_text(args.output, text)
        if args.json:
            emit_json({"plan": [op.name for op in result.actions], "cost": result.cost, "stats": result.summary()})
        elif not args.output:
            sys.stdout.write(text)
        return 0
    if not args.world:
        raise InputError("plan needs a scene file, or --domain and --problem")
    from tooluse.execution import plan_scene
    from tooluse.scene import load_scene

    scene = load_scene(args.world)
    if args.refine:
        return refine_plan(args, scene)
    planned = plan_scene(scene, args.goal, search=args.search, heuristic=args.heuristic, **planner_limits(args))
    print_stats(args, planned.plan)
    if args.graph:
        draw_graph(planned.task, planned.plan.actions, args.graph)
    if args.problem_out:
        write_text(args.problem_out, planning.write_problem(planned.problem))
    if args.output:
        write_text(args.output, planning.write_plan(planned.plan.actions))
    if args.json:
        emit_json(
            {
                "goal": planned.goal,
                "initial_facts": sorted(planning.format_atom(a) for a in planned.init_facts),
                "plan": [op.name for op in planned.plan.actions],
                "cost": planned.plan.cost,
                "planning_time_s": planned.planning_time_s,
                "stats": planned.plan.summary(),
            }
        )
    elif not args.output:  # as in plain PDDL mode: -o writes the file instead of stdout
        sys.stdout.write(planning.write_plan(planned.plan.actions))
    return 0


def refine_plan(args: argparse.Namespace, scene: Any) -> int:
    """``plan --refine``: the refined plan, each action with its motion time (or ``--json``)."""
    from tooluse.execution import RunOptions, refine_scene

    if args.graph or args.problem_out:
        raise InputError("--refine: --graph and --problem-out go without --refine")
    limits = planner_limits(args)
    options = RunOptions(search=args.search, heuristic=args.heuristic, config=limits["config"],
                         time_limit=limits["time_limit"], memory_limit=limits["memory_limit"])
    report = refine_scene(scene, args.goal, options)
    actions = report.refinement["actions"]
    if args.output:
        write_text(args.output, "".join(f"{a['action']}\n" for a in actions) + f"; cost = {len(actions)} (unit cost)\n")
    if args.json:
        emit_json({"goal": report.goal, "plan": [a["action"] for a in actions], "initial_plan": report.plan,
                   "planning_time_s": report.planning_time_s, "refinement": report.refinement,
                   "knowledge": report.knowledge, "replans": report.replans})
        return 0
    if not args.output:
        width = max((len(a["action"]) for a in actions), default=0)
        for a in actions:
            sys.stdout.write(f"{a['action']:<{width}}  ; {a['motion_time_s']:.2f} s\n")
        total = sum(a["motion_time_s"] for a in actions)
        r = report.refinement
        sys.stdout.write(f"; {len(actions)} actions, {total:.2f} s of motion; refined in {r['time_s']:.2f} s, "
                         f"{r['rounds']} round(s), {len(report.knowledge)} fact(s) learnt\n")
    return 0


def check_plan_outputs(args: argparse.Namespace) -> None:
    """-o, --problem-out and --graph name files in existing, writable folders (exit 2 otherwise)."""
    if args.graph:
        from tooluse.viz.plan_graph import check_graph_path

        check_graph_path(args.graph)
    for option, path in (("-o", args.output), ("--problem-out", args.problem_out), ("--graph", args.graph)):
        if path:
            check_output_file(path, option)


def plan_progress() -> Any:
    """A progress callback for the planner: expanded states on stderr, at most twice a second."""
    last = [time.perf_counter()]

    def progress(expanded: int, generated: int) -> None:
        now = time.perf_counter()
        if now - last[0] >= 0.5:
            last[0] = now
            print(f"planning: {expanded} states expanded, {generated} generated", file=sys.stderr, flush=True)

    return progress


def print_stats(args: argparse.Namespace, plan: Any) -> None:
    if getattr(args, "stats", False):
        summary = plan.summary()
        summary.pop("plan", None)
        print("stats: " + json.dumps(summary), file=sys.stderr)


def draw_graph(task: Any, actions: Any, path: str) -> None:
    from tooluse.viz.plan_graph import draw_plan_graph, plan_graph

    draw_plan_graph(plan_graph(task, actions), path)
    print(f"graph: {path}", file=sys.stderr)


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
        emit_json({"scene": str(scene.file), "facts": facts, "contacts": [vars(c) for c in contacts]})
    else:
        print(f"{scene.file}: {len(scene.screws)} screws, {len(scene.holes)} holes, {len(scene.tools)} tools"
              + (f", {len(scene.fixtures)} fixtures" if scene.fixtures else ""))
        for f in facts:
            print(f"  {f}")
        for c in contacts:
            print(f"  contact at home pose: {c.body_a} - {c.body_b} ({c.depth:.4f} m)")
    return 0 if not contacts else 1


def cmd_validate(args: argparse.Namespace) -> int:
    from tooluse import planning

    domain = planning.parse_domain(read_input(args.domain, "domain"), args.domain)
    problem = planning.parse_problem(read_input(args.problem, "problem"), args.problem, domain)
    steps = planning.read_plan(read_input(args.plan, "plan"), args.plan)
    task = planning.ground(domain, problem)
    result = planning.validate_plan(task, steps)
    if result.valid:
        print(f"{args.plan}: valid plan, {len(steps)} steps")
        return 0
    print(error_line(f"{args.plan}: invalid plan: {result.reason}"))
    return 1

