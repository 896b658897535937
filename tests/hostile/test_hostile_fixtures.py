"""Bad ``[[fixture]]`` boxes refused at load: one line naming file and key, exit 2."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.helpers import write_scene
from tests.hostile.conftest import assert_refused

STAND = """
[[fixture]]
name = "stand1"
xyz = [0.10, -0.40, 0.04]
size = [0.10, 0.10, 0.08]
"""
OK_KEYS = STAND

# (id, fixture text to append, key the error names, another part of the message)
CASES = [
    ("unknown-key", STAND + "colour = [1, 0, 0]\n", "fixture[0].colour", "did you mean 'color'"),
    ("misspelled-size", STAND.replace("size =", "sise ="), "fixture[0].size", "did you mean 'size'"),
    ("no-name", STAND.replace('name = "stand1"\n', ""), "fixture[0].name", "missing required key"),
    ("hole-key", STAND + '[[fixture.hole]]\nname = "h"\n', "fixture[0].hole", "unknown key"),
    ("size-zero", STAND.replace("[0.10, 0.10, 0.08]", "[0.10, 0.0, 0.08]"), "fixture[0].size",
     "three positive extents"),
    ("size-huge", STAND.replace("[0.10, 0.10, 0.08]", "[0.10, 1e300, 0.08]"), "fixture[0].size", "outside"),
    ("size-two", STAND.replace("[0.10, 0.10, 0.08]", "[0.10, 0.10]"), "fixture[0].size", "list of 3 numbers"),
    ("xyz-huge", STAND.replace("[0.10, -0.40, 0.04]", "[1e300, -0.40, 0.04]"), "fixture[0].xyz", "outside"),
    ("xyz-nan", STAND.replace("[0.10, -0.40, 0.04]", "[nan, -0.40, 0.04]"), "fixture[0].xyz", "finite"),
    ("color-out-of-range", STAND + "color = [1.5, 0, 0]\n", "fixture[0].color", "in [0, 1]"),
    ("color-text", STAND + 'color = "red"\n', "fixture[0].color", "list of 3 numbers"),
    ("name-clash-with-block", STAND.replace('"stand1"', '"block1"'), "fixture[0].name", "already used by a block"),
    ("name-clash-case", STAND.replace('"stand1"', '"Rack1"'), "fixture[0].name", "case-insensitive"),
    ("name-table", STAND.replace('"stand1"', '"table"'), "fixture[0].name", "reserved"),
    ("name-invalid", STAND.replace('"stand1"', '"stand 1"'), "fixture[0].name", "invalid name"),
    ("name-twice", STAND + STAND, "fixture[1].name", "already used by a fixture"),
    ("sunk-into-table", STAND.replace("[0.10, -0.40, 0.04]", "[0.10, -0.40, 0.0]"), "fixture[0].xyz",
     "overlaps the table by 40.0 mm"),
    ("through-the-block", STAND.replace("[0.10, -0.40, 0.04]", "[0.45, 0.0, 0.04]"), "fixture[0].xyz",
     "'block1'"),
    ("through-the-tool", STAND.replace("[0.10, -0.40, 0.04]", "[0.40, -0.20, 0.04]"), "tool[0].xyz",
     "'stand1'"),
    ("arm-at-home-inside", STAND.replace("[0.10, -0.40, 0.04]", "[0.0, 0.0, 0.45]"), "robot.home", "'stand1'"),
    ("fills-a-region", STAND.replace("[0.10, -0.40, 0.04]", "[0.30, 0.10, 0.05]"), "place[1].xyz",
     "'stand1' fills the centre of 'spot1'"),
]


@pytest.mark.parametrize("text, key, needle", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_fixture_refused_at_load(cli, tmp_path: Path, text: str, key: str, needle: str) -> None:
    path = write_scene(tmp_path, append=text)
    assert_refused(cli("check", path), 2, f"{path}: {key}:", needle)
    assert_refused(cli("plan", path), 2, f"{path}: {key}:")


def test_a_region_above_its_support_is_refused(cli, tmp_path: Path) -> None:
    """The rack raised off the table with no stand under it: a tool put down would not be in it."""
    path = write_scene(tmp_path, ("xyz = [0.40, -0.20, 0.06]", "xyz = [0.40, -0.20, 0.16]"))
    assert_refused(cli("check", path), 2, f"{path}: place[2].xyz:", "above its support (the table",
                   "extend its size[2] down")


def test_a_region_inside_the_table_is_filled_by_it(cli, tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("xyz = [0.30, 0.10, 0.03]\nsize = [0.10, 0.10, 0.06]",
                                  "xyz = [0.30, 0.10, -0.02]\nsize = [0.10, 0.10, 0.01]"))
    assert_refused(cli("check", path), 2, f"{path}: place[1].xyz:", "'table' fills the centre of 'spot1'")


def test_fixtures_may_touch_each_other_and_overlap(cli, tmp_path: Path) -> None:
    """A shelf of overlapping boxes standing on the table: accepted."""
    shelf = STAND + STAND.replace('"stand1"', '"board1"').replace("[0.10, -0.40, 0.04]", "[0.10, -0.42, 0.08]")
    outcome = cli("check", write_scene(tmp_path, append=shelf))
    assert outcome.code == 0, outcome.stderr


def test_fixtures_are_no_pddl_objects(cli, tmp_path: Path) -> None:
    """The planner never sees a fixture: the problem file is the one without it."""
    plain, with_stand = tmp_path / "plain.pddl", tmp_path / "stand.pddl"
    assert cli("plan", write_scene(tmp_path, name="a.toml"), "--problem-out", plain).code == 0
    assert cli("plan", write_scene(tmp_path, append=STAND, name="a.toml"), "--problem-out", with_stand).code == 0
    assert "stand1" not in with_stand.read_text()
    assert with_stand.read_text() == plain.read_text()
