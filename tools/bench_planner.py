#!/usr/bin/env python3
"""Benchmark our planner configurations side by side with pyperplan and Fast Downward.

    python tools/bench_planner.py [BENCH_DIR ...] [--tasks 01-10] [--time-limit 60]
                                  [--ours lama-first,optimal] [--peers fd-lama,fd-ff,pyperplan]
    python tools/bench_planner.py --adl --peers fd-lama --ours default --independent
    python tools/bench_planner.py --scaling 1,2,4,8,16,32,64

A task is ``taskNN.pddl`` with ``domain.pddl`` (or ``domainNN.pddl``) beside it,
found under each BENCH_DIR (default ``../shared/benchmarks/pddl/`` of the
repository, when it exists; benchmark files are data we never copy into the
repository). Every planner runs as its own process, one at a time, under a CPU
limit; its CPU time (user + system of the whole process tree, from ``wait4``)
and wall time are measured, and every plan it writes is checked by our
validator (an invalid plan counts as unsolved and is reported). Peers come from
the ``bench`` extra (``pip install -e .[bench]``): ``pyperplan`` and Fast
Downward (``up-fast-downward``, run through its ``fast-downward.py`` driver).
Our bytecode is compiled first (as ``pip install`` does for the peers), and our
planner runs as ``python -m tooluse.planning``.

The summary gives per planner: coverage, summed and median CPU and wall time and
summed plan cost on the tasks every planner solved, and the ratios of our
times to each peer's. ``--scaling`` instead generates tool-use problems with
``tools/gen_problem.py`` and prints planning time, expanded states and plan
length against N.
"""

from __future__ import annotations

import argparse
import compileall
import importlib.util
import json
import os
import re
import resource
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from tooluse import machine_info  # noqa: E402
from tooluse.planning import (CONFIGS, ground, parse_domain, parse_problem,  # noqa: E402
                              read_plan, validate_plan)
from tooluse.planning.api import read_text  # noqa: E402

DEFAULT_BENCH = REPO.parent / "shared" / "benchmarks" / "pddl"
#: Public ADL tasks committed with the tool (see tools/data/adl/SOURCES.md).
ADL_BENCH = REPO / "tools" / "data" / "adl"
#: Our planners: the default configuration (no --config) and the named ones.
OURS = {"default": None, **CONFIGS}
PEERS = {
    "fd-lama": ("fd", ["--alias", "lama-first"]),
    "fd-ff": ("fd", ["--search", "eager_greedy([ff()])"]),
    "fd-lmcut": ("fd", ["--search", "astar(lmcut())"]),
    "pyperplan": ("pyperplan", ["-H", "hff", "-s", "gbf"]),
    "pyperplan-lmcut": ("pyperplan", ["-H", "lmcut", "-s", "astar"]),
}


@dataclass
class Run:
    planner: str
    task: str
    solved: bool = False
    cpu: float = 0.0
    wall: float = 0.0
    cost: float | None = None
    length: int | None = None
    expanded: int | None = None
    note: str = ""
    independent: str = ""
    plan: tuple[str, ...] = field(default=(), repr=False)


def find_tasks(dirs: list[Path], wanted: set[str] | None) -> list[tuple[str, Path, Path]]:
    """``(name, domain, problem)`` for every ``taskNN.pddl`` under ``dirs``, sorted."""
    tasks = []
    for root in dirs:
        for problem in sorted(root.rglob("task*.pddl")):
            m = re.fullmatch(r"task(\d+)\.pddl", problem.name)
            if not m or (wanted is not None and m.group(1) not in wanted):
                continue
            domain = problem.with_name(f"domain{m.group(1)}.pddl")
            if not domain.exists():
                domain = problem.with_name("domain.pddl")
            if domain.exists():
                name = f"{problem.parent.relative_to(root) if problem.parent != root else root.name}/{m.group(1)}"
                tasks.append((name, domain, problem))
    return tasks


def task_numbers(spec: str | None) -> set[str] | None:
    """``"01-10"`` or ``"11,13,15"`` -> two-digit task numbers."""
    if not spec:
        return None
    out: set[str] = set()
    for part in spec.split(","):
        if "-" in part:
            a, b = part.split("-")
            out.update(f"{i:02d}" for i in range(int(a), int(b) + 1))
        else:
            out.add(f"{int(part):02d}")
    return out


def fd_driver() -> Path | None:
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        return None
    driver = Path(list(spec.submodule_search_locations)[0]) / "downward" / "fast-downward.py"
    return driver if driver.exists() else None


