"""The relaxed exploration in C (``heuristics/_explore.c``) against the Python loop it
accelerates: the same costs and the same best supporters on every state, so the same
heuristic values, preferred operators and searches."""

from __future__ import annotations

import random
import shutil
import sysconfig

import pytest

from tooluse.planning import Task, ground, parse_domain, parse_problem, plan
from tooluse.planning.heuristics import relaxed as relaxed_module
from tooluse.planning.heuristics.relaxed import INF, RelaxedTask
from tooluse.planning.heuristics.relaxed_loops import buckets, extract, heap

from .conftest import REPO, load_task

ADL = REPO / "tools" / "data" / "adl"

CASES = [("gripper.pddl", "gripper-p3.pddl"),                 # STRIPS
         ("blocks-neg.pddl", "blocks-neg-p3.pddl"),           # negative preconditions
         ("roads-costs.pddl", "roads-costs-p1.pddl"),         # action costs
         ("network-derived.pddl", "network-derived-p1.pddl"),  # derived predicates
         ("locks.pddl", "locks-unreachable.pddl")]            # goal not reachable
ADL_CASES = [("assembly", "task01.pddl"), ("miconic-fulladl", "task02.pddl"),
             ("optical-telegraphs", "task01.pddl"), ("trucks", "task02.pddl")]


def load_adl(domain: str, problem: str) -> Task:
    folder = ADL / domain
    parsed = parse_domain((folder / "domain.pddl").read_text(), "domain.pddl")
    return ground(parsed, parse_problem((folder / problem).read_text(), problem, parsed))


def walk_states(task: Task, n: int, seed: int) -> list[int]:
    """Init and the states of random walks from it (restarting at dead ends)."""
    rng = random.Random(seed)
    states, state = [task.init], task.init
    while len(states) < n:
        ops = task.applicable(state)
        if not ops or rng.random() < 0.05:
            state = task.init
            continue
        state = task.apply(rng.choice(ops), state)
        states.append(state)
    return states


def pair(task: Task) -> tuple[RelaxedTask, RelaxedTask]:
    fast, slow = RelaxedTask(task), RelaxedTask(task, accelerated=False)
    assert fast.accelerated and not slow.accelerated
    return fast, slow


def compiler_found() -> bool:
    cc = (sysconfig.get_config_var("CC") or "cc").split()[0]
    return shutil.which(cc) is not None


def test_the_extension_is_built_where_a_compiler_is():
    if not compiler_found():
        pytest.skip("no C compiler: the pure-Python exploration runs (documented fallback)")
    assert relaxed_module.Explorer is not None, \
        "a C compiler is on PATH but tooluse/planning/heuristics/_explore.c was not built"


def check_same(task: Task, states: list[int]) -> None:
    fast, slow = pair(task)
    rng = random.Random(7)
    n = fast.n_base
    for s in states:
        custom = tuple(rng.sample(range(n), min(n, 3)))
        for goals in (None, (), custom, custom + custom[:1]):
            for additive in (True, False):
                a = fast.explore(s, additive, goals)
                b = slow.explore(s, additive, goals)
                assert a.cost == b.cost, (s, goals, additive)
                assert a.supporter == b.supporter, (s, goals, additive)
                assert all(type(c) is int or c == INF for c in a.cost)
        assert fast.relaxed_plan(s) == slow.relaxed_plan(s) == extract(slow, slow.explore(s, True))
        a_pref, b_pref = fast.relaxed_plan_preferred(s), slow.relaxed_plan_preferred(s)
        assert (a_pref is None) == (b_pref is None)
        if a_pref is not None and b_pref is not None:
            assert a_pref[:2] == b_pref[:2]
            assert len(set(a_pref[2])) == len(a_pref[2]) and len(set(a_pref[3])) == len(a_pref[3])
            assert set(a_pref[2]) == set(b_pref[2]) and set(a_pref[3]) == set(b_pref[3])
            applicable = {op.index for op in task.applicable(s)}
            assert set(a_pref[2]) | set(a_pref[3]) <= applicable


@pytest.mark.parametrize("files", CASES, ids=lambda f: f[0] if isinstance(f, tuple) else f)
def test_heap_settles_as_the_buckets(files):
    """The Python heap (fractional or huge costs) settles facts in the buckets' order."""
    task = load_task(*files)
    slow = RelaxedTask(task, accelerated=False)
    for s in walk_states(task, 100, seed=3):
        state = slow.extend(s)
        for additive in (True, False):
            for goal, left in ((slow.is_goal, len(slow.goal)), (bytes(slow.n_facts), -1)):
                a = buckets(slow, state, additive, goal, left)
                b = heap(slow, state, additive, goal, left)
                assert a is not None
                assert (a.cost, a.supporter) == (b.cost, b.supporter)


@pytest.mark.skipif(relaxed_module.Explorer is None, reason="C exploration not compiled")
@pytest.mark.parametrize("files", CASES, ids=lambda f: f[0] if isinstance(f, tuple) else f)
def test_same_costs_and_supporters_as_python(files):
    task = load_task(*files)
    check_same(task, walk_states(task, 150, seed=1))


@pytest.mark.skipif(relaxed_module.Explorer is None, reason="C exploration not compiled")
@pytest.mark.parametrize("case", ADL_CASES, ids=lambda c: c[0] if isinstance(c, tuple) else c)
def test_same_costs_and_supporters_on_adl_tasks(case):
    """Compiled ADL: axioms, complement facts of negated conditions, conditional effects."""
    task = load_adl(*case)
    check_same(task, walk_states(task, 60, seed=2))


