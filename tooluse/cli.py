"""The ``tooluse`` command: plan | run | check | validate | render | view | batch.

The only place that configures logging and prints. Exit codes: 0 success,
1 execution failed, 2 bad input, 3 no plan exists, 4 a limit was reached.
A user error prints one line on stderr (``tooluse: error: ...``), never a traceback.
"""

from __future__ import annotations

import argparse
import logging
import sys
from typing import Any

from tooluse.cli_options import error_line
from tooluse.cli_parser import build_parser
from tooluse.cli_plan import cmd_check, cmd_plan, cmd_validate
from tooluse.cli_run import cmd_render, cmd_run, cmd_view, interrupted_exit_code
from tooluse.errors import InputError, ToolUseError
from tooluse.interrupts import install as install_interrupt_handlers

__all__ = ["main", "build_parser"]

log = logging.getLogger("tooluse")


def cmd_batch(args: argparse.Namespace) -> int:
    from tooluse.batch import command as batch_command

    return batch_command.run(args)


COMMANDS = {"plan": cmd_plan, "run": cmd_run, "check": cmd_check, "validate": cmd_validate,
            "render": cmd_render, "view": cmd_view, "batch": cmd_batch}


def main(argv: list[str] | None = None) -> int:
    """The ``tooluse`` command. SIGINT, SIGTERM and SIGHUP end it with a report (for ``run``)
    and exit code 128 + the signal, or the report's code if it was written before the signal."""
    disarm = install_interrupt_handlers()
    try:
        code = _main(argv)
        flush_stream(sys.stdout)  # a pipe may block: while a signal can still end the process
    except KeyboardInterrupt as exc:  # this handler cannot be interrupted: only the first signal raises
        code = interrupted_exit_code(exc)
    disarm()
    return code


def flush_stream(stream: Any) -> None:
    """Flush ``stream``; one closed early (a pipe) or already closed is no error."""
    try:
        stream.flush()
    except (BrokenPipeError, ValueError):  # closed early, or already closed
        pass


def _main(argv: list[str] | None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except InputError as exc:  # OneLineParser: one line, exit 2
        print(f"tooluse: error: {exc}", file=sys.stderr)
        return exc.exit_code
    logging.basicConfig(
        level=logging.WARNING - 10 * min(args.verbose, 2),
        format="%(levelname)s %(name)s: %(message)s",
    )
    try:
        return COMMANDS[args.command](args)
    except ToolUseError as exc:
        print(f"tooluse: error: {error_line(str(exc))}", file=sys.stderr)
        return exc.exit_code
    except BrokenPipeError:  # stdout closed early (e.g. piped into head)
        sys.stderr.close()
        return 141

