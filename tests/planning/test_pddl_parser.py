"""Reading PDDL: the AST of good files, the position and wording of errors in bad ones."""

from __future__ import annotations

import pytest

from tooluse.errors import PDDLSemanticError, PDDLSyntaxError, UnknownName
from tooluse.planning import parse_domain, parse_problem
from tooluse.planning.pddl.ast import And, AtomFormula, Not
from tooluse.planning.pddl.lexer import tokenize

from .conftest import DATA, TOOLUSE_DOMAIN

GOOD = """\
(define (domain d)                        ; line 1
  (:requirements :strips :typing)
  (:types a b - c)
  (:predicates (p ?x - a) (q ?x - c))
  (:action act
    :parameters (?x - a)
    :precondition (and (p ?x))
    :effect (and (q ?x) (not (p ?x)))))
"""


def lines_of(text: str, line: int, old: str, new: str) -> str:
    """``text`` with ``old`` replaced by ``new`` on (1-based) ``line`` only."""
    rows = text.split("\n")
    assert old in rows[line - 1]
    rows[line - 1] = rows[line - 1].replace(old, new, 1)
    return "\n".join(rows)


def test_tokens_carry_line_and_column_and_are_lowercased():
    tokens = tokenize("(Define ; comment (\n  (DOMAIN X))")
    assert [(t.text, t.line, t.column) for t in tokens] == [
        ("(", 1, 1), ("define", 1, 2), ("(", 2, 3), ("domain", 2, 4), ("x", 2, 11),
        (")", 2, 12), (")", 2, 13)]


def test_good_domain_ast():
    d = parse_domain(GOOD, "d.pddl")
    assert d.name == "d"
    assert d.types == {"object": None, "a": "c", "b": "c", "c": "object"}
    assert d.is_subtype("a", "c") and not d.is_subtype("c", "a")
    (act,) = d.actions
    assert act.precondition == And((AtomFormula("p", ("?x",)),))
    assert act.effect == And((AtomFormula("q", ("?x",)), Not(AtomFormula("p", ("?x",)))))


def test_tooluse_domain_parses():
    d = parse_domain(TOOLUSE_DOMAIN.read_text(), "tooluse.pddl")
    assert [a.name for a in d.actions] == [
        "pick", "place", "insert", "release", "grasp-tool", "engage", "drive", "disengage",
        "return-tool"]
    assert d.ancestors("rack") == ("rack", "region", "object")
    assert d.requirements == (":strips", ":typing", ":negative-preconditions", ":equality",
                              ":disjunctive-preconditions", ":universal-preconditions",
                              ":conditional-effects")
    assert d.predicates["obstructs"] is not None  # learnt by refinement (docs/refinement.md)


def test_missing_paren_points_at_the_next_section():
    bad = lines_of(GOOD, 4, "(q ?x - c))", "(q ?x - c)")
    with pytest.raises(PDDLSyntaxError) as info:
        parse_domain(bad, "d.pddl")
    assert str(info.value) == "d.pddl:5:3: expected ')' but found '(:action'"
    assert (info.value.line, info.value.column) == (5, 3)


def test_missing_paren_at_end_of_file():
    with pytest.raises(PDDLSyntaxError, match=r"^d.pddl:1:30: expected '\)' but found end of file"):
        parse_domain("(define (domain d) (:types a)", "d.pddl")


def test_extra_paren():
    with pytest.raises(PDDLSyntaxError, match=r"^d.pddl:8:40: unexpected '\)'"):
        parse_domain(GOOD.rstrip() + ")", "d.pddl")


def test_unknown_predicate_in_precondition():
    bad = lines_of(GOOD, 7, "(p ?x)", "(pp ?x)")
    with pytest.raises(PDDLSemanticError) as info:
        parse_domain(bad, "d.pddl")
    assert str(info.value) == ("d.pddl:7:25: unknown predicate 'pp' in precondition of action "
                               "'act'; valid choices: p, q")
    assert isinstance(info.value, UnknownName) and info.value.available == ["p", "q"]


def test_unknown_type_in_parameters():
    bad = lines_of(GOOD, 6, "?x - a", "?x - aa")
    with pytest.raises(PDDLSemanticError, match=r"^d.pddl:6:23: unknown type 'aa' in parameters "
                                                r"of action 'act'; valid choices: a, b, c, object"):
        parse_domain(bad, "d.pddl")


