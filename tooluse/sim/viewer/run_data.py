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
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from tooluse.errors import InputError, format_choices

if TYPE_CHECKING:
    from tooluse.scene import Scene

__all__ = ["RunDirError", "RunData", "load_run", "frame_indices", "quat_wxyz_to_matrix", "parse_size"]

REQUIRED_ARRAYS = (
    "time", "action_index", "q", "tcp_xyz", "object_xyz", "object_quat_wxyz",
    "actions", "object_names",
)


#: A trajectory whose arrays would need more memory than this is refused before it is read
#: (a long real run is tens of MiB; a header can claim any shape).
MAX_TRAJECTORY_BYTES = 2 << 30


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
        if not isinstance(written, str):
            raise RunDirError(f"{self.run_dir / 'report.json'}: scene: expected a file name (a string), "
                              f"got {type(written).__name__} {_cut(written)}; pass --scene WORLD")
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

    def check_matches(self, n_dofs: int, scene_objects: list[str], scene_file: object = "") -> None:
        """The trajectory fits the scene it is shown in: the arm's joint count, its objects."""
        tp = self.run_dir / "trajectory.npz"
        q = self.traj["q"]
        if q.shape[1] != n_dofs:
            raise RunDirError(f"{tp}: 'q' has {q.shape[1]} joint columns, the arm of {scene_file} has "
                              f"{n_dofs} joints; pass the run's scene with --scene WORLD")
        unknown = [n for n in self.object_names if n not in scene_objects]
        if unknown:
            raise RunDirError(f"{tp}: object_names: {_cut(', '.join(unknown))} not in {scene_file}; valid "
                              f"choices: {format_choices(scene_objects)}; pass the run's scene with --scene WORLD")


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
    except (OSError, UnicodeDecodeError, ValueError, RecursionError) as exc:
        raise RunDirError(f"{rp}: cannot read: {_cut(exc)}") from None
    if not isinstance(report, dict):
        raise RunDirError(f"{rp}: expected a JSON object")
    if not tp.is_file():
        raise RunDirError(f"{tp}: file not found (the run stopped before executing); nothing to show")
    traj = _read_npz(tp)
    _check_shapes(tp, traj)
    return RunData(d, report, traj)


def _read_npz(tp: Path) -> dict[str, np.ndarray]:
    """The arrays of ``trajectory.npz``, refusing (before reading them) more than MAX_TRAJECTORY_BYTES."""
    try:
        with zipfile.ZipFile(tp) as z:
            total = 0
            for info in z.infolist():
                with z.open(info) as f:
                    fmt = np.lib.format
                    read = fmt.read_array_header_1_0 if fmt.read_magic(f) == (1, 0) else fmt.read_array_header_2_0
                    shape, _, dtype = read(f)
                total += int(np.prod(shape, dtype=object)) * dtype.itemsize
                if total > MAX_TRAJECTORY_BYTES:
                    raise RunDirError(f"{tp}: '{info.filename}' declares {_cut(shape)} {dtype} values: the arrays "
                                      f"would take more than {MAX_TRAJECTORY_BYTES >> 20} MiB")
        with np.load(tp, allow_pickle=False) as npz:
            return {k: npz[k] for k in npz.files}
    except RunDirError:
        raise
    except (OSError, ValueError, EOFError, zipfile.BadZipFile, zlib.error, KeyError, TypeError) as exc:
        raise RunDirError(f"{tp}: cannot read: {_cut(exc)}") from None


def _check_shapes(tp: Path, traj: dict[str, np.ndarray]) -> None:
    missing = [k for k in REQUIRED_ARRAYS if k not in traj]
    if missing:
        raise RunDirError(f"{tp}: incomplete: missing arrays {', '.join(missing)}")
    t = traj["time"]
    if t.ndim != 1 or not np.issubdtype(t.dtype, np.number):
        raise RunDirError(f"{tp}: 'time': expected a 1-D array of seconds, got shape {t.shape} ({t.dtype})")
    n = t.shape[0]
    if n == 0:
        raise RunDirError(f"{tp}: incomplete: no recorded steps")
    if not np.all(np.isfinite(t)) or np.any(np.diff(t) < 0):
        raise RunDirError(f"{tp}: 'time': expected finite, non-decreasing seconds")
    m = traj["object_names"].shape[0] if traj["object_names"].ndim == 1 else -1
    expected = {  # name -> (shape with None for "any", what it holds)
        "action_index": ((n,), "one action index per step"),
        "q": ((n, None), "joint positions per step"),
        "tcp_xyz": ((n, 3), "the TCP position per step"),
        "object_xyz": ((n, m, 3), "a position per step and object in object_names"),
        "object_quat_wxyz": ((n, m, 4), "a quaternion per step and object in object_names"),
        "object_names": ((None,), "one name per object"),
        "actions": ((None,), "one name per action"),
    }
    for k, (shape, what) in expected.items():
        a = traj[k]
        if a.ndim != len(shape) or any(w is not None and w != g for w, g in zip(shape, a.shape)):
            want = "(" + ", ".join("*" if w is None else str(w) for w in shape) + ")"
            raise RunDirError(f"{tp}: '{k}' has shape {a.shape}, expected {want} ({what}; 'time' has {n} steps)")
    for k in ("q", "tcp_xyz", "object_xyz", "object_quat_wxyz"):
        if not np.issubdtype(traj[k].dtype, np.number):
            raise RunDirError(f"{tp}: '{k}': expected numbers, got {traj[k].dtype}")
    if not np.issubdtype(traj["action_index"].dtype, np.integer):
        raise RunDirError(f"{tp}: 'action_index': expected integers, got {traj['action_index'].dtype}")


def _cut(value: object, limit: int = 120) -> str:
    text = str(value)
    return text if len(text) <= limit else text[:limit] + "..."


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
