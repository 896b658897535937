"""``DIR/summary.json``: what a batch shows, computed from its rows alone.

- ``overall``: runs, successes, success rate with its 95 % Wilson interval;
- ``by_param``: the same per varied parameter (``params`` of the rows), numbers in
  equal-width bins over the drawn range, strings and booleans per value;
- ``causes``: failures counted by error type, by failing action, and by both;
- ``distributions``: replans, sim time, wall time and real-time factor
  (min, median, mean, 95th percentile, max).
"""

from __future__ import annotations

import math
import statistics
from collections import Counter
from typing import Any

__all__ = ["wilson_interval", "summarize", "format_summary", "DISTRIBUTIONS"]

DISTRIBUTIONS = ("replans", "sim_time_s", "wall_time_s", "real_time_factor")
MAX_CATEGORIES = 24  # a string parameter with more values is shown by its most common ones


def wilson_interval(successes: int, n: int, z: float = 1.959964) -> tuple[float, float]:
    """The 95 % Wilson score interval of a success rate (well behaved at 0 and n)."""
    if n == 0:
        return (0.0, 1.0)
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    lo = 0.0 if successes == 0 else max(0.0, centre - half)
    hi = 1.0 if successes == n else min(1.0, centre + half)  # exact at the ends, not 1 - 1e-16
    return (lo, hi)


def _rate(rows: list[dict[str, Any]]) -> dict[str, Any]:
    k, n = sum(bool(r["success"]) for r in rows), len(rows)
    lo, hi = wilson_interval(k, n)
    return {"runs": n, "successes": k, "rate": k / n if n else None, "ci95": [lo, hi]}


def _numeric(values: list[Any]) -> bool:
    return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)


def _by_param(rows: list[dict[str, Any]], name: str, bins: int) -> list[dict[str, Any]]:
    with_value = [r for r in rows if r["params"].get(name) is not None]
    values = [r["params"][name] for r in with_value]
    if not values:
        return []
    distinct = sorted(set(values), key=str)
    whole = all(isinstance(v, int) and not isinstance(v, bool) for v in values)
    # drawn from a range: binned; a few whole numbers (an action index, a case): per value
    if _numeric(values) and len(distinct) > (MAX_CATEGORIES if whole else 1):
        lo, hi = min(values), max(values)
        width = (hi - lo) / bins
        out = []
        for b in range(bins):
            a, z = lo + b * width, lo + (b + 1) * width
            inside = [r for r in with_value if a <= r["params"][name] < z or (b == bins - 1 and r["params"][name] == hi)]
            out.append({"bin": f"[{a:.4g}, {z:.4g}{']' if b == bins - 1 else ')'}", "lo": a, "hi": z, **_rate(inside)})
        return out
    if _numeric(values):
        distinct = sorted(distinct)
    else:
        distinct = [v for v, _ in Counter(map(str, values)).most_common(MAX_CATEGORIES)]
        with_value = [dict(r, params={**r["params"], name: str(r["params"][name])}) for r in with_value]
    return [{"bin": str(v), "value": v, **_rate([r for r in with_value if r["params"][name] == v])} for v in distinct]


def _distribution(raw: list[Any]) -> dict[str, float] | None:
    values = sorted(float(v) for v in raw if v is not None and math.isfinite(v))
    if not values:
        return None
    p95 = values[min(len(values) - 1, math.ceil(0.95 * len(values)) - 1)]
    return {"min": values[0], "median": statistics.median(values), "mean": statistics.fmean(values),
            "p95": p95, "max": values[-1]}


def summarize(rows: list[dict[str, Any]], bins: int = 5) -> dict[str, Any]:
    failed = [r for r in rows if not r["success"]]
    names = sorted({k for r in rows for k in r["params"]})
    by_type = Counter(r["error_type"] or "none" for r in failed)
    by_action = Counter(r["failing_action"] or "-" for r in failed)
    both = Counter((r["error_type"] or "none", r["failing_action"] or "-") for r in failed)
    return {
        "overall": _rate(rows),
        "by_param": {n: _by_param(rows, n, bins) for n in names},
        "causes": {
            "by_error_type": dict(by_type.most_common()),
            "by_failing_action": dict(by_action.most_common()),
            "by_type_and_action": [{"error_type": t, "failing_action": a, "runs": k} for (t, a), k in both.most_common()],
        },
        "distributions": {d: _distribution([r.get(d) for r in rows]) for d in DISTRIBUTIONS},
    }


def _pct(rate: dict[str, Any]) -> str:
    if not rate["runs"]:
        return "| 0 | - | - |"
    lo, hi = rate["ci95"]
    return f"| {rate['runs']} | {100 * rate['rate']:.1f} | {100 * lo:.1f} – {100 * hi:.1f} |"


def format_summary(summary: dict[str, Any]) -> list[str]:
    """The summary as Markdown tables (the CLI prints them)."""
    lines = ["| parameter | value | runs | success % | 95 % interval |", "|---|---|---|---|---|",
             f"| all | | {_pct(summary['overall'])[2:]}"]
    for name, groups in summary["by_param"].items():
        for g in groups:
            if g["runs"] == 0:  # an empty bin of a skewed parameter: in summary.json, not in the table
                continue
            lines.append(f"| {name} | {g['bin']} {_pct(g)}")
    causes = summary["causes"]["by_type_and_action"]
    if causes:
        lines += ["", "| error type | failing action | runs |", "|---|---|---|"]
        lines += [f"| {c['error_type']} | {c['failing_action']} | {c['runs']} |" for c in causes]
    lines += ["", "| distribution | min | median | mean | p95 | max |", "|---|---|---|---|---|---|"]
    for name, d in summary["distributions"].items():
        if d is not None:
            lines.append(f"| {name} | " + " | ".join(f"{d[k]:.3g}" for k in ("min", "median", "mean", "p95", "max")) + " |")
    return lines
