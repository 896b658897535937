"""The ``tooluse`` command: plan | run | check | validate | render | view | batch.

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
from tooluse.cli_options import OneLineParser, error_line, nonnegative_int, positive_float, seed
from tooluse.errors import InputError, ToolUseError
from tooluse.files import check_output_file, write_text
from tooluse.interrupts import install as install_interrupt_handlers

__all__ = ["main", "build_parser"]

log = logging.getLogger("tooluse")


def _add_world_plan_args(p: argparse.ArgumentParser, time_limit: bool = True) -> None:
    from tooluse.planning import CONFIGS, HEURISTICS, SEARCHES

    p.add_argument("--search", choices=sorted(SEARCHES), help="search algorithm (default: lama-first's)")
    p.add_argument("--heuristic", choices=sorted(HEURISTICS), help="heuristic (default: lama-first's)")
    p.add_argument("--config", choices=sorted(CONFIGS), help="a named planner configuration (default lama-first; replaces --search/--heuristic)")
    if time_limit:
        p.add_argument("--time-limit", type=positive_float, metavar="S", help="planner time limit in seconds (exit 4 when reached)")
    p.add_argument("--memory-limit", type=positive_float, metavar="MIB", help="planner memory limit in MiB (exit 4 when reached)")


def _planner_limits(args: argparse.Namespace) -> dict[str, Any]:
    """Keyword arguments for tooluse.planning.plan from the command line."""
    for name in ("time_limit", "memory_limit"):
        value = getattr(args, name, None)
        if value is not None and not value > 0:
            raise InputError(f"--{name.replace('_', '-')}: expected a positive number, got {value}")
    return {
        "config": args.config,
        "time_limit": args.time_limit,
        "memory_limit": args.memory_limit,
        "progress": _plan_progress(),
    }


def _add_video_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--fps", type=float, default=10.0, help="frames per second of video (default 10)")
    p.add_argument("--size", default="640x480", metavar="WxH", help="frame size in pixels (default 640x480)")
    p.add_argument("--speed", type=float, metavar="X",
                   help="simulated seconds per video second (default: real time, or faster so the video lasts 8 s)")


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(prog="tooluse", description=__doc__.splitlines()[0])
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
    p.add_argument("--stats", action="store_true", help="print search statistics on stderr")
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.add_argument("--graph", metavar="FILE", help="also draw the plan's causal-link graph (.svg or .png)")
    _add_world_plan_args(p)

    p = sub.add_parser("run", help="plan and execute in DART, write a report")
    p.add_argument("world", help="scene file (TOML)")
    p.add_argument("--goal", help="goal formula; default: the scene's")
    p.add_argument("--plan", metavar="PLANFILE",
                   help="execute this IPC plan (e.g. from `tooluse plan -o`) instead of planning; it is "
                   "validated against the perceived state first (exit 2 if it does not apply or reach the goal); "
                   "replans after a fault or failure use the planner")
    p.add_argument("--out", metavar="DIR", help="output folder (default: a new runs/<YYYYmmdd-HHMMSS>); "
                   "only its last folder is created")
    p.add_argument("--overwrite", action="store_true",
                   help="replace an earlier run in --out (without it, a folder holding one is refused)")
    p.add_argument("--json", action="store_true", help="print the report as JSON")
    p.add_argument(
        "--fault",
        action="append",
        default=[],
        metavar="KIND@N[:ARGS]",
        help="inject a fault before the N-th action (repeatable): displace@N:OBJ:DX,DY,DZ|random, "
        "drop@N, move-block@N:BLOCK:DX,DY,DZ, slip@N:METRES, block@N:PLACE",
    )
    p.add_argument("--max-replans", type=nonnegative_int, default=3, metavar="K", help="replans allowed (default 3)")
    p.add_argument(
        "--physics",
        action="store_true",
        help="execute in DART dynamics (gravity, weld grasps, screw joint with friction, contacts)",
    )
    p.add_argument("--seed", type=seed, help="seed for random faults (default: the scene's execution.seed)")
    _add_world_plan_args(p)
    p.add_argument("--video", action="store_true", help="also write an animation of the run (OUT/run.gif)")
    p.add_argument("--video-format", choices=["gif", "mp4"], default="gif", help="mp4 needs ffmpeg on PATH")
    _add_video_args(p)

    p = sub.add_parser("render", help="write the animation of a finished run (RUN_DIR/run.gif)")
    p.add_argument("run_dir", metavar="RUN_DIR", help="the --out folder of `tooluse run`")
    p.add_argument("--out", metavar="FILE", help="output file, .gif or .mp4 (default RUN_DIR/run.gif)")
    p.add_argument("--scene", metavar="WORLD", help="scene file (default: the report's)")
    p.add_argument("--graph", metavar="FILE", help="also draw the run's plan and replans as a graph (.svg or .png)")
    _add_video_args(p)

    p = sub.add_parser("view", help="replay a finished run in DART's 3-D viewer (needs a display)")
    p.add_argument("run_dir", metavar="RUN_DIR", help="the --out folder of `tooluse run`")
    p.add_argument("--scene", metavar="WORLD", help="scene file (default: the report's)")

    p = sub.add_parser("check", help="load a scene, build its DART world, print the perceived facts")
    p.add_argument("world", help="scene file (TOML)")
    p.add_argument("--json", action="store_true")

    p = sub.add_parser("validate", help="check an IPC plan file against a PDDL domain and problem")
    p.add_argument("domain")
    p.add_argument("problem")
    p.add_argument("plan")

    from tooluse.batch import command as batch_command  # argparse only; Ray loads when a batch runs

    batch_command.add_parser(sub)
    return parser


def _read(path: str, what: str) -> str:
    from tooluse.planning.api import read_text

    try:
        return read_text(path)
    except InputError as exc:
        raise InputError(f"{path}: cannot read {what}: {getattr(exc, 'reason', exc)}") from None


def _emit(data: dict[str, Any]) -> None:
    print(json.dumps(data, indent=2))


def cmd_plan(args: argparse.Namespace) -> int:
    from tooluse import planning

    _check_plan_outputs(args)  # fail before planning
    if args.domain or args.problem:
        if not (args.domain and args.problem) or args.world:
            raise InputError("plain PDDL mode needs both --domain and --problem, and no scene file")
        for path in (args.domain, args.problem):
            _read(path, "PDDL file")  # a missing file is one line naming it
        task, result = planning.solve_files(
            args.domain, args.problem, search=args.search, heuristic=args.heuristic, **_planner_limits(args)
        )
        _print_stats(args, result)
        if args.graph:
            _draw_graph(task, result.actions, args.graph)
        text = planning.write_plan(result.actions)
        if args.output:
            write_text(args.output, text)
        if args.json:
            _emit({"plan": [op.name for op in result.actions], "cost": result.cost, "stats": result.summary()})
        elif not args.output:
            sys.stdout.write(text)
        return 0
    if not args.world:
        raise InputError("plan needs a scene file, or --domain and --problem")
    from tooluse.execution import plan_scene
    from tooluse.scene import load_scene

    scene = load_scene(args.world)
    planned = plan_scene(scene, args.goal, search=args.search, heuristic=args.heuristic, **_planner_limits(args))
    _print_stats(args, planned.plan)
    if args.graph:
        _draw_graph(planned.task, planned.plan.actions, args.graph)
    if args.problem_out:
        write_text(args.problem_out, planning.write_problem(planned.problem))
    if args.output:
        write_text(args.output, planning.write_plan(planned.plan.actions))
    if args.json:
        _emit(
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


def _check_plan_outputs(args: argparse.Namespace) -> None:
    """-o, --problem-out and --graph name files in existing, writable folders (exit 2 otherwise)."""
    if args.graph:
        from tooluse.viz.plan_graph import check_graph_path

        check_graph_path(args.graph)
    for option, path in (("-o", args.output), ("--problem-out", args.problem_out), ("--graph", args.graph)):
        if path:
            check_output_file(path, option)


def _plan_progress() -> Any:
    """A progress callback for the planner: expanded states on stderr, at most twice a second."""
    last = [time.perf_counter()]

    def progress(expanded: int, generated: int) -> None:
        now = time.perf_counter()
        if now - last[0] >= 0.5:
            last[0] = now
            print(f"planning: {expanded} states expanded, {generated} generated", file=sys.stderr, flush=True)

    return progress


def _print_stats(args: argparse.Namespace, plan: Any) -> None:
    if getattr(args, "stats", False):
        summary = plan.summary()
        summary.pop("plan", None)
        print("stats: " + json.dumps(summary), file=sys.stderr)


def _draw_graph(task: Any, actions: Any, path: str) -> None:
    from tooluse.viz.plan_graph import draw_plan_graph, plan_graph

    draw_plan_graph(plan_graph(task, actions), path)
    print(f"graph: {path}", file=sys.stderr)


def _video_options(args: argparse.Namespace) -> Any:
    from tooluse.sim.viewer.run_data import parse_size
    from tooluse.viz.render import RenderOptions

    if not 0 < args.fps <= 60:
        raise InputError(f"--fps: expected frames per second in (0, 60], got {args.fps:g}")
    if args.speed is not None and not args.speed > 0:
        raise InputError(f"--speed: expected a positive factor, got {args.speed:g}")
    return RenderOptions(fps=args.fps, size=parse_size(args.size), speed=args.speed)


def _video_request(args: argparse.Namespace, scene: Any) -> Any:
    """``run --video``: the function that writes OUT/run.gif before the report (options checked
    now, before the run); None without --video."""
    if not args.video:
        return None
    from tooluse.viz.render import check_video_path

    options = _video_options(args)
    name = check_video_path(f"run.{args.video_format}").name

    def video(out: Path, arrays: dict[str, Any]) -> str:
        from tooluse.sim.viewer.run_data import RunData

        _render(RunData(out, {}, arrays), out / name, options, scene=scene, quiet=args.json)
        return name

    return video


def _render(run: Any, out: Path, options: Any, scene: Any = None, quiet: bool = False) -> None:
    from tooluse.viz.render import render_run

    shown = [0]

    def progress(i: int, n: int) -> None:
        if not quiet and (i == n or i * 10 // n > shown[0]):
            shown[0] = i * 10 // n
            print(f"render: frame {i}/{n}", file=sys.stderr, flush=True)

    result = render_run(run, out, scene=scene, options=options, progress=progress)
    if not quiet:
        print(f"video: {result.path} ({result.frames} frames, {result.size[0]}x{result.size[1]}, "
              f"{result.fps:g} fps, {result.speed:.3g}x real time; rendered in {result.wall_time_s:.1f} s)",
              file=sys.stderr)


def cmd_render(args: argparse.Namespace) -> int:
    from tooluse.sim.viewer.run_data import load_run
    from tooluse.viz.plan_graph import check_graph_path, draw_plan_graph, run_graph
    from tooluse.viz.render import check_video_path

    options = _video_options(args)
    run_dir = Path(args.run_dir)
    out = check_video_path(Path(args.out) if args.out else run_dir / "run.gif")
    if args.out:
        check_output_file(out, "--out")
    if args.graph:
        check_output_file(check_graph_path(args.graph), "--graph")
    run = load_run(run_dir)
    check_output_file(out, "--out")
    scene = run.load_scene(args.scene)
    if args.graph:
        draw_plan_graph(run_graph(run, scene), args.graph, title=f"{run_dir}: plan and replans (causal links)")
        print(f"graph: {args.graph}", file=sys.stderr)
    _render(run, out, options, scene=scene)
    return 0


def cmd_view(args: argparse.Namespace) -> int:
    from tooluse.sim.viewer.player import display_problem, view_run

    problem = display_problem()
    if problem is not None:
        print(problem, file=sys.stderr)
        return 2
    view_run(args.run_dir, args.scene)
    return 0


def cmd_run(args: argparse.Namespace) -> int:
    from tooluse.execution import RunOptions, parse_fault, run_scene
    from tooluse.execution.outputs import RunFolder
    from tooluse.scene import load_scene

    scene = load_scene(args.world)
    if args.max_replans < 0:
        raise InputError(f"--max-replans: expected a number >= 0, got {args.max_replans}")
    options = RunOptions(
        max_replans=args.max_replans,
        faults=tuple(parse_fault(f, scene) for f in args.fault),
        seed=args.seed,
        physics=args.physics,
        search=args.search,
        heuristic=args.heuristic,
        config=args.config,
        time_limit=args.time_limit,
        memory_limit=args.memory_limit,
        plan_file=args.plan,
    )
    folder = RunFolder(args.out, overwrite=args.overwrite)
    folder.check()  # exit 2 before the run; the folder is made when the run starts
    video = _video_request(args, scene)

    def progress(i: int, n: int, action: str, sim_time: float) -> None:
        if not args.json:
            print(f"[{i}/{n}] {action}  (sim t = {sim_time:.2f} s)", file=sys.stderr, flush=True)

    _RUN_FOLDERS.append(folder)  # main() takes the exit code from its report, once written
    try:
        report = run_scene(scene, args.goal, folder, progress=progress, options=options, video=video)
    except (ToolUseError, KeyboardInterrupt):
        _say_report(folder)
        raise
    _say_report(folder, where=False)  # the summary below says where
    out = folder.path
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
        labels = {"report.json": "report", "trajectory.npz": "trajectory", "summary.png": "summary"}
        print("  ".join(f"{labels.get(name, 'video')}: {out / name}" for name in ["report.json", *report.files[:-1]]))
    return report.exit_code


#: The run folders of this process (one, for `run`): once a report is written, it decides the exit code.
_RUN_FOLDERS: list[Any] = []


def _say_report(folder: Any, where: bool = True) -> None:
    """Once per run, on stderr: the report's notes and where it is, or that none was written."""
    if getattr(folder, "_said", False):
        return
    folder._said = True
    if folder.report is not None:
        for note in folder.report.notes:
            print(f"tooluse: note: {note}", file=sys.stderr)
        if where:
            print(f"tooluse: report written to {folder.path / 'report.json'}", file=sys.stderr)
    elif folder.started:
        print(f"tooluse: no report written in {folder.path}", file=sys.stderr)