def test_wrong_arity():
    bad = lines_of(GOOD, 8, "(q ?x)", "(q ?x ?x)")
    with pytest.raises(PDDLSemanticError, match=r"^d.pddl:8:18: predicate 'q' takes 1 argument "
                                                r"\(q \?x - c\) but got 2 in effect of action 'act'"):
        parse_domain(bad, "d.pddl")


def test_unknown_variable():
    bad = lines_of(GOOD, 7, "(p ?x)", "(p ?y)")
    with pytest.raises(UnknownName, match=r"^d.pddl:7:27: unknown variable '\?y'"):
        parse_domain(bad, "d.pddl")


def test_incompatible_variable_type():
    bad = lines_of(GOOD, 4, "(p ?x - a)", "(p ?x - b)")
    with pytest.raises(PDDLSemanticError, match=r"^d.pddl:7:27: argument 1 of \(p \?x - b\) must "
                                                r"be of type b, but '\?x' is of type a"):
        parse_domain(bad, "d.pddl")


@pytest.mark.parametrize("requirement", [":fluents", ":numeric-fluents", ":durative-actions",
                                         ":timed-initial-literals", ":preferences"])
def test_unsupported_requirement(requirement):
    bad = lines_of(GOOD, 2, ":typing", f":typing {requirement}")
    with pytest.raises(PDDLSemanticError) as info:
        parse_domain(bad, "d.pddl")
    assert str(info.value).startswith(f"d.pddl:2:34: requirement '{requirement}' is not supported")


@pytest.mark.parametrize("construct,keyword,requirement", [
    ("(< (f) 2)", "<", ":numeric-fluents"),
    ("(>= (f) 2)", ">=", ":numeric-fluents"),
    ("(preference p1 (p ?x))", "preference", ":preferences"),
])
def test_unsupported_connective_in_precondition(construct, keyword, requirement):
    bad = lines_of(GOOD, 7, "(and (p ?x))", construct)
    with pytest.raises(PDDLSemanticError, match=rf"^d.pddl:7:19: '{keyword}' needs the requirement "
                                                rf"{requirement}, which is not supported"):
        parse_domain(bad, "d.pddl")


def test_unsupported_effects_and_sections():
    bad = lines_of(GOOD, 8, "(q ?x)", "(decrease (total-cost) 1)")
    with pytest.raises(PDDLSemanticError, match=r"^d.pddl:8:18: 'decrease' needs the requirement "
                                                r":numeric-fluents"):
        parse_domain(bad, "d.pddl")
    bad = lines_of(GOOD, 8, "(q ?x)", "(increase (fuel) 1)")
    with pytest.raises(PDDLSemanticError, match=r"^d.pddl:8:28: only '\(increase \(total-cost\)"):
        parse_domain(bad, "d.pddl")
    bad = lines_of(GOOD, 4, "(:predicates", "(:durative-action x) (:predicates")
    with pytest.raises(PDDLSemanticError, match=r"^d.pddl:4:3: ':durative-action' needs the "
                                                r"requirement :durative-actions"):
        parse_domain(bad, "d.pddl")


def test_unknown_action_keyword():
    bad = lines_of(GOOD, 7, ":precondition", ":pre")
    with pytest.raises(PDDLSemanticError, match=r"^d.pddl:7:5: unknown keyword ':pre' in action "
                                                r"'act'"):
        parse_domain(bad, "d.pddl")


def test_either_types_and_untyped_domains():
    d = parse_domain("(define (domain e) (:types a b) (:predicates (p ?x - (either a b)))"
                     "(:action go :parameters (?x - a) :precondition (p ?x) :effect (not (p ?x))))")
    assert d.predicates["p"].params[0].types == ("a", "b")
    untyped = parse_domain((DATA / "gripper.pddl").read_text().replace(" - room", "")
                           .replace(" - ball", "").replace(" - gripper", "")
                           .replace(" - object", "").replace(":typing", ""))
    assert all(p.types == ("object",) for p in untyped.predicates["at"].params)


PROBLEM = """\
(define (problem p1)
  (:domain d)
  (:objects x1 - a x2 - b)
  (:init (p x1) (q x2))
  (:goal (and (q x1) (not (p x1)))))
"""


