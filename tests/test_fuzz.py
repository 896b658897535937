"""Fuzzing the readers of user input: nothing but our own documented errors may escape.

PDDL text, goal strings and scene files, random and mutated. A reader either
accepts the input or raises a ToolUseError (exit code 2 for bad input).
"""

from __future__ import annotations

import tomllib

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.helpers import DEMO_DOMAIN, demo_scene_text
from tooluse.errors import InputError, ToolUseError
from tooluse.planning import parse_domain, parse_goal, parse_problem
from tooluse.scene import load_scene

DOMAIN_TEXT = DEMO_DOMAIN.read_text(encoding="utf-8")
DOMAIN = parse_domain(DOMAIN_TEXT, "tooluse.pddl")
OBJECTS = {"screw1": "screw", "driver1": "tool", "hole1": "hole", "rack1": "rack", "tray1": "spot", "table": "surface"}
TOKENS = ["(", ")", "(", ")", "define", "domain", "problem", ":requirements", ":strips", ":typing", ":action",
          ":parameters", ":precondition", ":effect", ":predicates", ":types", ":objects", ":init", ":goal",
          "and", "not", "or", "forall", "exists", "when", "=", "-", "?x", "?y", "object", "a", "b", ";c\n",
          "either", ":constants", "\n", " ", "\"", "1", "-1", "increase", "total-cost", "\u00e9", "\x00"]
SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _reads_or_raises_ours(fn, *args) -> None:
    try:
        fn(*args)
    except ToolUseError as exc:
        assert isinstance(exc, InputError), f"{type(exc).__name__}: {exc}"
        assert str(exc)  # a message
        assert "\n" not in str(exc).strip(), "an error is one line"


@SETTINGS
@given(st.lists(st.sampled_from(TOKENS), max_size=60).map(" ".join))
def test_random_pddl_token_soup(text: str) -> None:
    _reads_or_raises_ours(parse_domain, text, "fuzz.pddl")
    _reads_or_raises_ours(parse_problem, text, "fuzz.pddl", DOMAIN)


@SETTINGS
@given(st.integers(0, len(DOMAIN_TEXT)), st.integers(0, 40), st.sampled_from(TOKENS + ["", "))", "(("]))
def test_mutated_domain(start: int, length: int, insert: str) -> None:
    text = DOMAIN_TEXT[:start] + insert + DOMAIN_TEXT[start + length :]
    _reads_or_raises_ours(parse_domain, text, "mutated.pddl")


@SETTINGS
@given(st.text(max_size=80))
def test_arbitrary_goal_text(text: str) -> None:
    _reads_or_raises_ours(parse_goal, text, DOMAIN, OBJECTS, "--goal")


@SETTINGS
@given(
    st.lists(
        st.sampled_from(["(", ")", "and", "not", "or", "screwed", "holding", "at", "handempty", "screw1",
                         "hole1", "driver1", "rack1", "nobody", "?x", "exists", "forall", "-", "screw"]),
        max_size=20,
    ).map(" ".join)
)
def test_goal_token_soup(text: str) -> None:
    _reads_or_raises_ours(parse_goal, text, DOMAIN, OBJECTS, "--goal")


SCENE_TEXT = demo_scene_text()
SCENE_LINES = SCENE_TEXT.splitlines()
JUNK = st.sampled_from(['"x"', "-1", "0", "nan", "inf", "[]", "[1, 2]", "[0, 0, 0]", "true", "{}", '""', "1e308", "[nan, 0, 0]"])


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(st.integers(0, len(SCENE_LINES) - 1), JUNK, st.booleans())
def test_mutated_scene(tmp_path_factory, index: int, junk: str, drop: bool) -> None:
    lines = list(SCENE_LINES)
    line = lines[index]
    if drop:
        del lines[index]
    elif "=" in line and not line.lstrip().startswith("#"):
        key = line.split("=", 1)[0]
        lines[index] = f"{key}= {junk}"
    else:
        lines[index] = line + " " + junk
    text = "\n".join(lines) + "\n"
    path = tmp_path_factory.mktemp("fuzz") / "scene.toml"
    path.write_text(text, encoding="utf-8")
    _reads_or_raises_ours(load_scene, path)


def test_fuzz_inputs_are_really_varied() -> None:
    """The mutations above do reach the error paths: a sample of them is rejected."""
    with pytest.raises(ToolUseError):
        parse_domain(DOMAIN_TEXT[:-3], "cut.pddl")
    bad = SCENE_TEXT.replace("pitch = 0.005", "pitch = nan")
    assert tomllib.loads(bad)  # valid TOML, invalid scene
    with pytest.raises(InputError, match="pitch"):
        import tempfile
        from pathlib import Path

        with tempfile.TemporaryDirectory() as d:
            p = Path(d) / "s.toml"
            p.write_text(bad)
            load_scene(p)
