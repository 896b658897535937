"""DART's C++ messages: what dartpy writes to file descriptor 2, collected instead of printed.

DartLoader reports why a robot model does not load only on stderr (and ``clone()``
repeats a skeleton's load warnings there); :func:`captured_stderr` collects those
lines, without ANSI colours, so callers can log them or put them in an error.
"""

from __future__ import annotations

import contextlib
import os
import re
import sys
import tempfile
from collections.abc import Iterator

__all__ = ["captured_stderr"]

_ANSI = re.compile(r"\x1b\[[0-9;]*m")


@contextlib.contextmanager
def captured_stderr() -> Iterator[list[str]]:
    """Collect what C++ code writes to file descriptor 2 (DART's warnings) into a list.

    Not thread-safe (it swaps the process-wide fd 2); used only around model loading.
    """
    lines: list[str] = []
    try:
        saved = os.dup(2)
    except OSError:  # no usable fd 2: nothing to capture
        yield lines
        return
    with tempfile.TemporaryFile() as tmp:
        sys.stderr.flush()
        os.dup2(tmp.fileno(), 2)
        try:
            yield lines
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            text = _ANSI.sub("", tmp.read().decode("utf-8", errors="replace"))
            lines.extend(line.strip() for line in text.splitlines() if line.strip())
