"""The ``tooluse`` argument parser: every command's options (the commands are in
:mod:`tooluse.cli_plan` and :mod:`tooluse.cli_run`)."""

from __future__ import annotations

import argparse

from tooluse import __version__
from tooluse.cli_options import OneLineParser, nonnegative_int, positive_float, seed

__all__ = ["build_parser", "add_planner_args", "add_video_args"]

#: The first line of ``tooluse --help``.
DESCRIPTION = "The ``tooluse`` command: plan | run | check | validate | render | view | batch."


def add_planner_args(p: argparse.ArgumentParser, time_limit: bool = True) -> None:
    from tooluse.planning import CONFIGS, HEURISTICS, SEARCHES

    p.add_argument("--search", choices=sorted(SEARCHES), help="search algorithm (default: lama-first's)")
    p.add_argument("--heuristic", choices=sorted(HEURISTICS), help="heuristic (default: lama-first's)")
    p.add_argument("--config", choices=sorted(CONFIGS), help="a named planner configuration (default lama-first; replaces --search/--heuristic)")
    if time_limit:
        p.add_argument("--time-limit", type=positive_float, metavar="S", help="planner time limit in seconds (exit 4 when reached)")
    p.add_argument("--memory-limit", type=positive_float, metavar="MIB", help="planner memory limit in MiB (exit 4 when reached)")


def add_video_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--fps", type=float, default=10.0, help="frames per second of video (default 10)")
    p.add_argument("--size", default="640x480", metavar="WxH", help="frame size in pixels (default 640x480)")
    p.add_argument("--speed", type=float, metavar="X",
                   help="simulated seconds per video second (default: real time, or faster so the video lasts 8 s)")


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(prog="tooluse", description=DESCRIPTION)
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
    p.add_argument("--refine", action="store_true",
                   help="also find every action's motions on a kinematic copy of the world (no execution) and "
                   "print each with its motion time; what cannot be refined is learnt and the plan made again "
                   "(exit 3 if no plan remains; docs/refinement.md)")
    add_planner_args(p)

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
    add_planner_args(p)
    p.add_argument("--video", action="store_true", help="also write an animation of the run (OUT/run.gif)")
    p.add_argument("--video-format", choices=["gif", "mp4"], default="gif", help="mp4 needs ffmpeg on PATH")
    add_video_args(p)

    p = sub.add_parser("render", help="write the animation of a finished run (RUN_DIR/run.gif)")
    p.add_argument("run_dir", metavar="RUN_DIR", help="the --out folder of `tooluse run`")
    p.add_argument("--out", metavar="FILE", help="output file, .gif or .mp4 (default RUN_DIR/run.gif)")
    p.add_argument("--scene", metavar="WORLD", help="scene file (default: the report's)")
    p.add_argument("--graph", metavar="FILE", help="also draw the run's plan and replans as a graph (.svg or .png)")
    add_video_args(p)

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

