"""ADL, derived predicates and action costs: parsed, compiled, searched and validated."""

from __future__ import annotations

import math

import pytest

from tooluse.errors import InputError, LimitReached, PDDLSemanticError
from tooluse.planning import CONFIGS, ground, parse_domain, parse_problem, plan, validate_plan
from tooluse.planning.pddl.ast import Exists, Forall, Or, When

from .conftest import DATA, load_task


def check(task, result):
    """The plan replays on the task and the validator accepts it with the same cost."""
    state = task.init
    for op in result.actions:
        assert op in task.applicable(state), op.name
        state = task.apply(op, state)
    assert task.is_goal(state)
    v = validate_plan(task, [(op.schema, op.args) for op in result.actions])
    assert v.valid, v.reason
    assert v.cost == result.cost == sum(op.cost for op in result.actions)


@pytest.fixture
def briefcase():
    return load_task("briefcase.pddl", "briefcase-p1.pddl")


@pytest.fixture
def roads():
    return load_task("roads-costs.pddl", "roads-costs-p1.pddl")


@pytest.fixture
def network():
    return load_task("network-derived.pddl", "network-derived-p1.pddl")


def test_adl_constructs_are_read():
    domain = parse_domain((DATA / "briefcase.pddl").read_text(), "briefcase.pddl")
    move = domain.action_map["move"]
    assert any(isinstance(p, Or) for p in move.precondition.parts)  # imply -> or
    assert isinstance(move.effect.parts[2], Forall)
    assert isinstance(move.effect.parts[2].body, When)
    assert domain.action_map["put-in"].params[0].types == ("book", "tool")
    assert domain.constants == {"office": "location"}
    text = move.precondition.parts[2].to_pddl()
    assert "exists" in text and isinstance(move.precondition.parts[2].parts[1].arg, Exists)


def test_conditional_effects_move_what_is_inside(briefcase):
    move = next(o for o in briefcase.operators if o.name == "(move home office)")
    assert move.conditional_effects  # one (when (in ?p) ...) per portable
    conds = {tuple(sorted(c)) for c, _n, _a, _d in move.conditional_effects}
    assert conds == {(("in", "dict"),), (("in", "hammer"),)}
    inside = briefcase.state_from_atoms([("at-case", "home"), ("at", "dict", "home"),
                                         ("at", "hammer", "home"), ("in", "dict")])
    after = briefcase.atoms(briefcase.apply(move, inside))
    assert ("at", "dict", "office") in after and ("at", "hammer", "home") in after
    assert ("at", "dict", "home") not in after


@pytest.mark.parametrize("config", sorted(set(CONFIGS) - {"optimal"}))
def test_briefcase_solved_by_every_config(briefcase, config):
    result = plan(briefcase, config=config, time_limit=30)
    check(briefcase, result)


def test_briefcase_optimal_with_admissible_heuristics(briefcase):
    costs = {h: plan(briefcase, "astar", h).cost for h in ("blind", "hmax")}
    assert costs == {"blind": 7, "hmax": 7}
    assert plan(briefcase, "ucs", "blind").cost == 7
    with pytest.raises(InputError, match="'lmcut' does not support conditional effects"):
        plan(briefcase, "astar", "lmcut")


def test_validator_explains_a_compound_precondition(briefcase):
    steps = [("put-in", ("dict", "home")), ("move", ("home", "office"))]
    result = validate_plan(briefcase, steps)
    assert not result.valid and result.failed_step == 1
    assert "(or (not (open)) (not (exists (?p - portable) (in ?p))))" in result.reason


def test_action_costs_from_functions(roads):
    costs = {op.name: op.cost for op in roads.operators}
    assert costs["(drive a b)"] == 2 and costs["(drive a d)"] == 9 and costs["(fly a e)"] == 20
    for search, heuristic in [("astar", "lmcut"), ("astar", "hmax"), ("ucs", "blind"),
                              ("astar", "blind")]:
        result = plan(roads, search, heuristic)
        check(roads, result)
        assert result.cost == 6, (search, heuristic)
    assert [op.name for op in plan(roads, config="optimal").actions] == [
        "(drive a b)", "(drive b c)", "(drive c e)"]


