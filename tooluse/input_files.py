"""Bounded reading of the text files a user names (scenes, PDDL, plans).

A file is opened without blocking (a FIFO must not hang the reader), refused
unless it is a regular file (``/dev/zero``, a FIFO, a directory), read up to a
size limit (``st_size`` alone is not a bound: a file may grow while read) and
decoded as UTF-8. Every refusal is an :class:`UnreadableFile` whose
``reason`` is one short phrase; callers name the file and the key in their own
error type. Standard library only, so every layer may use it.
"""

from __future__ import annotations

import os
import stat

__all__ = ["UnreadableFile", "read_text_bounded"]


class UnreadableFile(Exception):
    """A file that is not a readable, regular, small-enough UTF-8 text file."""

    def __init__(self, reason: str) -> None:
        self.reason = reason
        super().__init__(reason)


def read_text_bounded(path: str | os.PathLike[str], limit: int) -> str:
    """The UTF-8 text of the regular file ``path``, at most ``limit`` bytes."""
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0)
    try:
        fd = os.open(path, flags)
    except OSError as exc:
        raise UnreadableFile(exc.strerror or str(exc)) from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise UnreadableFile(f"not a regular file ({_kind(info.st_mode)})")
        if info.st_size > limit:
            raise UnreadableFile(f"file is {info.st_size} bytes; the limit is {limit}")
        chunks, size = [], 0
        while size <= limit:
            chunk = os.read(fd, min(1 << 20, limit + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
        if size > limit:
            raise UnreadableFile(f"file is larger than the limit of {limit} bytes")
    except OSError as exc:
        raise UnreadableFile(exc.strerror or str(exc)) from None
    finally:
        os.close(fd)
    data = b"".join(chunks)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise UnreadableFile(f"not UTF-8 text ({exc.reason} at byte {exc.start})") from None


def _kind(mode: int) -> str:
    for test, name in ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO"),
                       (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
                       (stat.S_ISSOCK, "a socket")):
        if test(mode):
            return name
    return "not a file"
