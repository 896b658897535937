"""The tooluse command, run as users run it: a subprocess, one exit code per outcome."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.helpers import DEMO_DOMAIN as DOMAIN
from tests.helpers import DEMO_SCENE as DEMO
from tests.helpers import DEMO_URDF, ROOT, write_scene


def tooluse(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "tooluse", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=300,
    )


def assert_one_line_error(proc: subprocess.CompletedProcess[str], code: int, *needles: str) -> None:
    assert proc.returncode == code, proc.stderr
    assert "Traceback" not in proc.stderr
    lines = [l for l in proc.stderr.splitlines() if l.startswith("tooluse: error:")]
    assert len(lines) == 1, proc.stderr
    for needle in needles:
        assert needle in lines[0], lines[0]


def test_plan_prints_the_ipc_plan() -> None:
    proc = tooluse("plan", DEMO)
    assert proc.returncode == 0, proc.stderr
    lines = [l for l in proc.stdout.splitlines() if l.startswith("(")]
    assert lines[0] == "(pick screw1 tray1)"
    assert lines[-1] == "(return-tool driver1 rack1)"
    assert len(lines) == 8


def test_plan_json_and_problem_out_feed_plain_pddl_mode(tmp_path) -> None:
    problem = tmp_path / "p.pddl"
    proc = tooluse("plan", DEMO, "--json", "--problem-out", problem)
    assert proc.returncode == 0, proc.stderr
    data = json.loads(proc.stdout)
    assert "(at screw1 tray1)" in data["initial_facts"]
    plan_file = tmp_path / "plan.txt"
    proc2 = tooluse("plan", "--domain", DOMAIN, "--problem", problem, "-o", plan_file)
    assert proc2.returncode == 0, proc2.stderr
    steps = [l for l in plan_file.read_text().splitlines() if l.startswith("(")]
    assert steps == data["plan"]
    proc3 = tooluse("validate", DOMAIN, problem, plan_file)
    assert proc3.returncode == 0, proc3.stdout + proc3.stderr
    assert "valid" in proc3.stdout


def test_goal_override_changes_the_plan() -> None:
    proc = tooluse("plan", DEMO, "--goal", "(holding driver1)")
    assert proc.returncode == 0, proc.stderr
    assert [l for l in proc.stdout.splitlines() if l.startswith("(")] == ["(grasp-tool driver1 rack1)"]


def test_run_writes_report_and_exits_zero(tmp_path) -> None:
    proc = tooluse("run", DEMO, "--out", tmp_path / "run", "--goal", "(and (aligned screw1 hole1) (handempty))")
    assert proc.returncode == 0, proc.stderr
    assert "[1/3] (pick screw1 tray1)" in proc.stderr
    report = json.loads((tmp_path / "run" / "report.json").read_text())
    assert report["success"] is True
    assert report["plan"] == ["(pick screw1 tray1)", "(insert screw1 hole1)", "(release screw1 hole1)"]


def test_check_lists_perceived_facts() -> None:
    proc = tooluse("check", DEMO)
    assert proc.returncode == 0, proc.stderr
    assert "(at screw1 tray1)" in proc.stdout and "(handempty)" in proc.stdout


def test_malformed_toml_is_exit_2(tmp_path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text("[robot\nurdf = 1\n")
    assert_one_line_error(tooluse("plan", bad), 2, str(bad), "TOML")


def test_missing_scene_file_is_exit_2(tmp_path) -> None:
    assert_one_line_error(tooluse("run", tmp_path / "nope.toml"), 2, "nope.toml")


def test_missing_urdf_is_exit_2(tmp_path) -> None:
    scene = write_scene(tmp_path, (f'urdf = "{DEMO_URDF.as_posix()}"', 'urdf = "robots/missing.urdf"'))
    assert_one_line_error(tooluse("check", scene), 2, "robot.urdf", "missing.urdf")


def test_unknown_object_in_goal_lists_objects() -> None:
    assert_one_line_error(
        tooluse("plan", DEMO, "--goal", "(screwed screw9 hole1)"), 2, "screw9", "screw1"
    )


def test_unknown_predicate_in_goal_lists_predicates() -> None:
    assert_one_line_error(tooluse("plan", DEMO, "--goal", "(bolted screw1 hole1)"), 2, "bolted", "screwed")


def test_unsolvable_goal_is_exit_3() -> None:
    proc = tooluse("plan", DEMO, "--goal", "(and (holding screw1) (handempty))")
    assert_one_line_error(proc, 3)


def test_pddl_syntax_error_names_file_line_column(tmp_path) -> None:
    broken = tmp_path / "broken.pddl"
    lines = DOMAIN.read_text().splitlines()
    idx = next(i for i, l in enumerate(lines) if "(:action pick" in l)
    lines[idx] = lines[idx].replace("(:action pick", "(:action pick (")
    broken.write_text("\n".join(lines) + "\n")
    proc = tooluse("plan", "--domain", broken, "--problem", broken)
    assert_one_line_error(proc, 2, f"{broken}:")


def test_unreachable_target_is_exit_3_before_the_arm_moves_with_a_report(tmp_path) -> None:
    # the block moved 1.2 m away: refinement finds that the held screw cannot be brought to its
    # hole before the arm moves (docs/refinement.md), and no other plan remains
    scene = write_scene(tmp_path, ("xyz = [0.45, 0.0, 0.025]", "xyz = [1.30, 0.0, 0.025]"))
    out = tmp_path / "run"
    proc = tooluse("run", scene, "--out", out)
    assert_one_line_error(proc, 3, "no plan", "(insert screw1 hole1) excluded")
    report = json.loads((out / "report.json").read_text())
    assert report["success"] is False and report["error_type"] == "NoPlanFound"
    assert report["steps"] == []  # the arm never moved
    (item,) = report["knowledge"]
    assert item["action"] == "(insert screw1 hole1)" and "unreachable" in item["reason"]
    assert [a["action"] for a in report["refinement"]["actions"]] == ["(pick screw1 tray1)"]


def test_bad_arguments_are_exit_2() -> None:
    proc = tooluse("plan", DEMO, "--search", "nosuch")
    assert proc.returncode == 2
    assert "nosuch" in proc.stderr


@pytest.mark.parametrize("entry", [["-m", "tooluse"], ["-c", "from tooluse.cli import main; raise SystemExit(main())"]])
def test_entry_points_print_version(entry) -> None:
    proc = subprocess.run([sys.executable, *entry, "--version"], capture_output=True, text=True)
    assert proc.returncode == 0 and "tooluse" in proc.stdout


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_interrupted_run_leaves_a_partial_valid_report(tmp_path, sig) -> None:
    out = tmp_path / "run"
    proc = subprocess.Popen(
        [sys.executable, "-m", "tooluse", "run", str(DEMO), "--out", str(out)],
        stderr=subprocess.PIPE,
        stdout=subprocess.PIPE,
        text=True,
    )
    assert proc.stderr is not None
    for line in proc.stderr:
        if line.startswith("[3/8]"):
            break
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 128 + sig, err  # 130 for SIGINT, 143 for SIGTERM
    assert "Traceback" not in err
    report = json.loads((out / "report.json").read_text())
    assert report["success"] is False
    assert report["exit_code"] == 128 + sig
    assert report["error"] == f"interrupted by {signal.Signals(sig).name}"
    assert 2 <= len(report["steps"]) <= 4
    assert report["steps"][0]["ok"] is True
    traj = np.load(out / "trajectory.npz")
    assert len(traj["time"]) > 100
    assert traj["time"][-1] == pytest.approx(report["sim_time_s"])


def test_fault_option_recovers_and_reports(tmp_path) -> None:
    out = tmp_path / "run"
    proc = tooluse("run", DEMO, "--out", out, "--fault", "drop@2", "--goal", "(and (aligned screw1 hole1) (handempty))")
    assert proc.returncode == 0, proc.stderr
    report = json.loads((out / "report.json").read_text())
    assert report["faults"][0]["kind"] == "drop"
    assert len(report["replans"]) == 1


def test_bad_fault_option_is_exit_2() -> None:
    assert_one_line_error(tooluse("run", DEMO, "--fault", "melt@1"), 2, "melt", "valid choices")


def test_validate_names_the_failing_step(tmp_path) -> None:
    problem, plan_file = tmp_path / "p.pddl", tmp_path / "plan.txt"
    assert tooluse("plan", DEMO, "--problem-out", problem, "-o", plan_file).returncode == 0
    lines = plan_file.read_text().splitlines()
    del lines[1]  # drop the insert: the release then has no aligned screw
    plan_file.write_text("\n".join(lines) + "\n")
    proc = tooluse("validate", DOMAIN, problem, plan_file)
    assert proc.returncode == 1
    assert "(release screw1 hole1)" in proc.stdout and "(aligned screw1 hole1)" in proc.stdout


def _generated_problem(tmp_path, n: int) -> Path:
    out = tmp_path / f"tooluse-{n}.pddl"
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "gen_problem.py"), str(n), "-o", str(out)],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    return out


def test_planner_time_limit_is_exit_4(tmp_path) -> None:
    problem = _generated_problem(tmp_path, 32)  # takes our planner well over a second
    proc = tooluse("plan", "--domain", DOMAIN, "--problem", problem, "--time-limit", "0.3")
    assert_one_line_error(proc, 4, "time limit")


def test_plan_stats_and_config(tmp_path) -> None:
    problem = _generated_problem(tmp_path, 2)
    proc = tooluse("plan", "--domain", DOMAIN, "--problem", problem, "--config", "lama-first", "--stats")
    assert proc.returncode == 0, proc.stderr
    stats = json.loads(proc.stderr.split("stats: ", 1)[1])
    assert stats["expanded"] > 0 and stats["length"] == len([l for l in proc.stdout.splitlines() if l.startswith("(")])


def test_bad_limit_is_exit_2() -> None:
    assert_one_line_error(tooluse("plan", DEMO, "--memory-limit", "-5"), 2, "--memory-limit")


ALIGN_GOAL = "(and (aligned screw1 hole1) (handempty))"
ALIGN_PLAN = "(pick screw1 tray1)\n(insert screw1 hole1)\n(release screw1 hole1)\n"


@pytest.mark.parametrize("text, needles", [
    ("(insert screw1 hole1)\n(release screw1 hole1)\n",
     ["step 0 (insert screw1 hole1)", "precondition (holding screw1)"]),
    ("(pick screw1 tray1)\n(insert screw1 hole1)\n", ["goal is not reached", "(handempty)"]),
    ("(pick screw1 tray1)\n(fly screw1)\n", ["step 1 (fly screw1)", "unknown action 'fly'", "pick"]),
    ("(pick screw1 tray1\n", ["plan.txt:2:1", "expected ')'"]),
    ("pick screw1 tray1\n", ["plan.txt:1:1", "expected '('"]),
])
def test_run_with_a_bad_plan_file_is_exit_2(tmp_path, text, needles) -> None:
    plan_file = tmp_path / "plan.txt"
    plan_file.write_text(text)
    proc = tooluse("run", DEMO, "--plan", plan_file, "--goal", ALIGN_GOAL, "--out", tmp_path / "run")
    assert_one_line_error(proc, 2, str(plan_file) if "plan.txt:" not in needles[0] else "", *needles)
    assert json.loads((tmp_path / "run" / "report.json").read_text())["steps"] == []


def test_run_with_a_missing_plan_file_is_exit_2(tmp_path) -> None:
    proc = tooluse("run", DEMO, "--plan", tmp_path / "none.plan", "--out", tmp_path / "run")
    assert_one_line_error(proc, 2, str(tmp_path / "none.plan"), "cannot read plan")


def test_run_with_a_plan_file_executes_it_and_replans_with_the_planner(tmp_path) -> None:
    plan_file = tmp_path / "plan.txt"
    plan_file.write_text("; the plan of `tooluse plan`\n" + ALIGN_PLAN)
    proc = tooluse("run", DEMO, "--plan", plan_file, "--goal", ALIGN_GOAL, "--out", tmp_path / "run",
                   "--fault", "drop@2")
    assert proc.returncode == 0, proc.stderr
    report = json.loads((tmp_path / "run" / "report.json").read_text())
    assert report["plan"] == ALIGN_PLAN.split("\n")[:3] and report["options"]["plan_file"] == str(plan_file)
    assert len(report["replans"]) == 1 and report["replans"][0]["plan"][0] == "(pick screw1 tray1)"
    assert report["success"] is True


def test_plan_output_file_is_the_plan_and_stdout_stays_empty(tmp_path) -> None:
    plan_file = tmp_path / "demo.plan"
    proc = tooluse("plan", DEMO, "--goal", ALIGN_GOAL, "-o", plan_file)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == ""
    assert plan_file.read_text() == ALIGN_PLAN + "; cost = 3 (unit cost)\n"