def _interrupted(exc: KeyboardInterrupt) -> int:
    """Exit code after an interrupt: the report's if one was written, else 128 + the signal."""
    from tooluse.interrupts import exit_code

    for folder in _RUN_FOLDERS:
        _say_report(folder)
        report = folder.report
        if report is not None:
            if report.error_type == "Interrupted":
                print(f"tooluse: {report.error}", file=sys.stderr)
            else:  # the signal came once the run had ended: its outcome stands
                if report.error:
                    print(f"tooluse: error: {report.error}", file=sys.stderr)
                print(f"tooluse: {exc or 'interrupted'} after the run had ended; exit code {report.exit_code} "
                      f"as in its report", file=sys.stderr)
            return int(report.exit_code)
    print(f"tooluse: interrupted by {exc}" if str(exc) else "tooluse: interrupted", file=sys.stderr)
    return exit_code(exc)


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
        print(f"{scene.file}: {len(scene.screws)} screws, {len(scene.holes)} holes, {len(scene.tools)} tools"
              + (f", {len(scene.fixtures)} fixtures" if scene.fixtures else ""))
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
    print(error_line(f"{args.plan}: invalid plan: {result.reason}"))
    return 1


def cmd_batch(args: argparse.Namespace) -> int:
    from tooluse.batch import command as batch_command

    return batch_command.run(args)


