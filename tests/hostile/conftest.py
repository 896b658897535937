"""The hostile-input suite: the CLI given bad input, as a careless or hostile user would.

Every case runs ``tooluse.cli.main`` in-process (subprocesses only where a FIFO,
stdin or a signal needs one) and checks what the user sees: the documented exit
code, exactly one ``tooluse: error:`` line naming the file and key or the
option, no traceback, no Python or DART warning on stderr, and a bounded time.
"""

from __future__ import annotations

import logging
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass

import pytest

from tooluse.cli import main

#: Wall-clock seconds any refused input may take (a shared 2-core machine; most take < 1 s).
TIME_BOUND_S = 30.0


@dataclass
class Outcome:
    code: int
    stdout: str
    stderr: str
    seconds: float
    warnings: list[str]

    @property
    def error_lines(self) -> list[str]:
        return [line for line in self.stderr.splitlines() if line.startswith("tooluse: error:")]


@pytest.fixture
def cli(capfd: pytest.CaptureFixture[str], caplog: pytest.LogCaptureFixture) -> Callable[..., Outcome]:
    """``cli(*argv)``: run ``tooluse`` in-process; stdout/stderr captured at the fd level."""

    def run(*argv: object) -> Outcome:
        capfd.readouterr()
        caplog.clear()
        with warnings.catch_warnings(record=True) as caught, caplog.at_level(logging.WARNING):
            warnings.simplefilter("always")
            start = time.perf_counter()
            code = main([str(a) for a in argv])
            seconds = time.perf_counter() - start
        out, err = capfd.readouterr()
        logged = [r.getMessage() for r in caplog.records if r.levelno >= logging.WARNING]
        return Outcome(code, out, err, seconds, [str(w.message) for w in caught] + logged)

    return run


def assert_refused(outcome: Outcome, code: int, *needles: str) -> str:
    """The documented exit code, one error line holding every needle, nothing else on stderr."""
    assert outcome.code == code, outcome.stderr
    lines = outcome.error_lines
    assert len(lines) == 1, outcome.stderr
    # nothing else on stderr (no DART or Python warning, no usage dump), no traceback
    assert outcome.stderr.strip() == lines[0], f"more than the error line on stderr: {outcome.stderr!r}"
    assert "Traceback" not in outcome.stderr
    assert not outcome.warnings, outcome.warnings
    assert outcome.seconds < TIME_BOUND_S, f"took {outcome.seconds:.1f} s"
    for needle in needles:
        assert needle in lines[0], lines[0]
    assert len(lines[0]) <= 1100, f"error line of {len(lines[0])} characters"
    return lines[0]
