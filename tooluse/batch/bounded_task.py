"""One sample run through the executor *and* judged against the reference bound, as one row.

The task of ``tools/bench_scenes.py`` (a :data:`~tooluse.batch.ray_pool.TaskFn`): the row of
:func:`tooluse.batch.task.run_sample`, plus what the scene benchmark reads off the report
and the bound (:func:`tooluse.batch.reach_bound.reference_bound`, on the same scene):

- ``moved``: the arm executed at least one action (``steps == []`` means the run failed
  before the arm moved);
- ``collisions``: motions ended by a contact no skill allowed (the report's metrics);
- ``refinement_time_s``: the report's ``refinement.time_s`` (None when the executor does
  not refine);
- ``repeated_failures``: failed steps whose action and error, numbers aside (a contact's
  depth, a residual), repeat an earlier failed step of the run: the same motion failing
  the same way again, between the same bodies;
- ``bound``: the bound's verdict (``feasible``, ``reason``, ``time_s``).
"""

from __future__ import annotations

import re
from typing import Any

from tooluse.batch.reach_bound import reference_bound
from tooluse.batch.sampling import Sample, build_scene
from tooluse.batch.task import run_sample
from tooluse.errors import ToolUseError

__all__ = ["run_with_bound", "report_fields"]

_NUMBER = re.compile(r"(?<![A-Za-z_\d])[-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def report_fields(report: dict[str, Any] | None) -> dict[str, Any]:
    """``moved``, ``collisions``, ``refinement_time_s``, ``repeated_failures`` of a run's report."""
    if report is None:
        return {"moved": False, "collisions": 0, "refinement_time_s": None, "repeated_failures": 0}
    steps = report.get("steps", [])
    seen: set[tuple[str, str]] = set()
    repeated = 0
    for s in steps:
        if s.get("ok", True) or not s.get("error"):
            continue
        key = (s["action"], _NUMBER.sub("#", s["error"]))
        repeated += key in seen
        seen.add(key)
    refinement = report.get("refinement") or {}
    return {
        "moved": bool(steps),
        "collisions": int(report.get("metrics", {}).get("collisions", 0)),
        "refinement_time_s": refinement.get("time_s"),
        "repeated_failures": repeated,
    }


def run_with_bound(sample: Sample, keep_report: bool = False) -> tuple[dict[str, Any], dict[str, Any] | None]:
    """Run ``sample`` (its report kept for the fields above), then compute its bound."""
    row, report = run_sample(sample, keep_report=True)
    row.update(report_fields(report))
    try:
        row["bound"] = reference_bound(build_scene(sample), sample.goal).to_dict()
    except ToolUseError as exc:
        row["bound"] = {"feasible": False, "reason": f"{type(exc).__name__}: {exc}", "time_s": 0.0}
    for key in ("plan", "actions"):
        row["bound"].pop(key, None)  # the row stays small: reference_bound(scene) gives the whole walk
    return row, (report if keep_report else None)
