"""Hostile command lines: argparse errors and option values, one line each (exit 2)."""

from __future__ import annotations

import pytest

from tests.helpers import DEMO_SCENE
from tests.hostile.conftest import assert_refused

CASES = [
    (["run", DEMO_SCENE, "--seed", "-1"], "--seed", "-1"),
    (["run", DEMO_SCENE, "--seed", "abc"], "--seed", "abc"),
    (["run", DEMO_SCENE, "--seed", "1" * 5000], "--seed", "..."),
    (["run", DEMO_SCENE, "--max-replans", "-3"], "--max-replans", "-3"),
    (["run", DEMO_SCENE, "--time-limit", "-1"], "--time-limit", "-1"),
    (["run", DEMO_SCENE, "--time-limit", "nan"], "--time-limit", "nan"),
    (["plan", DEMO_SCENE, "--memory-limit", "0"], "--memory-limit", "0"),
    (["plan", DEMO_SCENE, "--time-limit", "inf"], "--time-limit", "inf"),
    (["plan", DEMO_SCENE, "--search", "x" * 10_000], "--search", "choose from"),
    (["plan", DEMO_SCENE, "--bogus"], "unrecognized arguments", "--bogus"),
    (["frobnicate"], "invalid choice", "plan"),
    (["run"], "run:", "world"),
    (["run", DEMO_SCENE, "--fault", "drop@\u00b2"], "--fault 'drop@\u00b2'", "N >= 1"),
    (["run", DEMO_SCENE, "--fault", "drop@" + "9" * 5000], "--fault", "N >= 1"),
    (["run", DEMO_SCENE, "--fault", "drop@0"], "--fault 'drop@0'", "N >= 1"),
    (["run", DEMO_SCENE, "--fault", "move-block@1:block1:1e308,0,0"], "--fault", "longer than 1 m"),
    (["run", DEMO_SCENE, "--fault", "displace@1:screw1:0,5,0"], "--fault", "longer than 1 m"),
    (["run", DEMO_SCENE, "--fault", "displace@1:screw1:nan,0,0"], "--fault", "finite"),
    (["run", DEMO_SCENE, "--fault", "slip@1:1e300"], "--fault", "at most 0.1 m"),
    (["run", DEMO_SCENE, "--fault", "block@1:nowhere"], "unknown place 'nowhere'", "rack1"),
    (["run", DEMO_SCENE, "--fault", "x" * 100_000], "--fault", "valid choices"),
]


@pytest.mark.parametrize("argv, option, needle", CASES, ids=[f"{c[0][0]}-{i}" for i, c in enumerate(CASES)])
def test_bad_option_is_one_line(cli, argv, option: str, needle: str) -> None:
    assert_refused(cli(*argv), 2, option, needle)
