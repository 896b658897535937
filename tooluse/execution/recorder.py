"""Records the trajectory of a run, one row per control step, and writes ``trajectory.npz``.

The arrays in the file are listed, with their shapes, in
:data:`tooluse.outputs.TRAJECTORY_ARRAYS` (``docs/outputs.md``; ``tests/test_outputs.py``
checks a real file against it).

:meth:`Recorder.record` runs once per control step, so it only appends references
to what the world already has (the arm's joints and TCP pose, the object poses
DART returns, the screw joints' depths); arrays and quaternions are made once,
in :meth:`Recorder.arrays`.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from tooluse.bounds import MAX_RUN_STEPS
from tooluse.errors import LimitReached
from tooluse.files import write_atomically

if TYPE_CHECKING:
    from tooluse.sim import SimWorld

__all__ = ["Recorder", "quaternions_wxyz"]

def quaternions_wxyz(R: np.ndarray) -> np.ndarray:
    """Rotation matrices (..., 3, 3) -> unit quaternions (..., 4), w first, w >= 0."""
    shape = R.shape[:-2]
    if R.size == 0:
        return np.zeros((*shape, 4))
    from scipy.spatial.transform import Rotation  # 0.3 s to import: only when saving

    xyzw = Rotation.from_matrix(R.reshape(-1, 3, 3)).as_quat()
    wxyz = np.concatenate([xyzw[:, 3:], xyzw[:, :3]], axis=1)
    wxyz *= np.where(wxyz[:, :1] < 0, -1.0, 1.0)
    return wxyz.reshape(*shape, 4)


class Recorder:
    """Appends one row per control step; converts to arrays only when asked."""

    def __init__(self, world: SimWorld) -> None:
        self.world = world
        scene = world.scene
        self.object_names = [s.name for s in scene.screws] + [t.name for t in scene.tools]
        self.screw_names = [s.name for s in scene.screws]
        self.actions: list[str] = []
        self.action_index = -1
        #: One tuple per step: (time, action index, q, T_world_tcp, object poses, screw depths).
        #: A row is appended in one operation, so an interrupt never leaves half a row.
        self._rows: list[tuple[Any, ...]] = []
        self._nan = (np.nan,) * len(self.screw_names)
        self.record()

    def begin_action(self, name: str) -> None:
        self.actions.append(name)
        self.action_index = len(self.actions) - 1

    def record(self) -> None:
        """Append the world's current state as one row.

        It keeps references, not copies: the arm's joints (the bytes of its last
        set configuration) and TCP pose as the arm holds them (a read-only array,
        replaced, never changed, when the joints move) and the object poses as the
        world returned them (read-only or new arrays).
        """
        w = self.world
        depths = w.screw_depths(self.screw_names) if w.seated_in else self._nan
        self._rows.append((
            w.time,
            self.action_index,
            w.arm.applied_positions_bytes(),  # what the last step set (or read, in physics)
            w.arm.T_world_tip(copy=False),
            w.object_poses(self.object_names),
            depths,
        ))
        if len(self._rows) == MAX_RUN_STEPS:  # (the row is kept: the report ends with it)
            raise LimitReached(f"a run may take at most {MAX_RUN_STEPS} control steps (tooluse.bounds)")

    @property
    def last_time(self) -> float:
        return float(self._rows[-1][0])

    @property
    def n_steps(self) -> int:
        return len(self._rows)

    def arrays(self) -> dict[str, np.ndarray]:
        arm, n, m = self.world.arm, self.n_steps, len(self.object_names)
        r = dict(zip(("time", "action_index", "q", "tcp", "objects", "screw_depth"),
                     zip(*self._rows)))
        tcp = np.asarray(r["tcp"], dtype=float).reshape(n, 4, 4)
        objects = np.asarray(r["objects"], dtype=float).reshape(n, m, 4, 4)
        return {
            "time": np.asarray(r["time"], dtype=float),
            "action_index": np.asarray(r["action_index"], dtype=int),
            "q": np.frombuffer(b"".join(r["q"]), dtype=float).reshape(n, arm.n_dofs).copy(),
            "tcp_xyz": tcp[:, :3, 3].copy(),
            "tcp_quat_wxyz": quaternions_wxyz(tcp[:, :3, :3]),
            "object_xyz": objects[:, :, :3, 3].copy(),
            "object_quat_wxyz": quaternions_wxyz(objects[:, :, :3, :3]),
            "screw_depth": np.asarray(r["screw_depth"], dtype=float).reshape(n, len(self.screw_names)),
            "actions": np.array(self.actions, dtype=str),
            "object_names": np.array(self.object_names, dtype=str),
            "screw_names": np.array(self.screw_names, dtype=str),
            "joint_names": np.array(arm.joint_names, dtype=str),
            "joint_lower": np.asarray(arm.lower, dtype=float),
            "joint_upper": np.asarray(arm.upper, dtype=float),
        }

    def save(self, path: str | Path, arrays: dict[str, np.ndarray] | None = None) -> None:
        """Write ``trajectory.npz`` atomically (temporary file, then rename)."""
        data: dict[str, Any] = arrays if arrays is not None else self.arrays()
        write_atomically(path, lambda f: np.savez_compressed(f, **data))
