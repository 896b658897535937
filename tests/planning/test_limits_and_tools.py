"""Limits, progress, configurations, determinism, the lean CLI and the benchmark tools."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from tooluse.errors import LimitReached, NoPlanFound
from tooluse.planning import CONFIGS, ground, parse_domain, parse_problem, plan, validate_plan

from .conftest import DATA, REPO, TOOLUSE_DOMAIN, load_task

sys.path.insert(0, str(REPO / "tools"))
from gen_problem import problem_text  # noqa: E402


def screws(n: int):
    domain = parse_domain(TOOLUSE_DOMAIN.read_text(), str(TOOLUSE_DOMAIN))
    return ground(domain, parse_problem(problem_text(n), f"screws{n}.pddl", domain))


@pytest.mark.parametrize("n", [1, 2, 3])
def test_generated_tooluse_problems_are_solved_optimally_and_greedily(n):
    task = screws(n)
    best = plan(task, config="optimal")
    assert best.cost == 6 * n + (4 if n > 1 else 2)  # per screw 6 steps; drivers out and back
    for config in ("lama-first", "lazy-ff", "ff", "optimal"):
        result = plan(task, config=config)
        v = validate_plan(task, [(op.schema, op.args) for op in result.actions])
        assert v.valid, (config, v.reason)


def test_problem_text_is_deterministic_and_checked():
    assert problem_text(4) == problem_text(4)
    with pytest.raises(ValueError, match="at least 1"):
        problem_text(0)


def test_time_and_memory_limits_raise_limit_reached():
    task = screws(3)
    with pytest.raises(LimitReached, match="time limit") as info:
        plan(task, "bfs", "blind", time_limit=1e-4)
    assert info.value.exit_code == 4
    with pytest.raises(LimitReached, match="memory limit of 1 MiB reached"):
        plan(task, "ucs", "blind", memory_limit=1)


def test_unsolvable_is_no_plan_found_not_a_limit():
    task = load_task("locks.pddl", "locks-unsolvable.pddl")
    for config in CONFIGS:
        with pytest.raises(NoPlanFound) as info:
            plan(task, config=config)
        assert info.value.exit_code == 3


def test_progress_is_reported():
    calls = []
    plan(screws(2), "ucs", "blind", progress=lambda e, g: calls.append((e, g)), progress_every=10)
    assert calls and all(e % 10 == 0 and g >= e for e, g in calls)
    assert [e for e, _ in calls] == sorted(e for e, _ in calls)


def test_plan_summary_and_phase_times():
    from tooluse.planning import solve_files
    _task, result = solve_files(str(DATA / "gripper.pddl"), str(DATA / "gripper-p2.pddl"),
                                config="lama-first")
    summary = result.summary()
    assert set(result.times) == {"parse", "ground", "heuristic", "search"}
    assert summary["length"] == len(result) and summary["expanded"] >= 1
    json.dumps(summary)


def test_optimal_configs_agree_on_cost():
    for task in (load_task("gripper.pddl", "gripper-p2.pddl"),
                 load_task("blocks-neg.pddl", "blocks-neg-p3.pddl"), screws(2)):
        costs = {name: plan(task, config=name).cost for name, c in CONFIGS.items() if c.optimal}
        costs["astar-hmax"] = plan(task, "astar", "hmax").cost
        assert len(set(costs.values())) == 1, costs


def _lean_cli(*args: str, seed: str = "0") -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONHASHSEED=seed, PYTHONPATH=str(REPO))
    return subprocess.run([sys.executable, "-m", "tooluse.planning", *args], capture_output=True,
                          text=True, env=env)


def test_lean_cli_exit_codes_and_json(tmp_path):
    out = tmp_path / "plan.txt"
    done = _lean_cli(str(DATA / "gripper.pddl"), str(DATA / "gripper-p2.pddl"), "-o", str(out),
                     "--json")
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["length"] == len(out.read_text().splitlines()) - 1
    unsolvable = _lean_cli(str(DATA / "locks.pddl"), str(DATA / "locks-unsolvable.pddl"))
    assert unsolvable.returncode == 3 and "no plan" in unsolvable.stderr
    problem = tmp_path / "screws6.pddl"
    problem.write_text(problem_text(6))
    limited = _lean_cli(str(TOOLUSE_DOMAIN), str(problem), "--config", "ucs",
                        "--time-limit", "0.05")
    assert limited.returncode == 4 and "time limit" in limited.stderr
    bad = _lean_cli(str(DATA / "gripper.pddl"), str(DATA / "nothing.pddl"))
    assert bad.returncode == 2


def test_same_plan_whatever_the_hash_seed(tmp_path):
    problem = tmp_path / "screws3.pddl"
    problem.write_text(problem_text(3))
    for config in ("lama-first", "ff"):
        plans = {_lean_cli(str(TOOLUSE_DOMAIN), str(problem), "--config", config,
                           seed=seed).stdout for seed in ("0", "1", "12345")}
        assert len(plans) == 1, config


def test_bench_finds_tasks_and_numbers(tmp_path):
    from bench_planner import find_tasks, task_numbers
    (tmp_path / "a").mkdir()
    for name in ("domain.pddl", "task01.pddl", "task02.pddl", "task11.pddl"):
        (tmp_path / "a" / name).write_text("")
    (tmp_path / "b").mkdir()
    for name in ("domain01.pddl", "task01.pddl", "task02.pddl"):  # task02 has no domain
        (tmp_path / "b" / name).write_text("")
    found = [(n, d.name) for n, d, _ in find_tasks([tmp_path], task_numbers("01-10"))]
    assert found == [("a/01", "domain.pddl"), ("a/02", "domain.pddl"), ("b/01", "domain01.pddl")]
    assert task_numbers("11,13") == {"11", "13"}


def test_oversized_pddl_file_is_refused(tmp_path, monkeypatch):
    from tooluse.planning import api

    monkeypatch.setattr(api, "MAX_PDDL_BYTES", 100)
    big = tmp_path / "big.pddl"
    big.write_text("(define (domain d)" + " " * 200 + ")")
    with pytest.raises(api.PDDLFileError, match="limit"):
        api.read_text(str(big))
