"""``summary.png``: the TCP path in 3-D, joints against their limits, screw depth over time.

The only module besides the renderer that imports matplotlib (Agg backend, no display needed).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tooluse.files import atomic_path

__all__ = ["plot_summary"]


def plot_summary(traj: dict[str, np.ndarray], path: str | Path, title: str = "") -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t, q = traj["time"], traj["q"]
    lo, hi = traj["joint_lower"], traj["joint_upper"]
    fig = plt.figure(figsize=(13, 4.6), dpi=100)
    ax = fig.add_subplot(1, 3, 1, projection="3d")
    xyz = traj["tcp_xyz"]
    ax.plot(xyz[:, 0], xyz[:, 1], xyz[:, 2], lw=1.2, color="tab:blue", label="TCP")
    for i, name in enumerate(traj["object_names"]):
        p = traj["object_xyz"][:, i, :]
        ax.plot(p[:, 0], p[:, 1], p[:, 2], lw=0.8, ls="--", label=str(name))
    pts = np.concatenate([xyz, traj["object_xyz"].reshape(-1, 3)])
    mid, half = (pts.max(0) + pts.min(0)) / 2, max(float((pts.max(0) - pts.min(0)).max()) / 2, 0.05)
    ax.set_xlim(mid[0] - half, mid[0] + half)
    ax.set_ylim(mid[1] - half, mid[1] + half)
    ax.set_zlim(mid[2] - half, mid[2] + half)
    ax.set_box_aspect((1.0, 1.0, 1.0))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.set_title("TCP and object paths")
    ax.legend(fontsize=7, loc="upper left")

    ax = fig.add_subplot(1, 3, 2)
    span = np.where(hi - lo > 0, hi - lo, 1.0)
    for j, name in enumerate(traj["joint_names"]):
        ax.plot(t, (q[:, j] - lo[j]) / span[j], lw=1.0, label=str(name).split("_")[-1])
    ax.axhline(0.0, color="k", lw=0.8)
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_ylim(-0.05, 1.05)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("position within range (0 = lower, 1 = upper limit)")
    ax.set_title("Joints against their limits")
    ax.legend(fontsize=7, ncol=4, loc="lower left")

    ax = fig.add_subplot(1, 3, 3)
    depth = traj["screw_depth"]
    for i, name in enumerate(traj["screw_names"]):
        ax.plot(t, depth[:, i] * 1000.0, lw=1.2, label=str(name))
    ax.set_xlabel("time [s]")
    ax.set_ylabel("tip depth below hole entry [mm]")
    ax.set_title("Screw depth")
    if len(traj["screw_names"]):
        ax.legend(fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    try:
        with atomic_path(path) as tmp:  # a unique temporary name: two writers never share one
            fig.savefig(tmp, format="png")
    finally:
        plt.close(fig)
