"""Hostile scene files: each class of issue 17 (sections 3-6) refused at load, naming file and key."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from tests.helpers import DEMO_DOMAIN, DEMO_URDF, write_scene
from tests.hostile.conftest import assert_refused

HOME = "home = [0.0, 15.0, 0.0, 95.0, 0.0, 70.0, 0.0]"
TOOL_AT = "xyz = [0.40, -0.20, 0.001]    # the tip"
SCREW_AT = "xyz = [0.40, 0.20, 0.001]     # the tip"
URDF = f'urdf = "{DEMO_URDF.as_posix()}"'

# (id, replacements, key the error names, another part of the message)
CASES = [
    # section 3: steps that would not end
    ("dt-tiny", [("dt = 0.005", "dt = 1e-7")], "execution.dt", "control steps"),
    ("linear-speed-tiny", [("linear_speed = 0.15", "linear_speed = 1e-7")], "execution.linear_speed", "limit"),
    ("angular-speed-tiny", [("angular_speed = 0.8", "angular_speed = 1e-7")], "execution.angular_speed", "limit"),
    ("drive-speed-tiny", [("drive_speed = 1.0 ", "drive_speed = 1e-6 ")], "execution.drive_speed", "limit"),
    ("pitch-tiny", [("pitch = 0.005 ", "pitch = 1e-7 ")], "screw[0].pitch", "control steps"),
    ("lift-huge", [("lift_height = 0.20", "lift_height = 1e6")], "execution.lift_height", "longer"),
    # section 4: numbers tomllib or float() cannot take
    ("int-401-digits", [("mass = 0.4", "mass = " + "9" * 401)], "block[0].mass", "digits"),
    ("int-5001-digits", [("mass = 0.4", "mass = " + "9" * 5001)], "block[0].mass", "digits"),
    ("int-350-digits", [("mass = 0.4", "mass = " + "9" * 350)], "block[0].mass", "too large for a float"),
    ("deep-array", [('name = "screwdriver"', "x = " + "[" * 100_000 + "]" * 100_000)], "x", "nested deeper"),
    ("deep-table", [('name = "screwdriver"', "x = " + "{a = " * 100_000 + "1" + "}" * 100_000)], "x",
     "nested deeper"),
    # section 5
    ("home-short", [(HOME, "home = [0.0, 15.0, 0.0, 95.0, 0.0, 70.0]")], "robot.home", "expected 7 joint angles"),
    ("home-outside-limits", [(HOME, "home = [0.0, 15.0, 0.0, 95.0, 0.0, 70.0, 900.0]")], "robot.home",
     "outside its limits"),
    ("ratchet-margin-over-range", [("ratchet_margin = 0.15", "ratchet_margin = 10")], "execution.ratchet_margin",
     "leaves no drive stroke"),
    ("lock-unknown", [('tip_link = "tcp"', 'tip_link = "tcp"\nlock = ["nojoint"]')], "robot.lock", "nojoint"),
    ("tip-unknown", [('tip_link = "tcp"', 'tip_link = "nolink"')], "robot.tip_link", "nolink"),
    ("scene-name-space", [('name = "screwdriver"', 'name = "my scene"')], "name", "invalid scene name"),
    ("name-space", [('name = "spot1"', 'name = "spot 1"')], "place[1].name", "invalid name"),
    ("name-paren", [('name = "spot1"', 'name = "spot(1"')], "place[1].name", "invalid name"),
    ("name-semicolon", [('name = "spot1"', 'name = "spot;1"')], "place[1].name", "invalid name"),
    ("name-non-ascii", [('name = "spot1"', 'name = "spöt1"')], "place[1].name", "invalid name"),
    ("name-huge", [('name = "spot1"', 'name = "' + "s" * 1_000_0 + '"')], "place[1].name", "at most 64"),
    # section 6: physically impossible scenes
    ("coordinate-huge", [(SCREW_AT, "xyz = [1e300, 0.20, 0.001]     # the tip")], "screw[0].xyz", "outside"),
    ("robot-far-away", [("xyz = [0.0, 0.0, 0.0]\nrpy", "xyz = [1e300, 0.0, 0.0]\nrpy")], "robot.xyz", "outside"),
    ("radius-1e-300", [("radius = 0.002\nhead_radius = 0.0045\nhead_height = 0.004",
                        "radius = 1e-300\nhead_radius = 2e-300\nhead_height = 1e-300")], "screw[0].radius",
     "outside"),
    ("table-1e300", [("size = [1.0, 1.2, 0.04]", "size = [1e300, 1.2, 0.04]")], "table.size", "outside"),
    ("mass-1e300", [("mass = 0.4", "mass = 1e300")], "block[0].mass", "outside"),
    ("screw-wider-than-hole", [("radius = 0.002\nhead_radius", "radius = 0.003\nhead_radius")],
     "screw[0].radius", "does not fit"),
    ("screw-longer-than-hole", [("length = 0.016 ", "length = 0.05 ")], "screw[0].length", "longer than"),
    ("insert-deeper-than-hole", [("insert_depth = 0.002", "insert_depth = 0.04")], "execution.insert_depth",
     "seated_depth"),
    ("seated-below-head", [("seated_depth = 0.016", "seated_depth = 0.025")],
     "block[0].hole[0].seated_depth", "head would sink"),
    ("tool-inside-block", [(TOOL_AT, "xyz = [0.45, 0.0, 0.001]    # the tip")], "tool[0].xyz", "block1"),
    ("screw-inside-table", [(SCREW_AT, "xyz = [0.40, 0.20, -0.010]     # the tip")], "screw[0].xyz",
     "overlaps the table"),
    ("screw-inside-tool", [(SCREW_AT, "xyz = [0.40, -0.20, 0.001]     # the tip")], "screw[0].xyz", "driver1"),
    ("arm-at-home-in-tool", [(TOOL_AT, "xyz = [0.388, 0.0, 0.22]    # the tip")], "robot.home", "driver1"),
    ("case-clash", [('name = "spot1"', 'name = "TRAY1"')], "place[1].name", "case-insensitive"),
    ("reserved-table", [('name = "spot1"', 'name = "Table"')], "place[1].name", "reserved"),
    ("package-escape",
     [(URDF, f'urdf = "package://pkg/../../../etc/passwd"\npackage_dirs = {{ pkg = "{DEMO_URDF.parent}" }}')],
     "robot.urdf", "leaves its package folder"),
    # issue 16 section 4: a misspelled key
    ("misspelled-required", [("length = 0.016 ", "lenght = 0.016 ")], "screw[0].length",
     "did you mean 'length'"),
    ("misspelled-optional", [("mass = 0.4", "mas = 0.4")], "block[0].mas", "did you mean 'mass'"),
]


@pytest.mark.parametrize("replacements, key, needle", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_scene_refused_at_load(cli, tmp_path: Path, replacements, key: str, needle: str) -> None:
    path = write_scene(tmp_path, *replacements)
    line = assert_refused(cli("check", path), 2, f"{path}: {key}:", needle)
    assert line  # and `plan` agrees with `check`
    assert_refused(cli("plan", path), 2, f"{path}: {key}:")


def test_binary_domain_is_one_line(cli, tmp_path: Path) -> None:
    binary = tmp_path / "domain.pddl"
    binary.write_bytes(bytes(range(256)) * 4)
    path = write_scene(tmp_path, (f'domain = "{DEMO_DOMAIN.as_posix()}"', f'domain = "{binary}"'))
    assert_refused(cli("plan", path), 2, f"{path}: domain:", "not UTF-8")


@pytest.mark.parametrize("target", ["/dev/zero", "dir"])
def test_scene_that_is_no_regular_file(cli, tmp_path: Path, target: str) -> None:
    path = tmp_path if target == "dir" else Path(target)
    assert_refused(cli("check", path), 2, f"{path}: <file>:", "not a regular file")


def test_scene_too_large_is_read_with_a_bound(cli, tmp_path: Path) -> None:
    path = tmp_path / "big.toml"
    with open(path, "wb") as f:
        f.truncate(50 * 1024 * 1024)  # sparse: 50 MB of zeros
    assert_refused(cli("check", path), 2, f"{path}: <file>:", "the limit is")


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs FIFOs")
def test_fifo_scene_does_not_block(tmp_path: Path) -> None:
    """A FIFO with no writer: opened without blocking and refused (a subprocess, so a hang times out)."""
    import subprocess
    import sys

    fifo = tmp_path / "scene.toml"
    os.mkfifo(fifo)
    proc = subprocess.run([sys.executable, "-m", "tooluse", "plan", str(fifo)], capture_output=True,
                          text=True, timeout=60)
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.strip().splitlines() == [f"tooluse: error: {fifo}: <file>: cannot read scene file: "
                                                "not a regular file (a FIFO)"]


def test_every_shipped_scene_still_loads(cli) -> None:
    from tests.helpers import ROOT

    scenes = [p for p in sorted((ROOT / "worlds").glob("*.toml")) if not p.name.startswith("batch_")]  # specs
    assert len(scenes) >= 2
    for scene in scenes:
        outcome = cli("check", scene)
        assert outcome.code == 0, outcome.stderr
        assert outcome.stderr == ""


@pytest.mark.parametrize("content", ['<robot name="x"><link name="a"/><joint', ""], ids=["truncated", "empty"])
def test_broken_urdf_names_robot_urdf(cli, tmp_path: Path, content: str) -> None:
    urdf = tmp_path / "arm.urdf"
    urdf.write_text(content)
    path = write_scene(tmp_path, (URDF, f'urdf = "{urdf}"'))
    assert_refused(cli("check", path), 2, f"{path}: robot.urdf:", "could not load")


SECOND_HOLE = """  seated_depth = 0.016        # tip depth at which the head sits on the block

  [[block.hole]]
  name = "hole2"
  xyz = [0.02, 0.02, 0.025]
  radius = 0.001
  depth = 0.03
  seated_depth = 0.016
