"""The top-level Python API: its names, its cheap import, its option checks."""

from __future__ import annotations

import subprocess
import sys

import pytest

import tooluse
from tooluse.errors import InputError, UnknownName

SCENE = "worlds/screwdriver.toml"


def test_every_public_name_exists_and_is_listed() -> None:
    for name in tooluse.__all__:
        assert getattr(tooluse, name) is not None, name
    assert set(tooluse.__all__) <= set(dir(tooluse))
    assert len(set(tooluse.__all__)) == len(tooluse.__all__)
    with pytest.raises(AttributeError, match="no attribute 'nothing'"):
        tooluse.nothing  # noqa: B018


def test_exported_errors_are_the_one_hierarchy() -> None:
    for name in tooluse.__all__:
        value = getattr(tooluse, name)
        if isinstance(value, type) and issubclass(value, BaseException):
            assert issubclass(value, tooluse.ToolUseError), name


def _loaded_after(code: str) -> set[str]:
    probe = f"import sys\n{code}\nprint(','.join(sorted(sys.modules)))"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    return set(out.stdout.strip().split(","))


def test_import_tooluse_loads_neither_numpy_nor_dart() -> None:
    loaded = _loaded_after("import tooluse")
    assert not loaded & {"numpy", "dartpy", "tooluse.execution", "tooluse.planning"}


def test_reading_a_report_loads_no_numpy() -> None:
    loaded = _loaded_after("import tooluse\ntooluse.load_report\ntooluse.Report\ntooluse.ToolUseError")
    assert not loaded & {"numpy", "dartpy", "tooluse.execution"}


def test_loading_a_scene_loads_no_dart() -> None:
    loaded = _loaded_after(f"import tooluse\ntooluse.load_scene({SCENE!r})")
    assert "tooluse.scene" in loaded and "dartpy" not in loaded


def test_load_scene_names_the_file() -> None:
    with pytest.raises(InputError, match="no-such.toml"):
        tooluse.load_scene("no-such.toml")


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: tooluse.plan(SCENE, serach="gbfs"), r"unknown planner option 'serach'; valid choices: .*search"),
        (lambda: tooluse.plan(SCENE, time_limit=0), r"time_limit: expected a positive number, got 0"),
        (lambda: tooluse.plan(SCENE, memory_limit="lots"), r"memory_limit: expected a positive number"),
        (lambda: tooluse.run(SCENE, replans=2), r"unknown run option 'replans'; valid choices: .*max_replans"),
        (lambda: tooluse.run(SCENE, skills=["pick"]), r"skills: expected a mapping"),
        (lambda: tooluse.run(SCENE, skills={"pick": 3}), r"skills: 'pick': expected a callable"),
        (lambda: tooluse.run(SCENE, faults=["wobble@1"]), r"--fault 'wobble@1'"),
    ],
)
def test_bad_options_are_refused_before_anything_runs(call, match) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(InputError, match=match):
        call()


def test_unknown_option_lists_the_choices() -> None:
    with pytest.raises(UnknownName) as info:
        tooluse.plan(SCENE, heuristics="hff")
    assert info.value.name == "heuristics" and "heuristic" in info.value.available
    assert info.value.exit_code == 2


def test_plan_takes_a_path_and_planner_options() -> None:
    planned = tooluse.plan(SCENE, goal="(holding screw1)", search="astar", heuristic="hmax")
    assert [op.name for op in planned.plan.actions] == ["(pick screw1 tray1)"]
    assert planned.plan.search == "astar" and planned.plan.heuristic == "hmax"
    assert ("handempty",) in planned.init_facts


def test_an_action_without_a_skill_stops_the_run_naming_it(tmp_path) -> None:  # type: ignore[no-untyped-def]
    import dataclasses
    from pathlib import Path

    text = Path("domain/tooluse.pddl").read_text(encoding="utf-8").rstrip()
    grab = ("(:action grab :parameters (?s - screw ?p - region) :precondition (and (handempty) (at ?s ?p))"
            " :effect (and (holding ?s) (not (at ?s ?p)) (not (handempty)) (clear ?p)))")
    domain = tmp_path / "grab.pddl"
    start, end = text.index("(:action pick"), text.index("; Put what the hand holds")
    domain.write_text(text[:start] + text[end:-1] + grab + ")\n")  # pick renamed to grab
    scene = dataclasses.replace(tooluse.load_scene(SCENE), domain=domain)
    with pytest.raises(UnknownName, match=r"unknown skill for action 'grab'; valid choices: .*pick") as info:
        tooluse.run(scene, goal="(holding screw1)")
    report = info.value.report
    assert isinstance(report, tooluse.Report)
    assert report.plan == ("(grab screw1 tray1)",) and report.error_type == "UnknownName"
    assert report.exit_code == 2


def test_plain_pddl_planning_from_the_command_line_loads_neither_numpy_nor_dart() -> None:
    code = (
        "import contextlib, io\n"
        "from tooluse.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        "    assert main(['plan', '--domain', 'tests/planning/data/gripper.pddl',\n"
        "                 '--problem', 'tests/planning/data/gripper-p2.pddl']) == 0"
    )
    loaded = _loaded_after(code)
    assert "tooluse.planning" in loaded
    assert not loaded & {"numpy", "dartpy", "scipy", "matplotlib", "tooluse.sim", "tooluse.execution"}


@pytest.mark.parametrize("module", ["tooluse.api", "tooluse.outputs", "tooluse.errors"])
def test_every_name_in_a_modules_all_exists(module: str) -> None:
    import importlib

    mod = importlib.import_module(module)
    missing = [name for name in mod.__all__ if not hasattr(mod, name)]
    assert missing == []
