"""``python -m tooluse.planning DOMAIN PROBLEM``: the planner alone, standard library only.

A lean entry point (it loads nothing of tooluse above the planning layer, so it
starts fast) for scripts and benchmarks; ``tooluse plan --domain D --problem P``
does the same inside the full CLI. Exit codes as :mod:`tooluse.errors`: 0 plan
found, 2 bad input, 3 no plan exists, 4 time or memory limit reached.
"""

from __future__ import annotations

import sys
from collections.abc import Collection
from types import SimpleNamespace

from tooluse.errors import ToolUseError

from . import CONFIGS, DEFAULT_CONFIG, HEURISTICS, SEARCHES, solve_files, write_plan


#: The options :func:`quick_args` reads, by spelling: their ``argparse`` destinations.
_VALUED = {
    "-o": "output", "--output": "output", "--config": "config", "--search": "search",
    "--heuristic": "heuristic", "--weight": "weight", "--time-limit": "time_limit",
    "--memory-limit": "memory_limit",
}
_FLAGS = {"--stats": "stats", "--json": "json"}
_FLOATS = frozenset({"weight", "time_limit", "memory_limit"})
_CHOICES: dict[str, Collection[str]] = {"config": CONFIGS, "search": SEARCHES, "heuristic": HEURISTICS}


def quick_args(argv: list[str]) -> SimpleNamespace | None:
    """The arguments of the plain command lines scripts and benchmarks use, read without
    :mod:`argparse` (whose import costs a tenth of a small task's planning time); ``None``
    for anything else (help, abbreviations, ``--opt=value``, errors ...), which
    :func:`build_parser` then reads and reports exactly as before."""
    values: dict[str, object] = {"output": None, "config": None, "search": None,
                                 "heuristic": None, "weight": 2.0, "time_limit": None,
                                 "memory_limit": None, "stats": False, "json": False}
    positional: list[str] = []
    i = 0
    while i < len(argv):
        token = argv[i]
        if not token.startswith("-"):
            positional.append(token)
        elif token in _FLAGS:
            values[_FLAGS[token]] = True
        elif token in _VALUED and i + 1 < len(argv) and not argv[i + 1].startswith("-"):
            dest, text = _VALUED[token], argv[i + 1]
            if dest in _FLOATS:
                try:
                    values[dest] = float(text)
                except ValueError:
                    return None
            elif dest in _CHOICES and text not in _CHOICES[dest]:
                return None
            else:
                values[dest] = text
            i += 1
        else:
            return None
        i += 1
    if len(positional) != 2:
        return None
    return SimpleNamespace(domain=positional[0], problem=positional[1], **values)


class _NotPlain(Exception):
    """A value :func:`json_text` leaves to :func:`json.dumps`."""


def _plain_json(value: object) -> str:
    if value is None:
        return "null"
    if value is True:
        return "true"
    if value is False:
        return "false"
    kind = type(value)
    if kind is str:
        text: str = value  # type: ignore[assignment]
        if text.isascii() and text.isprintable() and '"' not in text and "\\" not in text:
            return '"' + text + '"'
    elif kind is int:
        return int.__repr__(value)
    elif kind is float:
        if value == value and value not in (float("inf"), float("-inf")):
            return float.__repr__(value)
    elif kind is list or kind is tuple:
        return "[" + ", ".join([_plain_json(v) for v in value]) + "]"  # type: ignore[attr-defined]
    elif kind is dict and all(type(k) is str for k in value):  # type: ignore[attr-defined]
        return "{" + ", ".join([_plain_json(k) + ": " + _plain_json(v)
                                for k, v in value.items()]) + "}"  # type: ignore[attr-defined]
    raise _NotPlain


def json_text(value: object) -> str:
    """``json.dumps(value)``, written directly for the plain values of a plan summary
    (:mod:`json` costs a few percent of a small task's whole run); anything else (escapes,
    NaN, other types) goes to :func:`json.dumps`."""
    try:
        return _plain_json(value)
    except _NotPlain:
        import json

        return json.dumps(value)


def build_parser():  # noqa: ANN202 - argparse is imported only here
    """The :mod:`argparse` parser of ``python -m tooluse.planning`` (for the command lines
    :func:`quick_args` leaves to it: help, abbreviations, errors)."""
    import argparse

    parser = argparse.ArgumentParser(prog="python -m tooluse.planning",
                                     description="Plan for a PDDL domain and problem.")
    parser.add_argument("domain")
    parser.add_argument("problem")
    parser.add_argument("-o", "--output", metavar="PLANFILE", help="write the plan here")
    parser.add_argument("--config", choices=sorted(CONFIGS),
                        help="named configuration (default lama-first); --search/--heuristic "
                             "override it")
    parser.add_argument("--search", choices=sorted(SEARCHES))
    parser.add_argument("--heuristic", choices=sorted(HEURISTICS))
    parser.add_argument("--weight", type=float, default=2.0, help="for wastar (default 2)")
    parser.add_argument("--time-limit", type=float, metavar="S")
    parser.add_argument("--memory-limit", type=float, metavar="MIB")
    parser.add_argument("--stats", action="store_true", help="print statistics on stderr")
    parser.add_argument("--json", action="store_true", help="print plan and statistics as JSON")
    return parser


def main(argv: list[str] | None = None) -> int:
    if argv is None:
        argv = sys.argv[1:]
    args = quick_args(argv) or build_parser().parse_args(argv)
    options: dict[str, object] = {"memory_limit": args.memory_limit}
    search, heuristic = args.search, args.heuristic
    if search or heuristic:
        base = CONFIGS[args.config or DEFAULT_CONFIG]
        search, heuristic = search or base.search, heuristic or base.heuristic
        options["weight"] = args.weight
    else:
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
        print(json_text(result.summary()))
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
