"""``tooluse batch``: the command line of the batch layer (argparse only at import).

This module is CLI code: it prints (progress on stderr, the summary table on
stdout); everything it calls logs.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
from typing import Any

__all__ = ["add_parser", "run", "progress_bar"]


def add_parser(sub: Any) -> None:
    p = sub.add_parser("batch", help="run many samples of a spec (scenes x faults x seeds) on Ray, resumably")
    p.add_argument("spec", metavar="SPEC.toml", help="batch spec: a base scene and what varies (docs/batch.md)")
    p.add_argument("--out", metavar="DIR", help="results folder (results.jsonl, summary.json, summary.png)")
    p.add_argument("--runs", type=int, metavar="N", help="samples 0..N-1 (default: the spec's runs)")
    p.add_argument("--seed", type=int, default=0, metavar="S", help="batch seed (default 0)")
    p.add_argument("--workers", type=int, metavar="K", help="CPUs of the local Ray (default: all)")
    p.add_argument("--address", metavar="ADDR", help="a running Ray cluster: auto, HOST:PORT or ray://HOST:PORT")
    p.add_argument("--serial", action="store_true", help="no Ray: run the samples one after the other here")
    p.add_argument("--resume", action="store_true", help="skip the samples already in DIR")
    p.add_argument("--keep-reports", action="store_true", help="also keep each run's report.json in DIR/reports/")
    p.add_argument("--max-retries", type=int, default=3, metavar="K", help="retries of a task whose worker died (default 3)")
    p.add_argument("--only", type=int, metavar="I", help="run sample I alone, here (its outputs in --out if given)")
    p.add_argument("--json", action="store_true", help="print the summary (or, with --only, the row) as JSON")


def progress_bar(stream: Any) -> Any:
    """One progress line: redrawn in place on a terminal, every tenth of the batch otherwise."""
    tty = stream.isatty()
    shown = [-1]

    def show(p: Any) -> None:
        eta = "-" if p.eta_s is None else f"{int(p.eta_s) // 60}m{int(p.eta_s) % 60:02d}s"
        line = f"batch: {p.done}/{p.total} done, {p.failed} failed, {p.running} running, ETA {eta}"
        if tty:
            print(f"\r{line}   ", end="" if p.done < p.total else "\n", file=stream, flush=True)
        elif p.done * 10 // p.total > shown[0]:
            shown[0] = p.done * 10 // p.total
            print(line, file=stream, flush=True)

    return show


def _only(args: argparse.Namespace, spec: Any) -> int:
    from tooluse.batch.sampling import draw_sample
    from tooluse.batch.task import run_sample
    from tooluse.errors import InputError

    if args.seed < 0:
        raise InputError(f"--seed: expected an integer >= 0, got {args.seed}")
    if args.only < 0:
        raise InputError(f"--only: expected a sample index >= 0, got {args.only}")
    row, _ = run_sample(draw_sample(spec, args.seed, args.only), out_dir=args.out)
    if args.json:
        print(json.dumps(row, indent=2))
    else:
        outcome = "succeeded" if row["success"] else f"failed: {row['error_type']}: {row['cause']}"
        print(f"sample {row['index']} (seed {args.seed}) {outcome}")
        print("params: " + json.dumps(row["params"]))
        if args.out:
            print(f"report: {args.out}/report.json")
    return 0 if row["success"] else 1


def run(args: argparse.Namespace) -> int:
    from tooluse.batch.runner import BatchOptions, run_batch
    from tooluse.batch.spec import load_spec
    from tooluse.batch.summary import format_summary
    from tooluse.errors import InputError

    spec = load_spec(args.spec)
    if args.only is not None:
        return _only(args, spec)
    if not args.out:
        raise InputError("batch: --out DIR is required (the folder of results.jsonl and summary.json)")
    if args.serial and (args.workers is not None or args.address):
        raise InputError("--serial runs without Ray: drop --workers and --address")
    if args.workers is not None and args.address:
        raise InputError("--workers sizes a local Ray; a cluster given by --address has its own CPUs")
    if args.max_retries < 0:
        raise InputError(f"--max-retries: expected a number >= 0, got {args.max_retries}")
    execution_log = logging.getLogger("tooluse.execution")
    level = execution_log.level
    if not getattr(args, "verbose", 0):
        # each sample's faults and replans are in its row; on Ray they stay in the workers' logs,
        # and --serial keeps the terminal as quiet (-v shows them)
        execution_log.setLevel(logging.ERROR)
    options = BatchOptions(workers=args.workers, address=args.address, serial=args.serial, resume=args.resume,
                           keep_reports=args.keep_reports, max_retries=args.max_retries)
    try:
        result = run_batch(spec, args.seed, args.out, args.runs, options, progress=progress_bar(sys.stderr))
    except KeyboardInterrupt:
        print(f"\ntooluse: finished samples are kept in {args.out}/results.jsonl; "
              "rerun with --resume to finish the batch", file=sys.stderr)
        raise
    finally:
        execution_log.setLevel(level)  # (main() may be called again in one process)
    if args.json:
        print(json.dumps(result.summary, indent=2))
    else:
        print(f"{spec.file.name}: {len(result.rows)} samples, seed {args.seed} ({result.ran} run now, "
              f"{result.skipped} already done) in {result.wall_time_s:.1f} s")
        print("\n".join(format_summary(result.summary)))
        print(f"results: {result.out / 'results.jsonl'}  summary: {result.out / 'summary.json'}, "
              f"{result.out / 'summary.png'}")
    if result.lost:
        print(f"tooluse: error: {result.lost} sample(s) lost: their worker died on every attempt", file=sys.stderr)
        return 1
    return 0
