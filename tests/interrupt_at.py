"""Run ``tooluse`` with signals sent to itself at chosen points: a test driver, not part of tooluse.

    python tests/interrupt_at.py POINT=SIG [POINT=SIG ...] -- run WORLD --out DIR ...

``POINT`` is ``module:Qual.name`` (the signal is sent to this process just before the
function is called; ``#K`` after it: on its K-th call), ``import:MODULE`` (just before
MODULE is first imported) or ``atexit`` (while the interpreter shuts down, after main). ``SIG`` is INT, TERM or HUP. The signal is real (``os.kill``
on this process), so it meets whatever handlers tooluse has installed at that moment,
exactly as one from a user would, but at a point a test can name. The library has no
test hook: this file wraps the named functions from outside, then calls
``tooluse.cli.main`` with the remaining arguments.
"""

from __future__ import annotations

import atexit
import importlib
import importlib.abc
import os
import signal
import sys
from typing import Any


def _send(sig: str) -> None:
    os.kill(os.getpid(), getattr(signal, f"SIG{sig}"))


def _at_exit(sig: str) -> None:
    """The signal as it meets a process that Python is finalizing: after the atexit handlers,
    Python resets every signal with a Python-level handler to SIG_DFL (only SIG_IGN stays)."""
    signum = getattr(signal, f"SIG{sig}")
    if callable(signal.getsignal(signum)):
        signal.signal(signum, signal.SIG_DFL)
    _send(sig)


class _BeforeImport(importlib.abc.MetaPathFinder):
    def __init__(self, module: str, sig: str) -> None:
        self.module, self.sig, self.done = module, sig, False

    def find_spec(self, name: str, path: Any, target: Any = None) -> None:
        if name == self.module and not self.done:
            self.done = True
            _send(self.sig)
        return None  # the ordinary finders import it


def _wrap(point: str, sig: str) -> None:
    target, _, nth = point.partition("#")
    module_name, _, qual = target.partition(":")
    owner: Any = importlib.import_module(module_name)
    *path, name = qual.split(".")
    for part in path:
        owner = getattr(owner, part)
    original = getattr(owner, name)
    calls = [0]
    want = int(nth or 1)

    def wrapper(*args: Any, **kwargs: Any) -> Any:
        calls[0] += 1
        if calls[0] == want:
            _send(sig)
        return original(*args, **kwargs)

    setattr(owner, name, wrapper)


def main() -> int:
    split = sys.argv.index("--")
    points, argv = sys.argv[1:split], sys.argv[split + 1:]
    for spec in points:
        point, _, sig = spec.rpartition("=")
        if point == "atexit":
            atexit.register(_at_exit, sig)  # registered before tooluse's own: runs after it
        elif point.startswith("import:"):
            sys.meta_path.insert(0, _BeforeImport(point[len("import:"):], sig))
        else:
            _wrap(point, sig)
    from tooluse.cli import main as tooluse_main

    return tooluse_main(argv)


if __name__ == "__main__":
    raise SystemExit(main())
