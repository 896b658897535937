"""Command-line argument checking for :mod:`tooluse.cli`: one line per error, never a usage dump.

:class:`OneLineParser` turns every argparse error into an
:class:`~tooluse.errors.InputError` (exit 2) whose message names the option,
quotes the bad value (cut to a short length) and, where argparse knows them,
the valid choices. The ``type=`` functions check values where they are parsed,
so ``--seed -1`` or ``--time-limit nan`` never reach the run.
"""

from __future__ import annotations

import argparse
import math
import re
from typing import NoReturn

from tooluse.errors import InputError

__all__ = ["OneLineParser", "UsageError", "cut", "error_line", "positive_float", "nonnegative_int", "seed"]

MAX_ECHO = 60  # characters of a bad value an error line quotes
MAX_LINE = 1000  # characters of a whole error line
MAX_SEED = 2**63 - 1
MAX_COUNT = 10_000


class UsageError(InputError):
    """A command line argparse cannot read (an unknown option, a bad value, ...)."""


def cut(text: str, limit: int = MAX_ECHO) -> str:
    """``text`` cut to ``limit`` characters (an error line quotes, never dumps)."""
    return text if len(text) <= limit else text[: limit - 3] + "..."


#: A quoted token (a value, a path) longer than this is cut: paths stay whole, pasted data does not.
MAX_QUOTED = 256
_QUOTED = re.compile(r"'([^'\s]{%d})[^'\s]+'" % (MAX_QUOTED - 3))  # a long quoted token


def error_line(message: str) -> str:
    """An error message as the one line the CLI prints: quoted tokens cut to
    :data:`MAX_QUOTED` characters, line breaks folded, the whole at most :data:`MAX_LINE`."""
    text = _QUOTED.sub(r"'\1...'", " ".join(message.split()))
    return cut(text, MAX_LINE)


class OneLineParser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one-line :class:`UsageError` s (exit 2)."""

    def error(self, message: str) -> NoReturn:
        message = re.sub(r"^argument ([^:]+): ", r"\1: ", message)
        command = self.prog.split(" ", 1)[1] if " " in self.prog else ""
        raise UsageError(error_line(f"{command}: {message}" if command else message))


def positive_float(text: str) -> float:
    """A finite number > 0 (a time in seconds, a memory size in MiB, ...)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive number, got '{cut(text)}'") from None
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"expected a positive finite number, got '{cut(text)}'")
    return value


def _integer(text: str, low: int, high: int, what: str) -> int:
    if not re.fullmatch(r"[+-]?[0-9]{1,30}", text.strip()) or not low <= int(text) <= high:
        raise argparse.ArgumentTypeError(f"expected {what} from {low} to {high}, got '{cut(text)}'")
    return int(text)


def nonnegative_int(text: str) -> int:
    """A count >= 0 (``--max-replans``)."""
    return _integer(text, 0, MAX_COUNT, "an integer")


def seed(text: str) -> int:
    """A random seed: an integer >= 0 (what numpy's generators take)."""
    return _integer(text, 0, MAX_SEED, "an integer seed")
