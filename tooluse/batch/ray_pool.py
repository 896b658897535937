"""Samples as Ray tasks: one remote task per sample, collected as they finish.

``ray`` is imported here and only inside functions, so that nothing but a batch
pays for it. Without an address a local Ray is started with ``workers`` CPUs
(quietly: no dashboard, worker output stays in Ray's session logs) and shut down
at the end, also on Ctrl-C; with ``address`` (``auto``, ``HOST:PORT`` or
``ray://HOST:PORT``) a running cluster is used and left running; when the driver
stops, Ray ends the tasks it still had there. A task whose
worker dies is resubmitted by Ray up to ``max_retries`` times; a sample whose
worker died every time becomes a row with the Ray error's type.
"""

from __future__ import annotations

import logging
import os
import signal
import socket
import sys
import tempfile
import threading
from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from types import FrameType
from typing import Any

from tooluse.batch.sampling import Sample
from tooluse.batch.task import lost_row
from tooluse.errors import InputError, Interrupted
from tooluse.interrupts import SIGNALS

__all__ = ["run_on_ray", "check_address", "TaskFn", "ResultFn"]

log = logging.getLogger(__name__)

TaskFn = Callable[[Sample, bool], tuple[dict[str, Any], dict[str, Any] | None]]
ResultFn = Callable[[dict[str, Any], dict[str, Any] | None], None]
TICK_S = 0.5  # the progress callback is called at least this often


def _one_line(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0] if text else ''}"


def _ray() -> Any:
    """The ray module, or one line saying how to get it."""
    try:
        import ray
    except ImportError:
        raise InputError("tooluse batch runs on Ray, which is not installed: pip install 'tooluse[batch]' "
                         "(or run without Ray: --serial)") from None
    return ray


def check_address(address: str | None, timeout_s: float = 5.0) -> None:
    """Refuse a malformed or silent ``--address`` at once (Ray itself retries for minutes, loudly)."""
    _ray()
    if not address or address == "auto":
        return
    hostport = address.removeprefix("ray://")
    host, sep, port = hostport.rpartition(":")
    if not sep or not host or not port.isdigit():
        raise InputError(f"--address {address}: expected auto, HOST:PORT or ray://HOST:PORT")
    try:
        socket.create_connection((host, int(port)), timeout=timeout_s).close()
    except OSError as exc:
        raise InputError(f"--address {address}: no Ray cluster answers there ({exc.strerror or exc}); "
                         "start one with `ray start --head`, or leave --address out for a local Ray") from None


@contextmanager
def stderr_to_log() -> Iterator[None]:
    """Ray's core prints its own log lines on file descriptor 2 while it starts (e.g. the
    first run on a machine: "Generated new authentication token"): they go to our log at
    debug level instead. A file, not a pipe: processes Ray starts meanwhile inherit it."""
    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (OSError, ValueError):  # no real stderr (embedded): nothing to keep clean
        yield
        return
    with tempfile.TemporaryFile() as captured:
        os.dup2(captured.fileno(), 2)
        try:
            yield
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            captured.seek(0)
            for line in captured.read().decode(errors="replace").splitlines():
                if line.strip():
                    log.debug("ray: %s", line)


def _connect(workers: int | None, address: str | None) -> bool:
    """Start or join Ray; True when this call started it (and must shut it down)."""
    ray = _ray()

    if ray.is_initialized():
        return False
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    quiet: dict[str, Any] = {"log_to_driver": False, "logging_level": logging.ERROR}
    main_thread = threading.current_thread() is threading.main_thread()
    # Ray's core worker installs its own SIGTERM handler (a stack dump, then exit) in the driver;
    # the caller's handlers stay in force, so SIGTERM is still an interrupt that keeps the rows
    handlers = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)} if main_thread else {}
    try:
        with stderr_to_log():
            if address:
                ray.init(address=address, **quiet)
            else:
                ray.init(num_cpus=workers or os.cpu_count() or 1, include_dashboard=False, **quiet)
    except Exception as exc:  # ConnectionError, ValueError, RuntimeError, grpc errors: one line, exit 2
        where = f"--address {address}" if address else "local Ray"
        raise InputError(f"{where}: cannot start or join a Ray cluster: {_one_line(exc)}") from None
    finally:
        for sig, handler in handlers.items():
            if handler is not None:
                signal.signal(sig, handler)
    return True


@contextmanager
def _signal_kept() -> Iterator[None]:
    """Ray's wait turns the exception a signal handler raises into a bare KeyboardInterrupt: keep
    which signal it was, so that SIGTERM still ends the command with 143, not 130."""
    arrived: list[int] = []
    saved: dict[int, Any] = {}

    def recording(handler: Callable[[int, FrameType | None], Any]) -> Callable[[int, FrameType | None], Any]:
        def record(signum: int, frame: FrameType | None) -> Any:
            arrived.append(signum)
            return handler(signum, frame)
        return record

    if threading.current_thread() is threading.main_thread():
        saved = {s: signal.getsignal(s) for s in SIGNALS}
        for sig, handler in saved.items():
            if callable(handler):
                signal.signal(sig, recording(handler))
    try:
        yield
    except KeyboardInterrupt as exc:
        if isinstance(exc, Interrupted) or not arrived:
            raise
        raise Interrupted(arrived[0]) from None
    finally:
        for sig, handler in saved.items():
            signal.signal(sig, handler)


def run_on_ray(
    samples: Iterable[Sample],
    task: TaskFn,
    on_result: ResultFn,
    on_tick: Callable[[int], None],
    *,
    workers: int | None = None,
    address: str | None = None,
    keep_reports: bool = False,
    max_retries: int = 3,
) -> None:
    """Run every sample as a task; ``on_result(row, report)`` in the driver as each one finishes.

    At most twice the cluster's CPUs are in flight, so a campaign of millions of
    samples does not hold millions of object references. ``on_tick(running)``
    reports progress while waiting.
    """
    ray = _ray()
    from ray.exceptions import RayError

    started = _connect(workers, address)
    pending: dict[Any, Sample] = {}
    try:
        remote = ray.remote(num_cpus=1, max_retries=max_retries, retry_exceptions=False)(task)
        capacity = max(1, int(ray.cluster_resources().get("CPU", 1)))
        queue = iter(samples)

        def submit() -> None:
            while len(pending) < 2 * capacity:
                sample = next(queue, None)
                if sample is None:
                    return
                pending[remote.remote(sample, keep_reports)] = sample

        with _signal_kept():
            submit()
            while pending:
                ready, _ = ray.wait(list(pending), num_returns=1, timeout=TICK_S)
                for ref in ready:
                    sample = pending.pop(ref)
                    try:
                        row, report = ray.get(ref)
                    except RayError as exc:  # the worker died on every attempt, or the node went away
                        log.error("sample %d lost after %d retries: %s", sample.index, max_retries, _one_line(exc))
                        row, report = lost_row(sample, type(exc).__name__, _one_line(exc)), None
                    on_result(row, report)
                submit()
                on_tick(min(len(pending), capacity))
    finally:
        # On Ctrl-C the tasks in flight are not cancelled one by one (ray.cancel racing a finishing
        # task aborts the driver in Ray 2.61): leaving the job ends them, as Ray ends a gone job's
        # workers, and shutdown stops a local Ray altogether.
        if started:
            ray.shutdown()
