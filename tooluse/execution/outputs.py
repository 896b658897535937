"""A run's output folder: checked before the run, created and locked when it starts, report last.

The contract (``docs/outputs-and-interrupts.md``):

- :meth:`RunFolder.check` (before any work): the folder exists and is writable, or only its
  last component is missing and its parent is writable; a folder that holds an earlier run
  (any of :data:`RUN_FILES`) is refused unless ``overwrite``. Problems are InputErrors (exit 2).
- :meth:`RunFolder.open` (when the run starts): creates the folder (only its last component;
  a default ``runs/<time>`` folder gets a unique name: ``-2``, ``-3``, ... on a clash), takes
  an exclusive lock on it (``flock`` on the folder itself: a second run into the same folder
  is refused while the first one runs), and with ``overwrite`` removes the earlier run's
  files, report first, so old and new files never sit side by side.
- The files are written trajectory, plot, (video), and ``report.json`` last, each
  atomically; :attr:`RunFolder.report` is set once the report is on disk, so the caller
  knows whether it was written. :meth:`RunFolder.close` releases the lock.
"""

from __future__ import annotations

import logging
import os
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from tooluse.errors import InputError, OutputError
from tooluse.files import check_output_dir
from tooluse.interrupts import Deferred

try:
    import fcntl
except ImportError:  # not POSIX: no lock, everything else the same
    fcntl = None  # type: ignore[assignment]

__all__ = ["RUN_FILES", "RunFolder", "default_run_dir"]

log = logging.getLogger(__name__)

#: The files a run writes; any of them in a folder means it holds an earlier run.
RUN_FILES = ("report.json", "trajectory.npz", "summary.png", "run.gif", "run.mp4")


def default_run_dir() -> Path:
    return Path("runs") / time.strftime("%Y%m%d-%H%M%S")


class RunFolder:
    """Where one run writes; ``path=None`` means a new folder ``runs/<YYYYmmdd-HHMMSS>``."""

    def __init__(self, path: str | Path | None, overwrite: bool = False) -> None:
        self.default = path is None
        self.path = default_run_dir() if path is None else Path(path)
        self.overwrite = overwrite
        self.report: Any = None  #: the RunReport once report.json is written
        self.files: list[str] = []  #: the files of this run written so far (names in the folder)
        self._fd: int | None = None
        self.started = False  #: True once open() made and locked the folder: it will get a report

    def earlier_run(self) -> list[str]:
        return [n for n in RUN_FILES if (self.path / n).exists()]

    def _refuse_earlier(self) -> None:
        found = self.earlier_run()
        if found and not self.overwrite:
            raise InputError(
                f"--out: {self.path}: holds an earlier run ({', '.join(found)}); pass --overwrite "
                f"to replace it, or choose another folder"
            )

    def check(self) -> Path:
        """Before the run: InputError (exit 2) if the folder cannot be used; creates nothing."""
        check_output_dir(self.path, "--out", parents=self.default)
        if self.path.is_dir() and not self.default:  # a default name that is taken gets a suffix
            self._refuse_earlier()
        return self.path

    def open(self) -> None:
        """Create (last component only), lock, and clear an earlier run's files (with overwrite)."""
        self.check()
        if self.default:
            self.path = _make_unique(self.path)
        else:
            try:
                self.path.mkdir(exist_ok=True)
            except OSError as exc:
                raise InputError(f"--out: {self.path}: cannot create the folder: {exc.strerror or exc}") from None
        self.lock()
        try:
            if not self.default:  # a new default folder is empty
                self._refuse_earlier()  # again, under the lock: another run may have finished meanwhile
                if self.overwrite:
                    self._remove_earlier()
        except BaseException:
            self.close()
            raise
        self.started = True

    def lock(self) -> None:
        """Lock the folder against another run (no-op where the file system has no locks)."""
        if fcntl is None:
            return
        fd = os.open(self.path, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            raise InputError(f"--out: {self.path}: another tooluse run is writing to this folder") from None
        except OSError as exc:  # a file system without locks: run unlocked, but say so
            log.warning("%s: cannot lock the folder (%s); two runs into it would mix", self.path, exc.strerror)
            os.close(fd)
            return
        self._fd = fd

    def _remove_earlier(self) -> None:
        found = self.earlier_run()
        for name in sorted(found, key=lambda n: n != "report.json"):  # the report first
            (self.path / name).unlink(missing_ok=True)
        for name in RUN_FILES:  # temporary files of a run that was killed while writing
            stem, suffix = os.path.splitext(name)
            for tmp in self.path.glob(f".{stem}-*{suffix}"):
                tmp.unlink(missing_ok=True)
        if found:
            log.info("%s: removed the earlier run's %s", self.path, ", ".join(found))

    def save(self, report: Any, recorder: Any, arrays: dict[str, np.ndarray] | None, title: str,
             signals: Deferred, video: Callable[[Path, dict[str, np.ndarray]], str] | None = None) -> None:
        """Write the run's files, ``report.json`` last, and release the folder.

        A file that cannot be written fails a run that had succeeded (exit code 1, the
        report says which file) and is a note in the report of a run that had failed.
        If the report itself cannot be written, OutputError is raised and no report
        exists: none of an earlier run either (``open`` removed it)."""
        failed: list[OutputError] = []

        def attempt(name: str, write: Callable[[], object]) -> None:
            try:
                written = write()
                self.files.append(written if isinstance(written, str) else name)
            except OutputError as exc:
                failed.append(exc)
            except Exception as exc:  # a plot or a video must never hide the run's outcome
                log.warning("%s not written: %s", name, exc)
                report.notes.append(f"{name} not written: {exc}")

        try:
            if arrays is not None and recorder is not None:
                attempt("trajectory.npz", lambda: recorder.save(self.path / "trajectory.npz", arrays))
                if not failed:
                    attempt("summary.png", lambda: _plot(arrays, self.path / "summary.png", title))
                if video is not None and not failed:
                    if not signals.run_interruptible(lambda: attempt("the video", lambda: video(self.path, arrays))):
                        report.notes.append("the video not written: interrupted")
            if failed:
                if report.exit_code == 0:
                    report.success = False
                    report.error, report.error_type, report.exit_code = str(failed[0]), "OutputError", 1
                report.notes += [str(e) for e in failed if str(e) != report.error]
            report.files = [*self.files, "report.json"]
            try:
                report.write(self.path / "report.json")
            except OutputError as exc:
                run = f" (the run: {report.error})" if report.error else ""
                raise OutputError(exc.path, f"{exc.reason}{run}") from None
            self.files.append("report.json")
            self.report = report
        finally:
            self.close()
        if failed and report.error_type == "OutputError":
            raise failed[0]

    def close(self) -> None:
        if self._fd is not None:
            os.close(self._fd)  # closing releases the lock
            self._fd = None

    def __repr__(self) -> str:
        return f"RunFolder({str(self.path)!r}, overwrite={self.overwrite})"


def _make_unique(base: Path) -> Path:
    base.parent.mkdir(parents=True, exist_ok=True)
    for k in range(1, 1000):
        p = base if k == 1 else base.with_name(f"{base.name}-{k}")
        try:
            p.mkdir()
            return p
        except FileExistsError:
            continue
        except OSError as exc:
            raise InputError(f"--out: {p}: cannot create the folder: {exc.strerror or exc}") from None
    raise InputError(f"--out: {base}: 999 folders of this name exist already")


def _plot(arrays: dict[str, np.ndarray], path: Path, title: str) -> None:
    from tooluse.execution.plot import plot_summary  # matplotlib: only when a run has ended

    plot_summary(arrays, path, title=title)