COMMANDS = {"plan": cmd_plan, "run": cmd_run, "check": cmd_check, "validate": cmd_validate,
            "render": cmd_render, "view": cmd_view, "batch": cmd_batch}


def main(argv: list[str] | None = None) -> int:
    """The ``tooluse`` command. SIGINT, SIGTERM and SIGHUP end it with a report (for ``run``)
    and exit code 128 + the signal, or the report's code if it was written before the signal."""
    disarm = install_interrupt_handlers()
    try:
        code = _main(argv)
        _flush(sys.stdout)  # a pipe may block: while a signal can still end the process
    except KeyboardInterrupt as exc:  # this handler cannot be interrupted: only the first signal raises
        code = _interrupted(exc)
    disarm()
    return code


def _flush(stream: Any) -> None:
    try:
        stream.flush()
    except (BrokenPipeError, ValueError):  # closed early, or already closed
        pass


def _main(argv: list[str] | None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except InputError as exc:  # OneLineParser: one line, exit 2
        print(f"tooluse: error: {exc}", file=sys.stderr)
        return exc.exit_code
    logging.basicConfig(
        level=logging.WARNING - 10 * min(args.verbose, 2),
        format="%(levelname)s %(name)s: %(message)s",
    )
    try:
        return COMMANDS[args.command](args)
    except ToolUseError as exc:
        print(f"tooluse: error: {error_line(str(exc))}", file=sys.stderr)
        return exc.exit_code
    except BrokenPipeError:  # stdout closed early (e.g. piped into head)
        sys.stderr.close()
        return 141
