#!/usr/bin/env python3
"""The relaxed exploration in C against the Python loop it replaces, in the same run.

    python tools/bench_explore.py [DOMAIN/TASK ...] [--states 300] [--rounds 5] [--json F]

For each task (``DOMAIN/taskNN`` under ``tools/data/adl`` or ``../shared/benchmarks/pddl``;
default: a few of each), a random walk from the initial state gives the states; h^FF's
relaxed plan (h^add exploration and extraction, :meth:`RelaxedTask.relaxed_plan`) is computed
on every state by the compiled loop and by the Python loop (``accelerated=False``), in
alternating rounds, after checking that both give the same plan on every state. The table
gives the median per-state time of each and their ratio.
"""

from __future__ import annotations

import argparse
import json
import random
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from tooluse import machine_info  # noqa: E402
from tooluse.planning import Task, ground, parse_domain, parse_problem  # noqa: E402
from tooluse.planning.heuristics.relaxed import RelaxedTask  # noqa: E402

ROOTS = [REPO / "tools" / "data" / "adl", REPO.parent / "shared" / "benchmarks" / "pddl"]
DEFAULT = ["depot/task15", "gripper/task15", "satellite/task15", "assembly/task06",
           "optical-telegraphs/task03", "airport-adl/task05", "trucks/task06"]


def load(name: str) -> Task | None:
    for root in ROOTS:
        problem = root / f"{name}.pddl"
        if problem.is_file():
            domain = parse_domain((problem.parent / "domain.pddl").read_text(), "domain.pddl")
            return ground(domain, parse_problem(problem.read_text(), problem.name, domain))
    return None


def walk(task: Task, n: int, rng: random.Random) -> list[int]:
    states, state = [task.init], task.init
    while len(states) < n:
        ops = task.applicable(state)
        if not ops or rng.random() < 0.02:
            state = task.init
            continue
        state = task.apply(rng.choice(ops), state)
        states.append(state)
    return states


def per_state(relaxed: RelaxedTask, states: list[int]) -> float:
    start = time.perf_counter()
    for s in states:
        relaxed.relaxed_plan(s)
    return (time.perf_counter() - start) / len(states)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tasks", nargs="*", default=DEFAULT, help="DOMAIN/taskNN names")
    parser.add_argument("--states", type=int, default=300, help="states per task")
    parser.add_argument("--rounds", type=int, default=5, help="alternating timing rounds")
    parser.add_argument("--json", type=Path, help="also write the rows to this JSON file")
    args = parser.parse_args()
    print(machine_info.summary())
    rows = []
    print(f"{'task':28} {'facts':>6} {'groups':>7} {'C us':>8} {'Python us':>10} {'ratio':>7}")
    for name in args.tasks:
        task = load(name)
        if task is None:
            print(f"{name:28} not found under {', '.join(str(r) for r in ROOTS)}")
            continue
        fast, slow = RelaxedTask(task), RelaxedTask(task, accelerated=False)
        if not fast.accelerated:
            print("the C exploration is not compiled (pip install -e . with a C compiler)")
            return 2
        states = walk(task, args.states, random.Random(0))
        if any(fast.relaxed_plan(s) != slow.relaxed_plan(s) for s in states):
            print(f"{name}: the C and Python relaxed plans differ")
            return 1
        c_times, py_times = [], []
        for _ in range(args.rounds):
            c_times.append(per_state(fast, states))
            py_times.append(per_state(slow, states))
        c, py = statistics.median(c_times), statistics.median(py_times)
        rows.append({"task": name, "facts": fast.n_facts, "groups": len(fast.pre),
                     "c_s": c, "python_s": py, "ratio": py / c})
        print(f"{name:28} {fast.n_facts:6} {len(fast.pre):7} {c * 1e6:8.1f} {py * 1e6:10.1f} "
              f"{py / c:6.1f}x")
    if args.json:
        args.json.write_text(json.dumps({"machine": machine_info.summary(), "rows": rows}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
