"""Output files: checked before any work starts, written atomically, errors in one line.

- :func:`check_output_file` / :func:`check_output_dir`: an output path is usable before the
  work starts (its folder exists, is a folder and is writable; the path itself is not a
  folder, or is a writable folder). Only the last component of a path is ever created: a
  missing parent folder is an :class:`~tooluse.errors.InputError` (exit code 2), never made.
- :func:`write_atomically` / :func:`atomic_path`: a temporary file with a unique name in the
  same folder, then a rename, so a reader never sees half a file, and two writers never
  share a temporary file. The file gets ordinary permissions (0666 less the umask).
- Any ``OSError`` while writing (disk full, quota, permissions, a read-only file system)
  becomes an :class:`~tooluse.errors.OutputError` naming the file (exit code 1).

Standard library only, so every layer may use it.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO

from tooluse.errors import InputError, OutputError

__all__ = ["check_output_file", "check_output_dir", "write_atomically", "atomic_path", "write_text", "os_reason"]


def os_reason(exc: OSError) -> str:
    """``No space left on device`` rather than ``[Errno 28] No space left on device: '/t/.x-1.npz'``."""
    return exc.strerror or str(exc)


def _writable_dir(d: Path) -> bool:
    return os.access(d, os.W_OK | os.X_OK)  # also False on a read-only file system (EROFS)


def _where(option: str, path: Path) -> str:
    return f"{option}: {path}" if option else str(path)


def check_output_file(path: str | Path, option: str = "") -> Path:
    """``path`` if a file can be written there: its folder exists and is writable, and it is
    not a folder itself. ``option`` (e.g. ``-o``) prefixes the error message."""
    p = Path(path)
    where = _where(option, p)
    if p.is_dir():
        raise InputError(f"{where}: is a folder; expected a file name")
    parent = p.parent
    if not parent.is_dir():
        what = "is not a folder" if parent.exists() else "does not exist"
        raise InputError(f"{where}: folder '{parent}' {what} (it is not created)")
    if p.exists() and not os.access(p, os.W_OK):
        raise InputError(f"{where}: not writable")
    if p.exists() and not p.is_file():
        return p  # /dev/stdout, a FIFO: written in place (write_text), its folder does not matter
    if not _writable_dir(parent):
        raise InputError(f"{where}: folder '{parent}' is not writable")
    return p


def check_output_dir(path: str | Path, option: str = "", parents: bool = False) -> Path:
    """``path`` if it is a writable folder, or can be made one by creating its last component
    (or, with ``parents``, its missing folders: for a default like ``runs/<time>``)."""
    p = Path(path)
    where = _where(option, p)
    if p.exists():
        if not p.is_dir():
            raise InputError(f"{where}: exists and is not a folder")
        if not _writable_dir(p):
            raise InputError(f"{where}: folder is not writable")
        return p
    parent = p.parent
    while parents and not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir():
        what = "is not a folder" if parent.exists() else "does not exist"
        raise InputError(f"{where}: folder '{parent}' {what} (only the last folder of --out is created)")
    if not _writable_dir(parent):
        raise InputError(f"{where}: cannot create it: folder '{parent}' is not writable")
    return p


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """A unique temporary path beside ``path`` (same suffix) for writers that want a file
    name; renamed to ``path`` when the block ends, removed if it raises. OSError -> OutputError."""
    path = Path(path)
    try:
        fd, tmp_name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}-", suffix=path.suffix)
        os.close(fd)
    except OSError as exc:
        raise OutputError(str(path), os_reason(exc)) from None
    tmp = Path(tmp_name)
    try:
        yield tmp
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise OutputError(str(path), os_reason(exc)) from None
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_atomically(path: str | Path, write: Callable[[IO[bytes]], object]) -> None:
    """Write ``path`` through ``write(f)`` on a temporary file, then rename it into place."""
    with atomic_path(path) as tmp, open(tmp, "wb") as f:
        write(f)


def write_text(path: str | Path, text: str) -> None:
    """Write a text file (UTF-8): atomically for a regular file or a new one, in place for
    anything else (``/dev/stdout``, a FIFO)."""
    p = Path(path)
    data = text.encode("utf-8")
    if p.exists() and not p.is_file():
        try:
            with open(p, "wb") as f:
                f.write(data)
        except OSError as exc:
            raise OutputError(str(p), os_reason(exc)) from None
        return
    def write(f: IO[bytes]) -> None:
        f.write(data)

    write_atomically(p, write)
