"""report.json and trajectory.npz against their one description (tooluse.outputs, docs/outputs.md)."""

from __future__ import annotations

import importlib.util
import json
import math
from pathlib import Path

import numpy as np
import pytest

from tooluse.errors import InputError
from tooluse.execution import RunOptions, parse_fault, run_scene
from tooluse.outputs import (TRAJECTORY_ARRAYS, KnowledgeRecord, Machine, RefinedActionRecord, RefinementRecord, Report,
                             RunMetrics, load_report, report_from_dict)
from tooluse.output_docs import field_rows
from tooluse.scene import load_scene

ROOT = Path(__file__).resolve().parents[1]


def _update_docs():  # type: ignore[no-untyped-def]
    spec = importlib.util.spec_from_file_location("update_docs", ROOT / "tools" / "update_docs.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_docs_outputs_md_is_generated_from_the_code() -> None:
    text = (ROOT / "docs" / "outputs.md").read_text(encoding="utf-8")
    assert _update_docs().generated(text) == text, "docs/outputs.md is out of date: run tools/update_docs.py"
    for key, _, doc in field_rows():
        assert f"| `{key}` |" in text and doc in text, key
    for name, _, _ in TRAJECTORY_ARRAYS:
        assert f"| `{name}` |" in text, name


@pytest.fixture(scope="module")
def run_with_a_replan(tmp_path_factory):  # type: ignore[no-untyped-def]
    """A real run in DART with a fault and a replan, so every report section has entries."""
    scene = load_scene(ROOT / "worlds" / "screwdriver.toml")
    out = tmp_path_factory.mktemp("run")
    built = run_scene(scene, out_dir=out, options=RunOptions(faults=(parse_fault("drop@2", scene),)))
    return built, out


@pytest.mark.slow
def test_a_real_report_has_exactly_the_documented_fields(run_with_a_replan) -> None:  # type: ignore[no-untyped-def]
    built, out = run_with_a_replan
    raw = json.loads((out / "report.json").read_text(encoding="utf-8"))
    assert raw["success"] and raw["replans"] and raw["faults"] and raw["steps"]
    report = report_from_dict(raw)  # strict: an undocumented or a missing key raises
    assert report.to_dict() == raw
    assert load_report(out) == report == report_from_dict(built.to_dict())
    # every record's keys are exactly its fields (report_from_dict refuses others), and the
    # options written are the documented ones
    assert set(raw["options"]) == {"max_replans", "physics", "search", "heuristic", "config",
                                   "time_limit", "memory_limit", "plan_file"}
    assert raw["files"][-1] == "report.json" and {"trajectory.npz", "summary.png"} <= set(raw["files"])
    # every transit is recorded with its planner, planning time and joint path length
    transits = [t for step in report.steps for t in step.transits]
    assert transits and {t.planner for t in transits} <= {
        "straight joint segment", "OMPL RRTConnect", "lift / cross / lower"}
    assert all(t.length_rad > 0 and t.planning_time_s > 0 for t in transits)


@pytest.mark.slow
def test_a_real_trajectory_has_exactly_the_documented_arrays(run_with_a_replan) -> None:  # type: ignore[no-untyped-def]
    built, out = run_with_a_replan
    with np.load(out / "trajectory.npz") as data:
        arrays = {k: data[k] for k in data.files}
    assert set(arrays) == {name for name, _, _ in TRAJECTORY_ARRAYS}
    sizes = {"N": len(arrays["time"]), "n": len(arrays["joint_names"]), "M": len(arrays["object_names"]),
             "S": len(arrays["screw_names"]), "A": len(arrays["actions"])}
    for name, shape, _ in TRAJECTORY_ARRAYS:
        expected = tuple(sizes.get(d.strip(), int(d) if d.strip().isdigit() else -1)
                         for d in shape.strip("()").split(",") if d.strip())
        assert arrays[name].shape == expected, name
    assert sizes["N"] == built.metrics.control_steps + 1
    assert list(arrays["actions"]) == [s.action for s in built.steps]


def _minimal() -> dict:  # type: ignore[type-arg]
    return json.loads(json.dumps(Report(
        scene="s.toml", goal="(handempty)", success=True, plan=(), steps=(), initial_facts=(),
        final_facts=(), objects={}, metrics=RunMetrics(
            0, 0, 0, 0.0, {}, {}, {}, 0, math.inf), error=None, error_type=None, exit_code=0,
        planning_time_s=0.0, sim_time_s=0.0, wall_time_s=0.0, replans=(),
        refinement=RefinementRecord(1, 0.5, True, (RefinedActionRecord("(pick s t)", 2.5),)), knowledge=(
            KnowledgeRecord("refinement", 1, "(pick s t)", "excluded", None, "why", ("a", "b"), None),),
        faults=(), seed=None,
        options={}, files=("report.json",), notes=(), versions={}, machine=Machine("cpu", 2, "Linux"),
    ).to_dict()))


def test_a_report_round_trips_and_null_stands_for_a_non_finite_number() -> None:
    raw = _minimal()
    assert raw["metrics"]["real_time_factor"] is None
    report = report_from_dict(raw)
    assert math.isnan(report.metrics.real_time_factor)
    assert report.to_dict() == raw


@pytest.mark.parametrize(
    ("edit", "match"),
    [
        (lambda d: d.update(colour="red"), r"report: unknown key 'colour'; valid choices: .*success"),
        (lambda d: d.pop("goal"), r"report: missing key 'goal'"),
        (lambda d: d.update(success="yes"), r"report.success: expected bool, got 'yes'"),
        (lambda d: d["metrics"].update(control_steps=1.5), r"report.metrics.control_steps: expected int"),
        (lambda d: d.update(steps=[{"action": "(pick a b)"}]), r"report.steps\[0\]: missing key 'ok'"),
        (lambda d: d.update(objects={"s": {"position": [0, 0], "quaternion_wxyz": [1, 0, 0, 0]}}),
         r"report.objects.s.position: expected a list of 3"),
        (lambda d: d.update(plan="(pick a b)"), r"report.plan: expected a list"),
    ],
)
def test_a_bad_report_names_the_key(edit, match) -> None:  # type: ignore[no-untyped-def]
    raw = _minimal()
    edit(raw)
    with pytest.raises(InputError, match=match):
        report_from_dict(raw)


def test_load_report_names_the_file(tmp_path: Path) -> None:
    with pytest.raises(InputError, match=r"missing: cannot read report"):
        load_report(tmp_path / "missing")
    (tmp_path / "report.json").write_text("{not json", encoding="utf-8")
    with pytest.raises(InputError, match=r"report.json: not JSON"):
        load_report(tmp_path)