"""


def test_a_screw_that_fits_one_hole_of_two_loads_and_the_goal_picks_the_pair(cli, tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("  seated_depth = 0.016        # tip depth at which the head sits on the block\n",
                                  SECOND_HOLE))
    assert cli("check", path).code == 0
    assert_refused(cli("plan", path, "--goal", "(screwed screw1 hole2)"), 2, "--goal:", "does not fit hole2",
                   f"{path}: screw[0].radius")
    wrong = write_scene(tmp_path, ("  seated_depth = 0.016        # tip depth at which the head sits on the block\n",
                                   SECOND_HOLE), ("(screwed screw1 hole1)", "(screwed screw1 hole2)"),
                        name="wrong.toml")
    assert_refused(cli("check", wrong), 2, f"{wrong}: screw[0].radius:", "the goal's (screwed screw1 hole2)")


def test_long_number_in_a_nested_array_of_tables_names_its_index(cli, tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("depth = 0.03", "depth = " + "9" * 500))
    assert_refused(cli("check", path), 2, f"{path}: block[0].hole[0].depth: line ", "more than 400 digits")


def test_a_file_stem_that_is_no_pddl_name_still_names_the_problem(cli, tmp_path: Path) -> None:
    path = write_scene(tmp_path, ('name = "screwdriver"\n', ""), name="2nd try.toml")
    outcome = cli("plan", path, "--json")
    assert outcome.code == 0, outcome.stderr


def test_an_axis_of_huge_components_is_normalised_without_overflow(tmp_path: Path) -> None:
    from tooluse.scene import load_scene

    path = write_scene(tmp_path, ("axis = [0.0, 0.0, -1.0]     # into", "axis = [1e308, -1e308, 0.0]     # into"))
    axis = load_scene(path).hole("hole1").axis
    assert axis == pytest.approx((2**-0.5, -(2**-0.5), 0.0))


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs FIFOs")
@pytest.mark.parametrize("key", ["domain", "urdf"])
def test_fifo_domain_or_urdf_is_refused_without_opening_it(cli, tmp_path: Path, key: str) -> None:
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    old = f'domain = "{DEMO_DOMAIN.as_posix()}"' if key == "domain" else URDF
    path = write_scene(tmp_path, (old, f'{key} = "{fifo}"'))
    assert_refused(cli("check", path), 2, f"{path}: {'robot.' if key == 'urdf' else ''}{key}:", "not a regular file")


@pytest.mark.parametrize("pose", [
    "xyz = [0.45, 0.0, 0.034]     # the tip\nrpy = [0.0, 0.0, 0.0]",  # seated in hole1 at the start
    "xyz = [0.30, 0.30, 0.0045]     # the tip\nrpy = [0.0, 90.0, 0.0]",  # lying on its head
], ids=["seated-in-its-hole", "lying-on-the-table"])
def test_touching_is_not_overlapping(cli, tmp_path: Path, pose: str) -> None:
    path = write_scene(tmp_path, (SCREW_AT + "; the screw stands head up\nrpy = [0.0, 0.0, 0.0]", pose))
    outcome = cli("check", path)
    assert outcome.code == 0, outcome.stderr