def test_problem_parses():
    d = parse_domain(GOOD, "d.pddl")
    p = parse_problem(PROBLEM, "p.pddl", d)
    assert p.objects == {"x1": "a", "x2": "b"}
    assert p.init == {("p", "x1"), ("q", "x2")}


@pytest.mark.parametrize("line,old,new,pattern", [
    (2, "(:domain d)", "(:domain other)", r"^p.pddl:2:12: problem is for domain 'other'"),
    (4, "(p x1)", "(p x3)", r"^p.pddl:4:13: unknown object 'x3' in :init; valid choices: x1, x2"),
    (4, "(p x1)", "(p x2)", r"^p.pddl:4:13: argument 1 of \(p \?x - a\) must be of type a, but "
                            r"'x2' is of type b \(objects of type a: x1\)"),
    (3, "x2 - b", "x2 - bb", r"^p.pddl:3:25: unknown type 'bb' in :objects"),
    (5, "(q x1)", "(r x1)", r"^p.pddl:5:16: unknown predicate 'r' in goal; valid choices: p, q"),
    (5, "(:goal", "(:metric maximize (total-cost)) (:goal", r"^p.pddl:5:3: only '\(:metric minimize"),
])
def test_problem_errors(line, old, new, pattern):
    d = parse_domain(GOOD, "d.pddl")
    with pytest.raises(PDDLSemanticError, match=pattern):
        parse_problem(lines_of(PROBLEM, line, old, new), "p.pddl", d)


# The lexer before it went line by line: the new one must give the same tokens.
_REFERENCE_TOKEN = __import__("re").compile(
    r"(?P<ws>[ \t\r\f\v]+)|(?P<nl>\n)|(?P<comment>;[^\n]*)|(?P<paren>[()])|(?P<name>[^\s();]+)")


def _reference_tokens(text: str) -> list[tuple[str, str, int, int]]:
    out, line, line_start = [], 1, 0
    for m in _REFERENCE_TOKEN.finditer(text):
        if m.lastgroup == "nl":
            line, line_start = line + 1, m.end()
        elif m.lastgroup == "paren":
            out.append((m.group(), m.group(), line, m.start() - line_start + 1))
        elif m.lastgroup == "name":
            out.append(("name", m.group().lower(), line, m.start() - line_start + 1))
    return out


def test_tokenize_matches_the_reference_lexer_on_random_text() -> None:
    import random

    rng = random.Random(7)
    alphabet = ["(", ")", " ", "\t", "\n", "\r", ";", "a", "B", "?x", "-", "İ", "ß", "\u2028",
                "\x85", "\xa0", "é", "1.5", "\f", "\v"]
    for _ in range(500):
        text = "".join(rng.choice(alphabet) for _ in range(rng.randrange(60)))
        got = [(t.kind, t.text, t.line, t.column) for t in tokenize(text)]
        assert got == _reference_tokens(text), repr(text)


def test_tokenize_matches_the_reference_lexer_on_the_benchmarks() -> None:
    from pathlib import Path

    repo = Path(__file__).resolve().parents[2]
    files = sorted(Path(__file__).parent.glob("data/**/*.pddl")) + sorted((repo / "domain").glob("*.pddl"))
    assert len(files) >= 15
    for f in files:
        text = f.read_bytes().decode("utf-8")  # CRLF kept: data/ferry-crlf*.pddl has them
        assert [(t.kind, t.text, t.line, t.column) for t in tokenize(text)] == \
            _reference_tokens(text), f


def test_ipc_layout_with_crlf_tabs_form_feeds_and_mixed_case_plans() -> None:
    from tooluse.planning import ground, plan, validate_plan

    from .conftest import DATA

    text = (DATA / "ferry-crlf.pddl").read_bytes().decode("utf-8")
    assert "\r\n" in text and "\t" in text and "\f" in text
    domain = parse_domain(text, "ferry-crlf.pddl")
    assert domain.name == "ferry" and sorted(a.name for a in domain.actions) == ["board", "debark", "sail"]
    problem_text = (DATA / "ferry-crlf-p1.pddl").read_bytes().decode("utf-8")
    problem = parse_problem(problem_text, "ferry-crlf-p1.pddl", domain)
    task = ground(domain, problem)
    result = plan(task, search="astar", heuristic="lmcut")
    assert len(result.actions) == 9  # c1 over, c3 back, c2 over: each board, sail, debark
    assert validate_plan(task, [(op.schema, op.args) for op in result.actions]).valid
