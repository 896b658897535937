"""The summary's statistics: Wilson intervals, bins per varied parameter, causes, distributions."""

from __future__ import annotations

import math

import pytest

from tooluse.batch.summary import format_summary, summarize, wilson_interval


def test_wilson_interval_matches_its_closed_form_and_edge_cases() -> None:
    lo, hi = wilson_interval(0, 10)
    assert lo == 0.0 and hi == pytest.approx(0.2775, abs=1e-4)  # the textbook 0/10 upper bound
    lo, hi = wilson_interval(10, 10)
    assert hi == 1.0 and lo == pytest.approx(1 - 0.2775, abs=1e-4)
    lo, hi = wilson_interval(5, 10)
    assert lo == pytest.approx(1 - hi) and lo < 0.5 < hi
    z = 1.959964
    k, n = 37, 50
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    assert wilson_interval(k, n) == pytest.approx((centre - half, centre + half))
    assert wilson_interval(0, 0) == (0.0, 1.0)


def _row(i: int, success: bool, **params: object) -> dict:
    return {"index": i, "success": success, "params": params, "error_type": None if success else "ExecutionError",
            "failing_action": None if success else "(insert screw1 hole1)", "replans": i % 3,
            "sim_time_s": 10.0 + i, "wall_time_s": 1.0, "real_time_factor": 10.0 + i}


def test_summary_bins_numbers_counts_categories_and_causes() -> None:
    rows = [_row(i, i % 4 != 0, dx=i / 100, kind="drop" if i % 2 else "slip") for i in range(20)]
    s = summarize(rows, bins=5)
    assert s["overall"]["runs"] == 20 and s["overall"]["successes"] == 15
    dx = s["by_param"]["dx"]
    assert len(dx) == 5 and sum(g["runs"] for g in dx) == 20  # every row in exactly one bin, the max included
    kind = {g["bin"]: g for g in s["by_param"]["kind"]}
    assert kind["drop"]["successes"] == 10 and kind["slip"]["successes"] == 5
    assert s["causes"]["by_type_and_action"] == [
        {"error_type": "ExecutionError", "failing_action": "(insert screw1 hole1)", "runs": 5}]
    assert s["distributions"]["sim_time_s"]["max"] == 29.0 and s["distributions"]["replans"]["min"] == 0
    text = "\n".join(format_summary(s))
    assert "| all | | 20 | 75.0 |" in text and "| kind | drop | 10 | 100.0 |" in text
