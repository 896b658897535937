"""One sample, run where it lands (a Ray worker or this process), returned as one result row.

A task never writes a file: it returns ``(row, report)`` and the driver stores them.
A row has ``index``, ``params`` (the varied values), the outcome (``success``,
``error_type``, ``error``, ``cause``, ``failing_action``, ``exit_code``, ``replans``,
``faults`` as applied) and the timings (``sim_time_s``, ``wall_time_s``,
``planning_time_s``, ``real_time_factor``, ``task_time_s``: scene building included).
"""

from __future__ import annotations

import re
import socket
import time
from typing import Any

from tooluse.batch.sampling import Sample, build_scene
from tooluse.errors import ToolUseError

__all__ = ["run_sample", "result_row", "lost_row", "cause_of", "VOLATILE_KEYS"]

#: Row keys that differ between two runs of the same sample: timings and the host (the rest must not).
VOLATILE_KEYS = ("wall_time_s", "planning_time_s", "real_time_factor", "task_time_s", "host")

_ACTION = re.compile(r"^\((?:[^()]+)\)")


def cause_of(error: str | None) -> str | None:
    """The part of an error that says why: after 'last problem:' or 'cannot recover:'."""
    if not error:
        return None
    for marker in ("last problem: ", "cannot recover: "):
        if marker in error:
            error = error.split(marker, 1)[1]
    return error


def _failing_action(cause: str | None, steps: list[dict[str, Any]]) -> str | None:
    """The action named at the head of the cause, else the last step that failed."""
    if cause:
        m = _ACTION.match(cause)
        if m:
            return m.group(0)
    failed = [s["action"] for s in steps if not s.get("ok", True)]
    return failed[-1] if failed else None


def _base(sample: Sample) -> dict[str, Any]:
    return {
        "index": sample.index,
        "batch_seed": sample.batch_seed,
        "params": dict(sample.params),
        "scene": sample.scene,
        "goal": sample.goal,
        "arm": sample.arm,
        "physics": sample.physics,
        "run_seed": sample.run_seed,
        "fault": sample.fault.to_dict() if sample.fault is not None else None,
        "host": socket.gethostname(),
    }


def result_row(sample: Sample, report: dict[str, Any], task_time_s: float) -> dict[str, Any]:
    cause = cause_of(report.get("error"))
    return {
        **_base(sample),
        "success": bool(report["success"]),
        "error_type": report.get("error_type"),
        "error": report.get("error"),
        "cause": cause,
        "failing_action": None if report["success"] else _failing_action(cause, report.get("steps", [])),
        "exit_code": report.get("exit_code", 0),
        "plan_length": len(report.get("plan", [])),
        "steps": len(report.get("steps", [])),
        "replans": len(report.get("replans", [])),
        "faults_applied": [f.get("effect") for f in report.get("faults", [])],
        "sim_time_s": report.get("sim_time_s", 0.0),
        "wall_time_s": report.get("wall_time_s", 0.0),
        "planning_time_s": report.get("planning_time_s", 0.0),
        "real_time_factor": report.get("metrics", {}).get("real_time_factor", 0.0),
        "task_time_s": task_time_s,
    }


def lost_row(sample: Sample, error_type: str, error: str, exit_code: int = 1) -> dict[str, Any]:
    """A sample that produced no report (its scene did not build, or its worker kept dying)."""
    row = result_row(sample, {"success": False, "error": error, "error_type": error_type, "exit_code": exit_code}, 0.0)
    row["failing_action"] = None
    return row


def run_sample(
    sample: Sample, keep_report: bool = False, out_dir: str | None = None
) -> tuple[dict[str, Any], dict[str, Any] | None]:
    """Build the sample's scene, run it with its fault; the row and (on request) the report.

    ``out_dir`` (``--only``, in the driver) also writes the run's report.json,
    trajectory.npz and summary.png there, as ``tooluse run --out`` does.
    """
    from tooluse.execution import RunOptions, run_scene

    t0 = time.perf_counter()
    try:
        scene = build_scene(sample)
    except ToolUseError as exc:
        return lost_row(sample, type(exc).__name__, str(exc), exc.exit_code), None
    options = RunOptions(
        max_replans=sample.max_replans,
        faults=(sample.fault,) if sample.fault is not None else (),
        seed=sample.run_seed,
        physics=sample.physics,
    )
    report: Any
    try:
        report = run_scene(scene, sample.goal, out_dir, options=options)
    except ToolUseError as exc:
        report = getattr(exc, "report", None)
        if report is None:
            return lost_row(sample, type(exc).__name__, str(exc), exc.exit_code), None
    except Exception as exc:  # a bug in one sample must not end the campaign: it is a row with its type
        return lost_row(sample, type(exc).__name__, f"{type(exc).__name__}: {exc}"), None
    data = report.to_dict()
    return result_row(sample, data, time.perf_counter() - t0), (data if keep_report else None)