def run_process(cmd: list[str], cwd: Path, limit: float, env: dict[str, str] | None = None
                ) -> tuple[int | None, float, float, str]:
    """``(exit code or None on timeout, cpu s, wall s, stdout+stderr)`` of ``cmd``, limited
    to ``limit`` CPU seconds (and 2*limit+5 wall seconds)."""

    def limits() -> None:
        os.setsid()
        resource.setrlimit(resource.RLIMIT_CPU, (int(limit) + 1, int(limit) + 2))

    out_path = cwd / "_output.txt"
    start = time.perf_counter()
    with open(out_path, "w") as out:
        proc = subprocess.Popen(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT,
                                preexec_fn=limits, env=env)
        deadline = start + 4 * limit + 10  # a loaded machine stretches wall time
        status = rusage = None
        while True:
            pid, status, rusage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            if time.perf_counter() > deadline:
                os.killpg(proc.pid, signal.SIGKILL)
                _, status, rusage = os.wait4(proc.pid, 0)
                break
            time.sleep(0.002)
        proc.returncode = os.waitstatus_to_exitcode(status)
    wall = time.perf_counter() - start
    cpu = rusage.ru_utime + rusage.ru_stime
    text = out_path.read_text(errors="replace")
    code = proc.returncode if cpu <= limit else None
    return code, cpu, wall, text


def check_plan(domain: Path, problem: Path, plan_file: Path) -> tuple[bool, float | None, int,
                                                                         str, tuple[str, ...]]:
    d = parse_domain(read_text(str(domain)), str(domain))
    p = parse_problem(read_text(str(problem)), str(problem), d)
    steps = read_plan(read_text(str(plan_file)), str(plan_file))
    result = validate_plan(ground(d, p), steps)
    names = tuple("(" + " ".join((a, *args)) + ")" for a, args in steps)
    return result.valid, result.cost, len(steps), result.reason, names


def independent_check(domain: Path, problem: Path, plan_file: Path) -> str:
    """Unified Planning's sequential plan validator on a plan (an independent reader and
    validator): ``"valid"``, ``"invalid: why"``, or ``"n/a: why"`` when it cannot read
    the task (e.g. derived predicates, which it does not support)."""
    try:
        from unified_planning.engines.plan_validator import SequentialPlanValidator
        from unified_planning.engines.results import ValidationResultStatus
        from unified_planning.io import PDDLReader
    except ImportError:
        return "n/a: unified-planning not installed (pip install -e .[test])"
    try:
        reader = PDDLReader()
        up_problem = reader.parse_problem(str(domain), str(problem))
        up_plan = reader.parse_plan(up_problem, str(plan_file))
        validator = SequentialPlanValidator()
        if not validator.supports(up_problem.kind):
            return "n/a: the validator does not support this task's features"
        result = validator.validate(up_problem, up_plan)
    except Exception as exc:  # a reader limit, not a verdict on the plan
        return f"n/a: {type(exc).__name__}: {str(exc).splitlines()[0][:80] if str(exc) else ''}"
    if result.status == ValidationResultStatus.VALID:
        return "valid"
    return f"invalid: {result.reason if hasattr(result, 'reason') else result.status}"


def run_one(planner: str, task: tuple[str, Path, Path], limit: float, work: Path,
            hash_seed: str = "0", independent: bool = False) -> Run:
    name, domain, problem = task
    run = Run(planner, name)
    tmp = Path(tempfile.mkdtemp(dir=work))
    try:
        d, p = tmp / "domain.pddl", tmp / "problem.pddl"
        shutil.copy(domain, d)
        shutil.copy(problem, p)
        plan_file = tmp / "plan.txt"
        env = dict(os.environ)
        env["PYTHONHASHSEED"] = hash_seed
        if planner in OURS:
            config = [] if planner == "default" else ["--config", planner]
            cmd = [sys.executable, "-m", "tooluse.planning", str(d), str(p), *config,
                   "-o", str(plan_file), "--json"]
            env["PYTHONPATH"] = str(REPO)
        elif PEERS[planner][0] == "fd":
            driver = fd_driver()
            if driver is None:
                run.note = "Fast Downward not installed (pip install -e .[bench])"
                return run
            cmd = [sys.executable, str(driver), "--plan-file", str(plan_file),
                   *PEERS[planner][1][:2], *([str(d), str(p)] if PEERS[planner][1][0] == "--alias"
                                             else []), ]
            if PEERS[planner][1][0] == "--search":
                cmd = [sys.executable, str(driver), "--plan-file", str(plan_file), str(d), str(p),
                       *PEERS[planner][1]]
        else:
            exe = shutil.which("pyperplan") or str(Path(sys.executable).with_name("pyperplan"))
            if not Path(exe).exists():
                run.note = "pyperplan not installed (pip install -e .[bench])"
                return run
            cmd = [exe, *PEERS[planner][1], str(d), str(p)]
            plan_file = tmp / "problem.pddl.soln"
        code, run.cpu, run.wall, out = run_process(cmd, tmp, limit, env)
        if planner in OURS and code == 0:
            try:
                info = json.loads(out.strip().splitlines()[-1])
                run.expanded = info.get("expanded")
            except (ValueError, IndexError):
                pass
        elif planner.startswith("fd") and code == 0:
            m = re.search(r"Expanded (\d+) state", out)
            run.expanded = int(m.group(1)) if m else None
        if code is None:
            run.note = "limit"
        elif not plan_file.exists():
            run.note = f"no plan (exit {code})"
        else:
            valid, cost, length, reason, names = check_plan(domain, problem, plan_file)
            run.solved, run.cost, run.length, run.plan = valid, cost, length, names
            if not valid:
                run.note = f"INVALID PLAN: {reason}"
            elif independent:
                verdict = independent_check(domain, problem, plan_file)
                run.independent = verdict
                if verdict.startswith("invalid"):
                    run.solved = False
                    run.note = f"INVALID PLAN (Unified Planning): {verdict}"
        return run
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _fmt(x: float | None, digits: int = 3) -> str:
    return "-" if x is None else f"{x:.{digits}f}"


