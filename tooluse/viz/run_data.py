"""A finished run read back from its folder: ``report.json`` + ``trajectory.npz`` (+ its scene).

Both files are checked when loaded; a missing or incomplete one is a
:class:`RunDirError` (exit code 2) naming the file and what is missing. The scene
(needed for the arm model and the objects' shapes) is the report's ``scene`` path,
tried as written, relative to the current folder, then relative to the run folder and
its parents; ``scene=`` overrides it.
"""

from __future__ import annotations

import json
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from tooluse.errors import InputError

if TYPE_CHECKING:
    from tooluse.scene import Scene

__all__ = ["RunDirError", "RunData", "load_run", "frame_indices", "quat_wxyz_to_matrix", "parse_size"]

REQUIRED_ARRAYS = (
    "time", "action_index", "q", "tcp_xyz", "object_xyz", "object_quat_wxyz",
    "actions", "object_names",
)


class RunDirError(InputError):
    """A run folder, or a file in it, is missing or incomplete."""


@dataclass(frozen=True)
class RunData:
    run_dir: Path
    report: dict[str, Any]
    traj: dict[str, np.ndarray] = field(repr=False)

    @property
    def n_steps(self) -> int:
        return int(self.traj["time"].shape[0])

    @property
    def actions(self) -> list[str]:
        return [str(a) for a in self.traj["actions"]]

    @property
    def object_names(self) -> list[str]:
        return [str(n) for n in self.traj["object_names"]]

    def action_at(self, k: int) -> tuple[int, str]:
        """(index into ``actions`` or -1, the action's name or 'start') at step ``k``."""
        i = int(self.traj["action_index"][k])
        return i, (self.actions[i] if 0 <= i < len(self.actions) else "start")

    def object_poses(self, k: int) -> dict[str, np.ndarray]:
        """Name -> 4x4 ``T_world_object`` at step ``k``."""
        xyz, quat = self.traj["object_xyz"][k], self.traj["object_quat_wxyz"][k]
        out = {}
        for j, name in enumerate(self.object_names):
            T = np.eye(4)
            T[:3, :3] = quat_wxyz_to_matrix(quat[j])
            T[:3, 3] = xyz[j]
            out[name] = T
        return out

    def scene_path(self, override: str | Path | None = None) -> Path:
        if override is not None:
            p = Path(override)
            if not p.is_file():
                raise RunDirError(f"{p}: scene file not found")
            return p
        written = self.report.get("scene")
        if not written:
            raise RunDirError(f"{self.run_dir / 'report.json'}: scene: missing; pass --scene WORLD")
        p = Path(written)
        candidates = [p] if p.is_absolute() else [p, *(d / p for d in [self.run_dir, *self.run_dir.resolve().parents])]
        for c in candidates:
            if c.is_file():
                return c
        raise RunDirError(
            f"{self.run_dir / 'report.json'}: scene: file '{written}' not found (tried the current "
            f"folder and the run folder's parents); pass --scene WORLD"
        )

    def load_scene(self, override: str | Path | None = None) -> Scene:
        from tooluse.scene import load_scene

        return load_scene(self.scene_path(override))


def load_run(run_dir: str | Path) -> RunData:
    """Read ``report.json`` and ``trajectory.npz`` of a run folder; raise RunDirError if unusable."""
    d = Path(run_dir)
    if not d.is_dir():
        raise RunDirError(f"{d}: run folder not found (expected the --out folder of `tooluse run`)")
    rp, tp = d / "report.json", d / "trajectory.npz"
    try:
        report = json.loads(rp.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise RunDirError(f"{rp}: file not found; is {d} the folder of a `tooluse run`?") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise RunDirError(f"{rp}: cannot read: {exc}") from None
    if not isinstance(report, dict):
        raise RunDirError(f"{rp}: expected a JSON object")
    try:
        with np.load(tp, allow_pickle=False) as npz:
            traj = {k: npz[k] for k in npz.files}
    except FileNotFoundError:
        raise RunDirError(
            f"{tp}: file not found (the run stopped before executing); nothing to show"
        ) from None
    except (OSError, ValueError, zipfile.BadZipFile, EOFError) as exc:
        raise RunDirError(f"{tp}: cannot read: {exc}") from None
    missing = [k for k in REQUIRED_ARRAYS if k not in traj]
    if missing:
        raise RunDirError(f"{tp}: incomplete: missing arrays {', '.join(missing)}")
    n = traj["time"].shape[0]
    if n == 0:
        raise RunDirError(f"{tp}: incomplete: no recorded steps")
    for k in ("action_index", "q", "tcp_xyz", "object_xyz", "object_quat_wxyz"):
        if traj[k].shape[0] != n:
            raise RunDirError(f"{tp}: incomplete: '{k}' has {traj[k].shape[0]} rows, 'time' has {n}")
    return RunData(d, report, traj)


def frame_indices(time: np.ndarray, fps: float, speed: float) -> np.ndarray:
    """Trajectory rows to show at ``fps`` frames per second of video, ``speed`` seconds of
    simulated time per second of video: one frame every ``speed / fps`` simulated seconds,
    from the first row, plus the last row (so the end state is always shown)."""
    if not fps > 0 or not speed > 0:
        raise ValueError(f"fps and speed must be positive, got {fps!r}, {speed!r}")
    t0, t1 = float(time[0]), float(time[-1])
    n = int(np.floor((t1 - t0) * fps / speed + 1e-9)) + 1
    targets = t0 + np.arange(n) * (speed / fps)
    tol = 1e-9 * max(1.0, abs(t1))  # the row recorded at (or just before) each frame's time
    idx = np.clip(np.searchsorted(time, targets + tol, side="right") - 1, 0, len(time) - 1)
    if idx[-1] != len(time) - 1:
        idx = np.append(idx, len(time) - 1)
    return idx


def quat_wxyz_to_matrix(q: np.ndarray) -> np.ndarray:
    w, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def parse_size(text: str) -> tuple[int, int]:
    """``'640x480'`` -> (640, 480); InputError naming the expected form otherwise."""
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise InputError(f"--size: expected WIDTHxHEIGHT in pixels, e.g. 640x480; got '{text}'") from None
    if not (64 <= w <= 4096 and 64 <= h <= 4096):
        raise InputError(f"--size: width and height must be within 64..4096 pixels; got '{text}'")
    return w, h
