"""The execution commands of ``tooluse``: run, render, view; and what an interrupt prints
(a run's report decides the exit code once it is written)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from tooluse.cli_plan import emit_json
from tooluse.errors import InputError, ToolUseError
from tooluse.files import check_output_file

__all__ = ["cmd_run", "cmd_render", "cmd_view", "interrupted_exit_code"]


def video_options(args: argparse.Namespace) -> Any:
    from tooluse.sim.viewer.run_data import parse_size
    from tooluse.viz.render import RenderOptions

    if not 0 < args.fps <= 60:
        raise InputError(f"--fps: expected frames per second in (0, 60], got {args.fps:g}")
    if args.speed is not None and not args.speed > 0:
        raise InputError(f"--speed: expected a positive factor, got {args.speed:g}")
    return RenderOptions(fps=args.fps, size=parse_size(args.size), speed=args.speed)


def video_request(args: argparse.Namespace, scene: Any) -> Any:
    """``run --video``: the function that writes OUT/run.gif before the report (options checked
    now, before the run); None without --video."""
    if not args.video:
        return None
    from tooluse.viz.render import check_video_path

    options = video_options(args)
    name = check_video_path(f"run.{args.video_format}").name

    def video(out: Path, arrays: dict[str, Any]) -> str:
        from tooluse.sim.viewer.run_data import RunData

        render(RunData(out, {}, arrays), out / name, options, scene=scene, quiet=args.json)
        return name

    return video


def render(run: Any, out: Path, options: Any, scene: Any = None, quiet: bool = False) -> None:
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

    options = video_options(args)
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
    render(run, out, options, scene=scene)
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
    video = video_request(args, scene)

    def progress(i: int, n: int, action: str, sim_time: float) -> None:
        if not args.json:
            print(f"[{i}/{n}] {action}  (sim t = {sim_time:.2f} s)", file=sys.stderr, flush=True)

    RUN_FOLDERS.append(folder)  # main() takes the exit code from its report, once written
    try:
        report = run_scene(scene, args.goal, folder, progress=progress, options=options, video=video)
    except (ToolUseError, KeyboardInterrupt):
        say_report(folder)
        raise
    say_report(folder, where=False)  # the summary below says where
    out = folder.path
    if args.json:
        emit_json(report.to_dict())
    else:
        m = report.metrics
        depth = ", ".join(f"{k} {v * 1000:.2f} mm" for k, v in m.screw_depth_m.items() if v is not None)
        replans = f", {len(report.replans)} replan(s)" if report.replans else ""
        print(f"success: {report.success}; {len(report.steps)} actions executed{replans}")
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
RUN_FOLDERS: list[Any] = []


def say_report(folder: Any, where: bool = True) -> None:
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


def interrupted_exit_code(exc: KeyboardInterrupt) -> int:
    """Exit code after an interrupt: the report's if one was written, else 128 + the signal."""
    from tooluse.interrupts import exit_code

    for folder in RUN_FOLDERS:
        say_report(folder)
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

