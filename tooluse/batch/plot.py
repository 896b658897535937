"""``DIR/summary.png``: success rate against each varied parameter, and the failure causes."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

__all__ = ["plot_batch_summary"]


def plot_batch_summary(summary: dict[str, Any], path: str | Path, title: str = "") -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    params = [(n, [b for b in g if b["runs"]]) for n, g in summary["by_param"].items()]
    params = [(n, g) for n, g in params if g]  # empty bins are not drawn
    causes = summary["causes"]["by_type_and_action"]
    panels = len(params) + 1
    cols = min(3, panels)
    rows = math.ceil(panels / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.8 * cols, 3.4 * rows), squeeze=False)
    flat = [ax for row in axes for ax in row]
    for ax, (name, groups) in zip(flat, params):
        x = range(len(groups))
        rate = [100 * (g["rate"] or 0.0) for g in groups]
        low = [max(0.0, r - 100 * g["ci95"][0]) for r, g in zip(rate, groups)]  # rounding: never below 0
        high = [max(0.0, 100 * g["ci95"][1] - r) for r, g in zip(rate, groups)]
        ax.errorbar(list(x), rate, yerr=[low, high], fmt="o-", capsize=3)
        ax.set_xticks(list(x), [g["bin"] for g in groups], rotation=30, ha="right", fontsize=7)
        ax.set_ylim(-5, 105)
        ax.set_ylabel("success % (95 % Wilson)")
        ax.set_title(name, fontsize=9)
        for i, g in enumerate(groups):
            ax.annotate(str(g["runs"]), (i, 2), ha="center", fontsize=6, color="grey")
    ax = flat[len(params)]
    if causes:
        labels = [f"{c['error_type']}\n{c['failing_action']}"[:60] for c in causes[:12]]
        ax.barh(range(len(labels)), [c["runs"] for c in causes[:12]], color="tab:red")
        ax.set_yticks(range(len(labels)), labels, fontsize=6)
        ax.invert_yaxis()
        ax.set_xlabel("failed runs")
    else:
        ax.text(0.5, 0.5, "no failures", ha="center", va="center", transform=ax.transAxes)
        ax.set_xticks([])
        ax.set_yticks([])
    ax.set_title("failure causes (error type, failing action)", fontsize=9)
    for ax in flat[panels:]:
        ax.axis("off")
    overall = summary["overall"]
    if overall["runs"]:
        lo, hi = overall["ci95"]
        title = f"{title}  {overall['successes']}/{overall['runs']} succeeded ({100 * lo:.0f}–{100 * hi:.0f} %)".strip()
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
