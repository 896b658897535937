"""``python -m tooluse.planning``: the quick argument reader agrees with argparse."""

from __future__ import annotations

import pytest

from tooluse.planning import __main__ as cli

READ_QUICKLY = [
    ["d.pddl", "p.pddl"],
    ["d.pddl", "p.pddl", "--config", "lama-first", "-o", "plan.txt", "--json"],
    ["--json", "d.pddl", "--stats", "p.pddl"],
    ["d", "p", "--search", "astar", "--heuristic", "lmcut", "--weight", "3"],
    ["d", "p", "--time-limit", "1.5", "--memory-limit", "512", "--output", "x"],
    ["d", "p", "--config", "ff", "--config", "ucs"],
    ["", "p"],
]
LEFT_TO_ARGPARSE = [
    ["d", "p", "--config=ff"],
    ["d", "p", "--conf", "ff"],
    ["d", "p", "--weight", "-1"],
    ["d", "p", "--weight", "heavy"],
    ["d", "p", "--config", "nope"],
    ["d", "p", "-o"],
    ["d", "p", "--", "x"],
    ["d"],
    ["d", "p", "q"],
    ["-h"],
]


@pytest.mark.parametrize("argv", READ_QUICKLY)
def test_quick_args_equal_argparse(argv: list[str]) -> None:
    quick = cli.quick_args(argv)
    assert quick is not None
    assert vars(quick) == vars(cli.build_parser().parse_args(argv))


@pytest.mark.parametrize("argv", LEFT_TO_ARGPARSE)
def test_unusual_command_lines_go_to_argparse(argv: list[str]) -> None:
    assert cli.quick_args(argv) is None


def test_argparse_still_reports_errors(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as info:
        cli.main(["d", "p", "--config", "nope"])
    assert info.value.code == 2
    assert "invalid choice: 'nope'" in capsys.readouterr().err


def test_quick_path_does_not_import_argparse() -> None:
    import subprocess
    import sys

    code = ("import sys, tooluse.planning.__main__ as m; m.quick_args(['d', 'p', '--json']); "
            "m.json_text({'plan': ['(a b)'], 'cost': 2.5, 'h': None}); "
            "print('argparse' in sys.modules, 'json' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.split()
    assert out == ["False", "False"]


def _random_value(rng, depth: int = 0) -> object:
    kinds = ["int", "float", "str", "none", "bool"] + (["list", "dict", "tuple"] if depth < 3 else [])
    kind = rng.choice(kinds)
    if kind == "int":
        return rng.choice([0, -3, 7, 2 ** 70, rng.randrange(-10 ** 6, 10 ** 6)])
    if kind == "float":
        return rng.choice([0.5, -0.0, 1e-7, 1e22, 3.0, float("nan"), float("inf"), rng.random()])
    if kind == "str":
        return "".join(rng.choice(["a", " ", "(", '"', "\\", "\n", "é", "\x7f", "\x01", "Z"])
                       for _ in range(rng.randrange(6)))
    if kind == "none":
        return None
    if kind == "bool":
        return rng.random() < 0.5
    items = [_random_value(rng, depth + 1) for _ in range(rng.randrange(4))]
    if kind == "list":
        return items
    if kind == "tuple":
        return tuple(items)
    keys = [rng.choice(["k", "plan", "é", 'q"', 3]) for _ in items]
    return dict(zip(keys, items))


def test_json_text_equals_json_dumps() -> None:
    import json
    import random

    rng = random.Random(11)
    for _ in range(3000):
        value = _random_value(rng)
        assert cli.json_text(value) == json.dumps(value), repr(value)


def test_json_summary_of_a_real_plan(tmp_path) -> None:
    import json

    from tooluse.planning import solve_files

    from .conftest import DATA

    _task, result = solve_files(str(DATA / "gripper.pddl"), str(DATA / "gripper-p2.pddl"),
                                config="lama-first")
    summary = result.summary()
    assert cli.json_text(summary) == json.dumps(summary)
    assert json.loads(cli.json_text(summary))["plan"] == [op.name for op in result.actions]
