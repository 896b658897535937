"""Refinement before the arm moves, and what failed motions teach the planner (docs/refinement.md).

Real DART runs of small variants of the demo scene: a lid over the only hole (no plan can be
refined), a shelf board over the spot the planner picks first (another spot), and a loose
screw standing by the hole (moved away first)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from tests.helpers import ROOT, screw_table, write_scene
from tooluse.errors import NoPlanFound
from tooluse.execution import RunOptions, plan_scene, refine_scene, run_scene
from tooluse.scene import load_scene

LID = '''
[[fixture]]
name = "lid1"
xyz = [0.45, 0.0, 0.056]      # 4 mm above the block's top, over hole1
size = [0.03, 0.03, 0.004]
'''

SPOT2 = '''[[place]]
name = "spot2"
kind = "spot"
xyz = [0.30, 0.25, 0.03]
size = [0.10, 0.10, 0.06]

[execution]'''

SHELF = '''
[[fixture]]
name = "shelf1"
xyz = [0.30, 0.10, 0.085]     # a board above spot1, higher than the region: spot1 stays clear
size = [0.06, 0.06, 0.006]
'''

# standing on block1's top, 8 mm from hole1's axis: the held screw1's head would touch its head
SCREW2 = screw_table("screw2", (0.45, 0.008, 0.0501)) + "\n[[block]]"

MOVE_AWAY_GOAL = ('goal = "(and (screwed screw1 hole1) (at driver1 rack1) (handempty))"',
                  'goal = "(and (handempty) (not (at screw1 tray1)))"')


def assert_no_identical_retry(report) -> None:
    """No excluded action is executed after it was learnt, nor in the last refined plan; no
    action is executed while a fact learnt against it holds (its obstructing object is taken first)."""
    executed = [s.action for s in report.steps]
    for item in report.knowledge:
        if item["kind"] == "excluded":
            after = item["at_step"] if item["phase"] == "execution" else item["at_step"] - 1
            assert item["action"] not in executed[after:]
            assert item["action"] not in [a["action"] for a in report.refinement["actions"]]
        elif item["action"] in executed[item["at_step"] - 1:]:
            obstacle = item["fact"].strip("()").split()[1]
            first = executed.index(item["action"], item["at_step"] - 1)
            assert any(a.startswith(f"(pick {obstacle} ") for a in executed[:first])


@pytest.fixture(scope="module")
def lid_scene(tmp_path_factory):
    return load_scene(write_scene(tmp_path_factory.mktemp("lid"), append=LID))


def test_refinement_stops_an_infeasible_plan_before_the_arm_moves(lid_scene, tmp_path) -> None:
    with pytest.raises(NoPlanFound) as info:
        run_scene(lid_scene, out_dir=tmp_path)
    report = info.value.report
    assert report.steps == []  # the arm never moved
    assert report.error_type == "NoPlanFound" and report.exit_code == 3
    (item,) = report.knowledge
    assert item["phase"] == "refinement" and item["kind"] == "excluded" and item["fact"] is None
    assert item["action"] == "(insert screw1 hole1)" and item["at_step"] == 2
    assert sorted(item["bodies"]) == ["lid1", "screw1"]
    assert "(insert screw1 hole1) excluded (screw1, lid1)" in report.error
    assert report.refinement["ok"] is False and report.refinement["rounds"] == 1
    # the refined prefix: the pick was found, the insert was not
    assert [a["action"] for a in report.refinement["actions"]] == ["(pick screw1 tray1)"]
    saved = json.loads((tmp_path / "report.json").read_text())
    assert saved["knowledge"] == report.knowledge and saved["steps"] == []


def test_after_a_failure_the_replan_picks_another_spot(tmp_path) -> None:
    scene = load_scene(write_scene(tmp_path, MOVE_AWAY_GOAL, ("[execution]", SPOT2), append=SHELF))
    first = plan_scene(scene)  # the planner knows nothing of the shelf: it picks spot1
    assert [op.name for op in first.plan.actions] == ["(pick screw1 tray1)", "(place screw1 spot1)"]
    report = run_scene(scene, out_dir=tmp_path / "run")
    assert report.success, report.error
    assert [s.action for s in report.steps] == ["(pick screw1 tray1)", "(place screw1 spot2)"]
    (item,) = report.knowledge
    assert item["action"] == "(place screw1 spot1)" and item["kind"] == "excluded"
    assert "shelf1" in item["bodies"]
    assert "(at screw1 spot2)" in report.final_facts
    assert report.metrics.collisions == 0
    assert report.refinement["ok"] and report.refinement["rounds"] == 2
    assert [a["action"] for a in report.refinement["actions"]] == [s.action for s in report.steps]
    assert_no_identical_retry(report)


def test_an_obstructing_loose_screw_is_moved_away_first(tmp_path) -> None:
    scene = load_scene(write_scene(tmp_path, ("[[block]]", SCREW2)))
    report = run_scene(scene, out_dir=tmp_path / "run")
    assert report.success, report.error
    (item,) = report.knowledge
    assert item["kind"] == "obstructs" and item["fact"] == "(obstructs screw2 hole1)"
    assert item["action"] == "(insert screw1 hole1)" and "screw2" in item["bodies"]
    steps = [s.action for s in report.steps]
    assert steps[:2] == ["(pick screw2 table)", "(place screw2 spot1)"]  # the only free spot
    assert steps.index("(insert screw1 hole1)") > 1
    assert {"(screwed screw1 hole1)", "(at screw2 spot1)", "(at driver1 rack1)"} <= set(report.final_facts)
    assert report.metrics.collisions == 0
    assert_no_identical_retry(report)


def test_an_obstruction_the_goal_forbids_moving_becomes_an_exclusion(tmp_path) -> None:
    keep = ('goal = "(and (screwed screw1 hole1) (at driver1 rack1) (handempty))"',
            'goal = "(and (screwed screw1 hole1) (at driver1 rack1) (handempty) (at screw2 table))"')
    scene = load_scene(write_scene(tmp_path, ("[[block]]", SCREW2), keep))
    with pytest.raises(NoPlanFound) as info:
        refine_scene(scene)
    report = info.value.report
    (item,) = report.knowledge
    assert item["kind"] == "excluded" and item["fact"] is None and item["action"] == "(insert screw1 hole1)"
    assert "(obstructs screw2 hole1) left no plan" in item["reason"]
    assert "(insert screw1 hole1) excluded (screw1, screw2)" in report.error
    assert report.exit_code == 3 and report.steps == []


def test_a_refined_kinematic_run_replays_the_refined_motions(tmp_path) -> None:
    scene = load_scene(ROOT / "worlds" / "screwdriver.toml")
    report = run_scene(scene, out_dir=tmp_path, options=RunOptions())
    assert report.success and report.knowledge == []
    refined = report.refinement
    assert refined["ok"] and refined["rounds"] == 1 and refined["time_s"] > 0
    assert [a["action"] for a in refined["actions"]] == report.plan
    # each executed step took exactly the simulated time its refinement found
    for step, action in zip(report.steps, refined["actions"], strict=True):
        assert step.sim_time_s == pytest.approx(action["motion_time_s"], abs=1e-9)


def test_plan_refine_prints_each_action_with_its_motion_time(lid_scene, tmp_path) -> None:
    scene_file = write_scene(tmp_path, ("[[block]]", SCREW2))
    proc = subprocess.run([sys.executable, "-m", "tooluse", "plan", str(scene_file), "--refine"],
                          capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[0].startswith("(pick screw2 table)") and len(lines) == 11
    times = [float(line.split(";")[1].split()[0]) for line in lines[:-1]]
    assert all(t > 0 for t in times)
    assert lines[-1].startswith("; 10 actions") and "2 round(s), 1 fact(s) learnt" in lines[-1]
    # the same refinement as the API's, as JSON
    proc = subprocess.run([sys.executable, "-m", "tooluse", "plan", str(scene_file), "--refine", "--json"],
                          capture_output=True, text=True, timeout=600, cwd=ROOT)
    data = json.loads(proc.stdout)
    assert data["knowledge"][0]["fact"] == "(obstructs screw2 hole1)"
    assert [round(a["motion_time_s"], 2) for a in data["refinement"]["actions"]] == times
    assert data["plan"] == [line.split(";")[0].strip() for line in lines[:-1]]


def test_plan_refine_of_an_infeasible_scene_is_exit_3_naming_the_bodies(lid_scene) -> None:
    proc = subprocess.run([sys.executable, "-m", "tooluse", "plan", str(lid_scene.file), "--refine"],
                          capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert proc.returncode == 3
    last = proc.stderr.strip().splitlines()[-1]
    assert last.startswith("tooluse: error: no plan") and "(insert screw1 hole1) excluded (screw1, lid1)" in last
    assert proc.stdout == ""
    report = refine_scene(load_scene(ROOT / "worlds" / "screwdriver.toml"))
    assert report.steps == [] and report.refinement["ok"]