@pytest.mark.skipif(relaxed_module.Explorer is None, reason="C exploration not compiled")
def test_same_search_with_and_without_c(monkeypatch):
    """The default configuration expands the same states and returns the same plan."""
    task = load_adl("trucks", "task02.pddl")
    fast = plan(task, time_limit=120)
    monkeypatch.setattr(relaxed_module, "Explorer", None)
    again = load_adl("trucks", "task02.pddl")  # a new task: a new shared RelaxedTask
    assert not RelaxedTask.of(again).accelerated
    slow = plan(again, time_limit=120)
    assert [op.name for op in fast.actions] == [op.name for op in slow.actions]
    assert fast.stats.expanded == slow.stats.expanded
    assert fast.stats.evaluated == slow.stats.evaluated


@pytest.mark.skipif(relaxed_module.Explorer is None, reason="C exploration not compiled")
def test_bad_input_is_refused():
    Explorer = relaxed_module.Explorer
    with pytest.raises(ValueError, match="index 5 outside 0..0"):
        Explorer([[5], []], [[0]], [1])
    with pytest.raises(ValueError, match="one cost per group"):
        Explorer([[0], []], [[1]], [1, 2])
    with pytest.raises(OverflowError, match="outside 0..2\\^40"):
        Explorer([[0], []], [[1]], [-1])
    explorer = Explorer([[0], []], [[1]], [3])
    with pytest.raises(ValueError, match="does not match"):
        explorer.run(b"\x01\x00", True, b"\x00\x01", 1)
    with pytest.raises(ValueError, match="outside the relaxed task"):
        explorer.run(b"\x04", True, b"\x00\x01", 1)
    assert explorer.run(b"\x01", True, b"\x00\x01", 1) == ([0, 3], [-1, 0])
    assert explorer.run(b"\x00", True, b"\x00\x01", 1) == ([INF, INF], [-1, -1])
    assert explorer.plan(b"\x01", b"\x00\x01", 1, (1,)) == ([0], [1])
    assert explorer.plan(b"\x00", b"\x00\x01", 1, (1,)) is None
    with pytest.raises(ValueError, match="goal fact 7 outside 0..1"):
        explorer.plan(b"\x01", b"\x00\x01", 1, (7,))
    with pytest.raises(TypeError):
        explorer.plan(b"\x01", b"\x00\x01", 1, [1])
    with pytest.raises(ValueError, match="need the groups' owners"):
        explorer.plan(b"\x01", b"\x00\x01", 1, (1,), True)
    with pytest.raises(ValueError, match="one operator index per group"):
        Explorer([[0], []], [[1]], [3], [0, 1])
    owned = Explorer([[0], []], [[1]], [3], [0])
    assert owned.plan(b"\x01", b"\x00\x01", 1, (1,), True) == ([0], [1], [0], [0])
    assert owned.plan(b"\x00", b"\x00\x01", 1, (1,), True) is None


CHAIN_DOMAIN = """(define (domain chain) (:requirements :typing :action-costs)
  (:types node) (:predicates (a ?x - node) (b ?x - node) (next ?x ?y - node))
  (:functions (total-cost) - number)
  (:action step :parameters (?x ?y - node) :precondition (and (a ?x) (b ?x) (next ?x ?y))
   :effect (and (a ?y) (b ?y) (increase (total-cost) 1099511627776))))"""


def chain_task(k: int) -> Task:
    """h^add doubles along the chain: h(a_{i+1}) = 2 h(a_i) + 2^40."""
    nodes = " ".join(f"n{i}" for i in range(k + 1))
    nexts = " ".join(f"(next n{i} n{i + 1})" for i in range(k))
    problem = (f"(define (problem c) (:domain chain) (:objects {nodes} - node) "
               f"(:init (a n0) (b n0) {nexts} (= (total-cost) 0)) (:goal (a n{k})) "
               f"(:metric minimize (total-cost)))")
    domain = parse_domain(CHAIN_DOMAIN, "chain.pddl")
    return ground(domain, parse_problem(problem, "chain-p.pddl", domain))


def test_huge_costs_explore_exactly_in_python():
    """Costs past the buckets' range go to the heap: exact, and no list per cost value."""
    task = chain_task(30)
    slow = RelaxedTask(task, accelerated=False)
    found = slow.explore(task.init, True)
    assert found.cost[slow.goal[0]] == (2 ** 30 - 1) * (1 << 40)


@pytest.mark.skipif(relaxed_module.Explorer is None, reason="C exploration not compiled")
def test_sums_over_the_int64_range_fall_back_to_python():
    """Past 2^62 the C loop stops (OverflowError) and the Python heap, with unbounded
    integers, gives the exact costs."""
    task = chain_task(30)
    fast, slow = pair(task)
    with pytest.raises(OverflowError, match="over 2\\^62"):
        explorer = relaxed_module.Explorer(fast.pre_of, fast.add, fast.op_cost)
        explorer.run(task.init.to_bytes((fast.n_facts + 7) // 8, "little"), True, fast.is_goal, 1)
    plan = fast.relaxed_plan(task.init)
    assert plan == slow.relaxed_plan(task.init) and plan is not None and len(plan[0]) == 30
    assert fast.relaxed_plan_preferred(task.init) == slow.relaxed_plan_preferred(task.init)
    a, b = fast.explore(task.init, True), slow.explore(task.init, True)
    assert a.cost == b.cost and a.supporter == b.supporter
    assert a.cost[fast.goal[0]] == (2 ** 30 - 1) * (1 << 40)
    h_max = fast.explore(task.init, False)  # 30 * 2^40: no overflow, computed in C
    assert h_max.cost == slow.explore(task.init, False).cost
    assert max(c for c in h_max.cost if c != INF) == 30 * (1 << 40)
