"""Complex conditions compiled into derived predicates (no DNF operator copies), the
relaxed heuristics on them, and the time/memory budget of every planner phase."""

from __future__ import annotations

import math
import subprocess
import sys
import time

import pytest

from tooluse.errors import InputError, LimitReached
from tooluse.planning import HEURISTICS, ground, parse_domain, parse_problem, plan, solve_files
from tooluse.planning.heuristics import HFFHeuristic, HMaxHeuristic, LMCutHeuristic
from tooluse.planning.limits import peak_mib

from .conftest import REPO, replay

# every lamp must be lit or broken before `done`: DNF would give 2^N copies of `finish`
LAMPS = """(define (domain lamps)
  (:requirements :adl)
  (:types lamp)
  (:predicates (lit ?l - lamp) (broken ?l - lamp) (done) (switch-ok ?l - lamp))
  (:action light
    :parameters (?l - lamp)
    :precondition (and (not (lit ?l)) (or (switch-ok ?l) (exists (?m - lamp) (lit ?m))))
    :effect (lit ?l))
  (:action finish
    :parameters ()
    :precondition (forall (?l - lamp) (or (lit ?l) (broken ?l)))
    :effect (and (done)
                 (forall (?l - lamp) (when (not (exists (?m - lamp) (and (lit ?m) (not (= ?m ?l)))))
                                           (broken ?l))))))
"""


def lamps_problem(n: int, goal: str = "(done)") -> str:
    objs = " ".join(f"l{i}" for i in range(n))
    broken = " ".join(f"(broken l{i})" for i in range(0, n, 3))
    return (f"(define (problem lamps{n}) (:domain lamps) (:objects {objs} - lamp)"
            f" (:init (switch-ok l1) {broken}) (:goal {goal}))")


#: the same without the conditional effect (LM-cut refuses conditional effects)
LAMPS_PLAIN = LAMPS[:LAMPS.index("    :effect (and (done)")] + "    :effect (done)))\n"


def lamps_task(n: int, goal: str = "(done)", conditional: bool = True):
    domain = parse_domain(LAMPS if conditional else LAMPS_PLAIN, "lamps.pddl")
    return ground(domain, parse_problem(lamps_problem(n, goal), "lamps-p.pddl", domain))


def test_quantified_and_disjunctive_conditions_make_no_operator_copies():
    n = 40  # the old DNF expansion: 2^40 disjuncts for `finish`
    task = lamps_task(n)
    names = [op.name for op in task.operators]
    assert names.count("(finish)") == 1
    assert len(names) == len(set(names))  # one operator per binding, whatever the condition
    assert sum(op.schema == "light" for op in task.operators) == n
    assert task.axioms and all(h[0].startswith("__cond") for h, _b, _n in task.axioms)
    result = plan(task)
    replay(task, result)
    assert result.search == "lazy-gbfs" and result.heuristic == "lama"  # the default


@pytest.mark.parametrize("goal", ["(done)", "(forall (?l - lamp) (lit ?l))",
                                  "(and (done) (not (exists (?l - lamp) (not (lit ?l)))))"])
def test_every_heuristic_sees_compiled_conditions(goal):
    with pytest.raises(InputError, match="'lmcut' does not support conditional effects"):
        LMCutHeuristic(lamps_task(6, goal))
    task = lamps_task(6, goal, conditional=False)
    for name in ("hadd", "hff", "hmax", "lmcount", "lmcut"):
        h = HEURISTICS[name](task)
        value = h(task.init)
        # the goal needs every unbroken lamp lit (4 of 6) or `finish`: never 0, never a dead end
        assert 0 < value < math.inf, (name, goal, value)
    # admissible ones never exceed the optimal cost
    best = plan(task, config="optimal")
    replay(task, best)
    for factory in (HMaxHeuristic, LMCutHeuristic):
        assert factory(task)(task.init) <= best.cost
    # h^FF counts the lamps to light through the forall (negated derived rules)
    if goal == "(forall (?l - lamp) (lit ?l))":
        assert HFFHeuristic(task)(task.init) == 6 and best.cost == 6


def test_every_configuration_solves_compiled_tasks():
    for conditional in (True, False):
        task = lamps_task(7, conditional=conditional)
        for config in ("lama-first", "lama-fd", "lazy-ff", "ff", "ehc", "wastar", "ucs"):
            replay(task, plan(task, config=config))
    replay(task, plan(task, config="optimal"))


# a grounding blow-up: 60^6 bindings of an action without preconditions
BLOWUP_DOMAIN = """(define (domain blowup) (:requirements :strips :typing) (:types t)
  (:predicates (p ?a ?b ?c ?d ?e ?f - t) (goal-reached))
  (:action a :parameters (?a ?b ?c ?d ?e ?f - t) :precondition (and)
   :effect (p ?a ?b ?c ?d ?e ?f)))"""


def _blowup(tmp_path):
    objs = " ".join(f"o{i}" for i in range(60))
    (tmp_path / "d.pddl").write_text(BLOWUP_DOMAIN)
    (tmp_path / "p.pddl").write_text(f"(define (problem b) (:domain blowup) (:objects {objs} - t)"
                                     " (:init) (:goal (goal-reached)))")
    return str(tmp_path / "d.pddl"), str(tmp_path / "p.pddl")


def test_time_limit_holds_while_grounding(tmp_path):
    domain, problem = _blowup(tmp_path)
    start = time.perf_counter()
    with pytest.raises(LimitReached, match=r"time limit of 1 s reached while grounding"):
        solve_files(domain, problem, time_limit=1.0)
    assert time.perf_counter() - start < 2.5


def test_memory_limit_holds_while_grounding(tmp_path):
    domain, problem = _blowup(tmp_path)
    limit = round(peak_mib() + 60)
    with pytest.raises(LimitReached, match=r"memory limit of \d+ MiB reached while grounding"):
        solve_files(domain, problem, time_limit=60.0, memory_limit=limit)
    assert peak_mib() < limit + 60  # stopped close to the limit


def test_every_phase_checks_the_budget(tmp_path):
    domain = str(REPO / "domain" / "tooluse.pddl")
    sys.path.insert(0, str(REPO / "tools"))
    from gen_problem import problem_text
    (tmp_path / "p.pddl").write_text(problem_text(2))
    with pytest.raises(LimitReached, match="while parsing the domain"):
        solve_files(domain, str(tmp_path / "p.pddl"), time_limit=1e-9)


def test_cli_exits_4_within_the_limits(tmp_path):
    domain, problem = _blowup(tmp_path)
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "tooluse.planning", domain, problem,
                           "--time-limit", "2", "--memory-limit", "500"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 4, proc.stderr
    assert proc.stderr.count("\n") == 1 and "limit" in proc.stderr
    assert time.perf_counter() - start < 5


def test_parsed_problems_keep_the_budget_while_grounding(tmp_path):
    # the scene path (tooluse plan/run WORLD) grounds a built problem with solve_problem
    from tooluse.planning import solve_problem
    domain_file, problem_file = _blowup(tmp_path)
    domain = parse_domain(open(domain_file).read(), domain_file)
    problem = parse_problem(open(problem_file).read(), problem_file, domain)
    start = time.perf_counter()
    with pytest.raises(LimitReached, match="while grounding"):
        solve_problem(domain, problem, time_limit=1.0)
    assert time.perf_counter() - start < 2.5