def test_costs_count_only_with_the_metric():
    domain = parse_domain((DATA / "roads-costs.pddl").read_text(), "roads-costs.pddl")
    text = (DATA / "roads-costs-p1.pddl").read_text().replace(
        "(:metric minimize (total-cost))", "")
    task = ground(domain, parse_problem(text, "p.pddl", domain))
    assert {op.cost for op in task.operators} == {1}
    assert plan(task, "astar", "lmcut").cost == 1  # (fly a e)


def test_missing_cost_value_is_an_error():
    domain = parse_domain((DATA / "roads-costs.pddl").read_text(), "roads-costs.pddl")
    text = (DATA / "roads-costs-p1.pddl").read_text().replace("(= (length a d) 9)", "")
    with pytest.raises(InputError, match=r"needs \(length a d\), which has no value in :init"):
        ground(domain, parse_problem(text, "p.pddl", domain))


def test_derived_predicates_by_stratified_fixpoint(network):
    assert network.axioms
    atoms = network.atoms(network.init)
    assert ("powered", "n1") in atoms and ("powered", "n2") not in atoms
    assert ("isolated", "n3") in atoms and ("isolated", "n1") not in atoms
    repair = next(o for o in network.operators if o.name == "(repair n2)")
    after = network.atoms(network.apply(repair, network.init))
    assert ("powered", "n3") in after and ("isolated", "n3") not in after
    assert ("isolated", "n4") in after  # n4 is still broken
    for config in ("lama-first", "lazy-ff", "ff", "optimal", "ucs"):
        result = plan(network, config=config)
        check(network, result)
    assert plan(network, config="optimal").cost == 2


def test_disjunctive_goal_part_becomes_a_derived_fact(network):
    # (and (on n3) (or (on n4) (isolated n4))): the disjunction is one new derived fact
    # with a rule per disjunct; the rest of the goal stays as it is
    derived = [g for g in network.goal if g[0].startswith("__cond")]
    assert len(network.goal) == 2 and ("on", "n3") in network.goal and len(derived) == 1
    rules = [(sorted(body), sorted(neg)) for head, body, neg in network.axioms
             if head == derived[0]]
    assert sorted(rules) == [([("isolated", "n4")], []), ([("on", "n4")], [])]


def test_unstratifiable_and_misused_derived_predicates():
    text = (DATA / "network-derived.pddl").read_text()
    bad = text.replace("(:derived (isolated ?n - node) (not (powered ?n)))",
                       "(:derived (isolated ?n - node) (not (isolated ?n)))")
    domain = parse_domain(bad, "bad.pddl")
    problem = parse_problem((DATA / "network-derived-p1.pddl").read_text(), "p.pddl", domain)
    with pytest.raises(PDDLSemanticError, match="not stratifiable"):
        ground(domain, problem)
    bad = text.replace(":effect (on ?n))", ":effect (powered ?n))")
    with pytest.raises(PDDLSemanticError, match="derived predicate 'powered' cannot be an effect"):
        parse_domain(bad, "bad.pddl")


def test_quantifier_expansion_is_guarded():
    domain = parse_domain((DATA / "briefcase.pddl").read_text(), "briefcase.pddl")
    problem = parse_problem((DATA / "briefcase-p1.pddl").read_text(), "p.pddl", domain)
    with pytest.raises(LimitReached, match="more than 3 ground operators"):
        ground(domain, problem, max_operators=3)


def test_heuristics_on_adl_tasks_are_finite_and_zero_at_goals(briefcase, network, roads):
    from tooluse.planning import HEURISTICS
    for task in (briefcase, network, roads):
        for name, factory in HEURISTICS.items():
            if name == "lmcut" and task.has_conditional_effects:
                continue
            h = factory(task)
            assert h(task.init) < math.inf, (task.name, name)
        result = plan(task, config="lazy-ff")
        state = task.init
        for op in result.actions:
            state = task.apply(op, state)
        for name in ("hmax", "hadd", "hff"):
            assert HEURISTICS[name](task)(state) == 0, (task.name, name)
