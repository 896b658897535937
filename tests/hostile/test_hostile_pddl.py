"""Hostile PDDL: deep nesting, unclosed lists, binary and non-regular files, quantified goals."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.helpers import DEMO_DOMAIN, DEMO_SCENE
from tests.hostile.conftest import assert_refused
from tooluse.planning.pddl.sexpr import MAX_DEPTH

PROBLEM = """(define (problem p) (:domain tooluse)
  (:objects screw1 - screw hole1 - hole driver1 - tool rack1 - rack tray1 - spot table - surface)
  (:init (handempty) (at screw1 tray1) (at driver1 rack1) (fits driver1 screw1))
  (:goal {goal}))"""


def nested(head: str, depth: int, inner: str = "(handempty)") -> str:
    return f"({head} " * depth + inner + ")" * depth


@pytest.mark.parametrize("goal, line, column", [
    (nested("and", 500), 4, 10 + 5 * (MAX_DEPTH - 2)),
    (nested("not", 2000), 4, 10 + 5 * (MAX_DEPTH - 2)),
], ids=["and-500", "not-2000"])
def test_deep_problem_goal(cli, tmp_path: Path, goal: str, line: int, column: int) -> None:
    problem = tmp_path / "p.pddl"
    problem.write_text(PROBLEM.format(goal=goal))
    assert_refused(cli("plan", "--domain", DEMO_DOMAIN, "--problem", problem), 2,
                   f"{problem}:{line}:{column}:", f"nested deeper than {MAX_DEPTH}")


def test_nesting_up_to_the_limit_still_plans(cli, tmp_path: Path) -> None:
    problem = tmp_path / "p.pddl"
    problem.write_text(PROBLEM.format(goal=nested("and", MAX_DEPTH - 3)))  # define, :goal and the atom
    outcome = cli("plan", "--domain", DEMO_DOMAIN, "--problem", problem)
    assert outcome.code == 0, outcome.stderr


@pytest.mark.parametrize("which", ["--domain", "--problem"])
def test_unclosed_parentheses(cli, tmp_path: Path, which: str) -> None:
    bad = tmp_path / "bad.pddl"
    bad.write_text("(" * 100_000)
    good = tmp_path / "good.pddl"
    good.write_text(PROBLEM.format(goal="(handempty)") if which == "--domain" else DEMO_DOMAIN.read_text())
    args = {"--domain": bad, "--problem": good} if which == "--domain" else {"--domain": good, "--problem": bad}
    assert_refused(cli("plan", "--domain", args["--domain"], "--problem", args["--problem"]), 2,
                   f"{bad}:1:{MAX_DEPTH + 1}:")


def test_deep_goal_option(cli) -> None:
    assert_refused(cli("plan", DEMO_SCENE, "--goal", nested("and", 3000)), 2, "--goal:1:", "nested deeper")


@pytest.mark.parametrize("content", [bytes(range(256)) * 8, b"\xff\xfe(define"], ids=["binary", "utf16-bom"])
def test_binary_pddl_files(cli, tmp_path: Path, content: bytes) -> None:
    bad = tmp_path / "bin.pddl"
    bad.write_bytes(content)
    assert_refused(cli("plan", "--domain", bad, "--problem", bad), 2, f"{bad}:", "not UTF-8")
    assert_refused(cli("validate", DEMO_DOMAIN, bad, bad), 2, f"{bad}:", "not UTF-8")


@pytest.mark.parametrize("option", ["--domain", "--problem", "plan-file"])
def test_dev_zero_as_pddl_or_plan(cli, tmp_path: Path, option: str) -> None:
    problem = tmp_path / "p.pddl"
    problem.write_text(PROBLEM.format(goal="(handempty)"))
    files = {"--domain": DEMO_DOMAIN, "--problem": problem, "plan-file": problem}
    files[option] = Path("/dev/zero")
    if option == "plan-file":
        outcome = cli("validate", files["--domain"], files["--problem"], files["plan-file"])
    else:
        outcome = cli("plan", "--domain", files["--domain"], "--problem", files["--problem"])
    assert_refused(outcome, 2, "/dev/zero:", "not a regular file")


def test_forall_goal_is_planned(cli) -> None:
    outcome = cli("plan", DEMO_SCENE, "--goal",
                  "(and (forall (?s - screw) (screwed ?s hole1)) (forall (?t - tool) (at ?t rack1)))")
    assert outcome.code == 0, outcome.stderr
    assert "(drive driver1 screw1 hole1)" in outcome.stdout
    steps = [line for line in outcome.stdout.splitlines() if line.startswith("(")]
    assert steps[-1] == "(return-tool driver1 rack1)"


def test_quantified_goal_with_unknown_type(cli) -> None:
    assert_refused(cli("plan", DEMO_SCENE, "--goal", "(forall (?s - bolt) (screwed ?s hole1))"), 2, "bolt")


def test_long_goal_token_is_cut(cli) -> None:
    line = assert_refused(cli("plan", DEMO_SCENE, "--goal", f"(screwed screw1 {'h' * 1_000_000})"), 2,
                          "--goal:1:17:", "unknown object")
    assert len(line) < 400


def test_deep_plan_file(cli, tmp_path: Path) -> None:
    problem = tmp_path / "p.pddl"
    problem.write_text(PROBLEM.format(goal="(handempty)"))
    plan = tmp_path / "deep.plan"
    plan.write_text("(" * 100_000)
    assert_refused(cli("validate", DEMO_DOMAIN, problem, plan), 2, f"{plan}:1:{MAX_DEPTH + 1}:")


def test_invalid_plan_with_a_huge_step_is_one_short_line(cli, tmp_path: Path) -> None:
    problem = tmp_path / "p.pddl"
    problem.write_text(PROBLEM.format(goal="(handempty)"))
    plan = tmp_path / "long.plan"
    plan.write_text(f"(pick {'x' * 1_000_000} tray1)\n")
    outcome = cli("validate", DEMO_DOMAIN, problem, plan)
    assert outcome.code == 1
    [line] = outcome.stdout.splitlines()
    assert line.startswith(f"{plan}: invalid plan:") and len(line) <= 1000


COST_DOMAIN = """(define (domain d) (:requirements :strips :action-costs)
 (:predicates (p) (q)) (:functions (total-cost) - number)
 (:action a :parameters () :precondition (p) :effect (and (q) (increase (total-cost) {cost}))))"""
COST_PROBLEM = "(define (problem x) (:domain d) (:init (p) (= (total-cost) {init})) (:goal (q)))"


@pytest.mark.parametrize("cost, init, where", [
    ("9" * 401, "0", "domain"), ("9" * 5001, "0", "domain"), ("nan", "0", "domain"),
    ("1", "9" * 401, "problem"), ("1", "inf", "problem"),
], ids=["cost-401-digits", "cost-5001-digits", "cost-nan", "init-401-digits", "init-inf"])
def test_numbers_beyond_a_float(cli, tmp_path: Path, cost: str, init: str, where: str) -> None:
    files = {"domain": tmp_path / "d.pddl", "problem": tmp_path / "p.pddl"}
    files["domain"].write_text(COST_DOMAIN.format(cost=cost))
    files["problem"].write_text(COST_PROBLEM.format(init=init))
    assert_refused(cli("plan", "--domain", files["domain"], "--problem", files["problem"]), 2,
                   f"{files[where]}:", "finite number")
