"""Records the trajectory of a run, one row per control step, and writes ``trajectory.npz``.

Arrays in the file (N steps, n joints, M objects, S screws):

- ``time`` (N,) simulated seconds; ``action_index`` (N,) index into ``actions``
- ``q`` (N, n) joint positions; ``joint_names``, ``joint_lower``, ``joint_upper`` (n,)
- ``tcp_xyz`` (N, 3), ``tcp_quat_wxyz`` (N, 4): the hand's TCP in the world
- ``object_names`` (M,), ``object_xyz`` (N, M, 3), ``object_quat_wxyz`` (N, M, 4)
- ``screw_names`` (S,), ``screw_depth`` (N, S): tip depth below its hole's entry once the
  screw is seated on a screw joint, NaN before
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np

from tooluse.geometry import quaternion_wxyz_from_matrix
from tooluse.perception import screw_depth

__all__ = ["Recorder"]


class Recorder:
    def __init__(self, world) -> None:  # type: ignore[no-untyped-def]
        self.world = world
        scene = world.scene
        self.object_names = [s.name for s in scene.screws] + [t.name for t in scene.tools]
        self.screws = list(scene.screws)
        self.actions: list[str] = []
        self.action_index = -1
        self._rows: dict[str, list] = {  # type: ignore[type-arg]
            k: [] for k in ("time", "action_index", "q", "tcp_xyz", "tcp_quat_wxyz", "object_xyz", "object_quat_wxyz", "screw_depth")
        }
        self.record()

    def begin_action(self, name: str) -> None:
        self.actions.append(name)
        self.action_index = len(self.actions) - 1

    def record(self) -> None:
        w = self.world
        r = self._rows
        r["time"].append(w.time)
        r["action_index"].append(self.action_index)
        r["q"].append(w.arm.positions())
        T = w.arm.T_world_tip()
        r["tcp_xyz"].append(T[:3, 3].copy())
        r["tcp_quat_wxyz"].append(quaternion_wxyz_from_matrix(T[:3, :3]))
        poses = [w.T_world(n) for n in self.object_names]
        r["object_xyz"].append([P[:3, 3].copy() for P in poses])
        r["object_quat_wxyz"].append([quaternion_wxyz_from_matrix(P[:3, :3]) for P in poses])
        depths = []
        if w.seated_in:
            snap = w.snapshot()
            for s in self.screws:
                hole = w.seated_in.get(s.name)
                depths.append(screw_depth(snap, s, w.scene.hole(hole)) if hole else np.nan)
        else:
            depths = [np.nan] * len(self.screws)
        r["screw_depth"].append(depths)

    @property
    def n_steps(self) -> int:
        return len(self._rows["time"])

    def arrays(self) -> dict[str, np.ndarray]:
        arm = self.world.arm
        out = {k: np.asarray(v, dtype=float) for k, v in self._rows.items()}
        out["action_index"] = out["action_index"].astype(int)
        out["object_xyz"] = out["object_xyz"].reshape(self.n_steps, len(self.object_names), 3)
        out["object_quat_wxyz"] = out["object_quat_wxyz"].reshape(self.n_steps, len(self.object_names), 4)
        out["screw_depth"] = out["screw_depth"].reshape(self.n_steps, len(self.screws))
        out["actions"] = np.array(self.actions, dtype=str)
        out["object_names"] = np.array(self.object_names, dtype=str)
        out["screw_names"] = np.array([s.name for s in self.screws], dtype=str)
        out["joint_names"] = np.array(arm.joint_names, dtype=str)
        out["joint_lower"] = np.asarray(arm.lower, dtype=float)
        out["joint_upper"] = np.asarray(arm.upper, dtype=float)
        return out

    def save(self, path: str | Path) -> None:
        """Write ``trajectory.npz`` atomically (temporary file, then rename)."""
        path = Path(path)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".trajectory-", suffix=".npz")
        try:
            with os.fdopen(fd, "wb") as f:
                np.savez_compressed(f, **self.arrays())
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