def summarize(runs: list[Run], planners: list[str], ours: list[str], n_tasks: int) -> str:
    by = {(r.planner, r.task): r for r in runs}
    tasks = sorted({r.task for r in runs})
    available = [p for p in planners if any(by[p, t].note.startswith(("no plan", "limit", ""))
                                            and "not installed" not in by[p, t].note
                                            for t in tasks)]
    common = [t for t in tasks if all(by[p, t].solved for p in available)]
    rows = ["| planner | solved | CPU s (common) | median CPU s | wall s (common) | "
            "median wall s | cost (common) |", "|---|---|---|---|---|---|---|"]
    stats: dict[str, tuple[float, float]] = {}
    walls: dict[str, float] = {}
    for p in available:
        solved = sum(by[p, t].solved for t in tasks)
        cpu = [by[p, t].cpu for t in common]
        wall = [by[p, t].wall for t in common]
        cost = sum(by[p, t].cost or 0 for t in common)
        stats[p] = (sum(cpu), statistics.median(cpu) if cpu else 0.0)
        walls[p] = sum(wall)
        rows.append(f"| {p} | {solved}/{n_tasks} | {sum(cpu):.2f} | "
                    f"{_fmt(statistics.median(cpu) if cpu else None)} | {sum(wall):.2f} | "
                    f"{_fmt(statistics.median(wall) if wall else None)} | {cost:g} |")
    lines = [f"{len(common)} tasks solved by every planner (CPU and cost columns are over those).",
             *rows, ""]
    for o in ours:
        if o not in stats:
            continue
        for p in available:
            if p in ours or stats[p][0] == 0:
                continue
            lines.append(f"{o} / {p}: summed CPU x{stats[o][0] / stats[p][0]:.2f}, median CPU "
                         f"x{stats[o][1] / stats[p][1]:.2f}, summed wall "
                         f"x{walls[o] / walls[p]:.2f}" if walls[p] else "")
    for p in available:
        solo = [by[p, t] for t in tasks if by[p, t].solved]
        if solo:
            lines.append(f"{p}: CPU on all {len(solo)} tasks it solved {sum(r.cpu for r in solo):.2f} s")
    checked = [r for r in runs if r.independent]
    if checked:
        verdicts = {v: sum(r.independent.split(":")[0] == v for r in checked)
                    for v in ("valid", "invalid", "n/a")}
        lines.append(f"Unified Planning's validator on {len(checked)} plans: "
                     + ", ".join(f"{n} {v}" for v, n in verdicts.items()))
    bad = [r for r in runs if r.note.startswith("INVALID")]
    lines.append(f"invalid plans: {len(bad)}" + "".join(f"\n  {r.planner} {r.task}: {r.note}"
                                                         for r in bad))
    return "\n".join(lines)


