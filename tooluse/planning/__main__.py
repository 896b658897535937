"""``python -m tooluse.planning DOMAIN PROBLEM``: the planner alone, standard library only.

A lean entry point (it loads nothing of tooluse above the planning layer, so it
starts fast) for scripts and benchmarks; ``tooluse plan --domain D --problem P``
does the same inside the full CLI. Exit codes as :mod:`tooluse.errors`: 0 plan
found, 2 bad input, 3 no plan exists, 4 time or memory limit reached.
"""

from __future__ import annotations

import argparse
import json
import sys

from tooluse.errors import ToolUseError

from . import CONFIGS, HEURISTICS, SEARCHES, solve_files, write_plan


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tooluse.planning",
                                     description="Plan for a PDDL domain and problem.")
    parser.add_argument("domain")
    parser.add_argument("problem")
    parser.add_argument("-o", "--output", metavar="PLANFILE", help="write the plan here")
    parser.add_argument("--config", choices=sorted(CONFIGS), default="lama-first",
                        help="named configuration (default lama-first); --search/--heuristic "
                             "override it")
    parser.add_argument("--search", choices=sorted(SEARCHES))
    parser.add_argument("--heuristic", choices=sorted(HEURISTICS))
    parser.add_argument("--weight", type=float, default=2.0, help="for wastar (default 2)")
    parser.add_argument("--time-limit", type=float, metavar="S")
    parser.add_argument("--memory-limit", type=float, metavar="MIB")
    parser.add_argument("--stats", action="store_true", help="print statistics on stderr")
    parser.add_argument("--json", action="store_true", help="print plan and statistics as JSON")
    args = parser.parse_args(argv)
    options: dict[str, object] = {"memory_limit": args.memory_limit}
    if args.search or args.heuristic:
        base = CONFIGS[args.config]
        search, heuristic = args.search or base.search, args.heuristic or base.heuristic
        options["weight"] = args.weight
    else:
        search, heuristic = "gbfs", "hff"
        options["config"] = args.config
    try:
        _task, result = solve_files(args.domain, args.problem, search, heuristic,
                                    args.time_limit, **options)
    except ToolUseError as exc:
        print(f"tooluse.planning: error: {exc}", file=sys.stderr)
        return exc.exit_code
    text = write_plan(result.actions)
    if args.output:
        with open(args.output, "w", encoding="utf-8") as handle:
            handle.write(text)
    if args.json:
        print(json.dumps(result.summary()))
    elif not args.output:
        sys.stdout.write(text)
    if args.stats:
        s = result.summary()
        times = " ".join(f"{k}={v:.4f}s" for k, v in result.times.items())
        print(f"{s['search']}/{s['heuristic']}: length {s['length']} cost {s['cost']} "
              f"expanded {s['expanded']} generated {s['generated']} evaluated "
              f"{s['evaluated']} {times}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
