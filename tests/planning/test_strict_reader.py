"""Our domain and the problems we emit pass a strict PDDL reader (Unified Planning), its
validator accepts our plans, and our own parser type-checks action bodies as strictly."""

from __future__ import annotations

import subprocess
import sys

import pytest
from unified_planning.engines.plan_validator import SequentialPlanValidator
from unified_planning.engines.results import ValidationResultStatus
from unified_planning.io import PDDLReader

from tooluse.errors import PDDLSemanticError
from tooluse.planning import parse_domain

from .conftest import REPO, TOOLUSE_DOMAIN

sys.path.insert(0, str(REPO / "tools"))
from gen_problem import problem_text  # noqa: E402


def _strict_check(domain: str, problem: str, plan_text: str) -> None:
    reader = PDDLReader()
    up_problem = reader.parse_problem(domain, problem)
    assert {a.name for a in up_problem.actions} >= {"pick", "place", "engage", "drive"}
    up_plan = reader.parse_plan_string(up_problem, plan_text)
    result = SequentialPlanValidator().validate(up_problem, up_plan)
    assert result.status == ValidationResultStatus.VALID, result


def test_demo_scene_problem_and_plan_pass_unified_planning(tmp_path):
    problem = tmp_path / "screwdriver.pddl"
    proc = subprocess.run([sys.executable, "-m", "tooluse", "plan",
                           str(REPO / "worlds" / "screwdriver.toml"), "--problem-out", str(problem)],
                          capture_output=True, text=True, timeout=300, cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.count("\n") == 9  # 8 actions and the cost line
    _strict_check(str(TOOLUSE_DOMAIN), str(problem), proc.stdout)


@pytest.mark.parametrize("n", [1, 3])
def test_generated_problems_pass_unified_planning(tmp_path, n):
    problem = tmp_path / f"screws{n}.pddl"
    problem.write_text(problem_text(n))
    proc = subprocess.run([sys.executable, "-m", "tooluse.planning", str(TOOLUSE_DOMAIN),
                           str(problem)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    _strict_check(str(TOOLUSE_DOMAIN), str(problem), proc.stdout)


def test_an_argument_of_a_supertype_is_an_error_at_its_position():
    # `place` takes any movable, but `in-use` took only tools: the old domain's mistake
    text = TOOLUSE_DOMAIN.read_text().replace("(in-use ?m - movable)", "(in-use ?t - tool)")
    line = next(i for i, l in enumerate(text.splitlines(), 1)
                if "(not (in-use ?m))" in l)
    column = text.splitlines()[line - 1].index("?m))") + 1
    with pytest.raises(PDDLSemanticError) as info:
        parse_domain(text, "old.pddl")
    message = str(info.value)
    assert message.startswith(f"old.pddl:{line}:{column}:"), message
    assert "argument 1 of (in-use ?t - tool) must be of type tool" in message
    assert "'?m' is of type movable" in message and "action 'place'" in message


def test_quantified_variables_and_either_types_are_checked_strictly():
    base = """(define (domain d) (:requirements :adl) (:types a b - object)
      (:predicates (p ?x - a) (q ?x - (either a b)))
      (:action act :parameters (?y - (either a b)) :precondition %s :effect (q ?y)))"""
    parse_domain(base % "(q ?y)", "ok.pddl")
    parse_domain(base % "(forall (?z - a) (p ?z))", "ok.pddl")
    for bad in ("(p ?y)", "(exists (?z - object) (p ?z))"):
        with pytest.raises(PDDLSemanticError, match=r"bad\.pddl:3:\d+: argument 1 of \(p \?x - a\)"):
            parse_domain(base % bad, "bad.pddl")