def scaling(sizes: list[int], ours: list[str], peers: list[str], limit: float, work: Path) -> str:
    sys.path.insert(0, str(REPO / "tools"))
    from gen_problem import problem_text
    domain = REPO / "domain" / "tooluse.pddl"
    rows = ["| N | planner | CPU s | expanded | length |", "|---|---|---|---|---|"]
    for n in sizes:
        prob = work / f"screws{n:02d}.pddl"
        prob.write_text(problem_text(n))
        for planner in ours + peers:
            r = run_one(planner, (f"screws/{n}", domain, prob), limit, work)
            cpu = _fmt(r.cpu, 3) if r.solved else f"({r.note or 'unsolved'})"
            rows.append(f"| {n} | {planner} | {cpu} | {r.expanded if r.solved else '-'} | "
                        f"{r.length if r.solved else '-'} |")
            print(rows[-1], flush=True)
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dirs", nargs="*", type=Path, help="benchmark directories")
    parser.add_argument("--tasks", help="task numbers, e.g. 01-10 or 11,13,15 (default: all)")
    parser.add_argument("--domains", help="comma-separated domain folder names (default: all)")
    parser.add_argument("--time-limit", type=float, default=60.0, help="CPU s per task")
    parser.add_argument("--ours", default="default,optimal",
                        help=f"our configurations ({', '.join(OURS)}; default: no --config)")
    parser.add_argument("--adl", action="store_true",
                        help=f"the public ADL tasks of {ADL_BENCH.relative_to(REPO)}")
    parser.add_argument("--independent", action="store_true",
                        help="also validate every plan with Unified Planning's validator")
    parser.add_argument("--peers", default="fd-lama,fd-ff,pyperplan",
                        help=f"peers ({', '.join(PEERS)}); '' for none")
    parser.add_argument("--hash-seeds", default="0",
                        help="PYTHONHASHSEED values for our runs; several check determinism")
    parser.add_argument("--scaling", help="tool-use sizes N, e.g. 1,2,4,8,16,32,64")
    parser.add_argument("--json", type=Path, help="also write every run to this JSON file")
    args = parser.parse_args(argv)
    ours = [c for c in args.ours.split(",") if c]
    peers = [p for p in args.peers.split(",") if p]
    for name in ours:
        if name not in OURS:
            parser.error(f"unknown configuration {name!r}; valid choices: {', '.join(OURS)}")
    for name in peers:
        if name not in PEERS:
            parser.error(f"unknown peer {name!r}; valid choices: {', '.join(PEERS)}")
    compileall.compile_dir(str(REPO / "tooluse" / "planning"), quiet=1)
    compileall.compile_file(str(REPO / "tooluse" / "errors.py"), quiet=1)
    compileall.compile_file(str(REPO / "tooluse" / "__init__.py"), quiet=1)
    work = Path(tempfile.mkdtemp(prefix="bench-planner-"))
    try:
        if args.scaling:
            print(machine_info.summary())
            print(scaling([int(x) for x in args.scaling.split(",")], ours, peers,
                          args.time_limit, work))
            return 0
        dirs = args.dirs or ([ADL_BENCH] if args.adl else
                             [DEFAULT_BENCH] if DEFAULT_BENCH.exists() else [])
        if not dirs:
            parser.error("no benchmark directory given and ../shared/benchmarks/pddl/ is absent")
        tasks = find_tasks(dirs, task_numbers(args.tasks))
        if args.domains:
            keep = set(args.domains.split(","))
            tasks = [t for t in tasks if t[0].split("/")[0] in keep]
        seeds = args.hash_seeds.split(",")
        runs: list[Run] = []
        mismatches = []
        for task in tasks:
            for planner in ours + peers:
                r = run_one(planner, task, args.time_limit, work, seeds[0], args.independent)
                runs.append(r)
                if planner in ours and len(seeds) > 1 and r.solved:
                    for seed in seeds[1:]:
                        again = run_one(planner, task, args.time_limit, work, seed)
                        if again.plan != r.plan:
                            mismatches.append(f"{planner} {task[0]} PYTHONHASHSEED={seed}")
                print(f"{task[0]:<16} {planner:<16} {'ok ' if r.solved else '-- '} "
                      f"cpu {r.cpu:7.3f} wall {r.wall:7.3f} cost {_fmt(r.cost, 0):>5} "
                      f"exp {r.expanded if r.expanded is not None else '-'} {r.note}"
                      f"{' [UP ' + r.independent + ']' if r.independent else ''}", flush=True)
        print()
        print(machine_info.summary())
        print(summarize(runs, ours + peers, ours, len(tasks)))
        if len(seeds) > 1:
            print(f"determinism over PYTHONHASHSEED={args.hash_seeds}: "
                  f"{'same plans' if not mismatches else 'DIFFERENT: ' + ', '.join(mismatches)}")
        if args.json:
            args.json.write_text(json.dumps([r.__dict__ for r in runs], indent=1))
        return 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
