#!/usr/bin/env python3
"""Write a tool-use PDDL problem for ``domain/tooluse.pddl`` with N screws and N holes.

Half of the screws (rounded up) have slotted heads, the others Phillips heads;
one flat screwdriver fits the slotted ones and one Phillips screwdriver the
others. Screws lie on spots, the drivers stand in racks; the goal is every
screw ``i`` driven into hole ``i`` with the hand empty. Deterministic: the same N
gives the same text.

    python tools/gen_problem.py 8 -o /tmp/screws8.pddl
"""

from __future__ import annotations

import argparse
import sys

__all__ = ["problem_text", "main"]


def problem_text(n: int) -> str:
    """The PDDL problem with ``n`` screws, ``n`` holes and two kinds of screwdriver."""
    if n < 1:
        raise ValueError(f"N must be at least 1, got {n}")
    screws = [f"screw{i}" for i in range(1, n + 1)]
    holes = [f"hole{i}" for i in range(1, n + 1)]
    spots = [f"spot{i}" for i in range(1, n + 1)]
    slotted = screws[: (n + 1) // 2]
    lines = [
        f"(define (problem screws-{n})",
        "  (:domain tooluse)",
        "  (:objects",
        f"    {' '.join(screws)} - screw",
        "    flat-driver phillips-driver - tool",
        f"    {' '.join(holes)} - hole",
        f"    {' '.join(spots)} - spot",
        "    rack1 rack2 - rack",
        "    table - surface)",
        "  (:init",
        "    (handempty)",
        "    (at flat-driver rack1) (at phillips-driver rack2)",
    ]
    for s, p in zip(screws, spots):
        lines.append(f"    (at {s} {p})")
    for s in screws:
        driver = "flat-driver" if s in slotted else "phillips-driver"
        lines.append(f"    (fits {driver} {s})")
    lines.append("  )")
    goals = " ".join(f"(screwed {s} {h})" for s, h in zip(screws, holes))
    lines.append(f"  (:goal (and {goals} (handempty))))")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("n", type=int, help="number of screws (and holes)")
    parser.add_argument("-o", "--output", help="problem file to write (default: stdout)")
    args = parser.parse_args(argv)
    try:
        text = problem_text(args.n)
    except ValueError as exc:
        parser.error(str(exc))
    if args.output:
        with open(args.output, "w", encoding="utf-8") as handle:
            handle.write(text)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
