#!/usr/bin/env python3
"""Rewrite the generated tables of docs/outputs.md from ``tooluse.outputs`` (the one source).

    tools/update_docs.py          rewrite the tables in place
    tools/update_docs.py --check  exit 1 if the document differs from the code

Each table sits between ``<!-- BEGIN NAME -->`` and ``<!-- END NAME -->`` lines.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

from tooluse.output_docs import markdown_table, trajectory_markdown

DOC = Path(__file__).resolve().parents[1] / "docs" / "outputs.md"
TABLES = {"report.json": markdown_table, "trajectory.npz": trajectory_markdown}


def generated(text: str) -> str:
    """``text`` with every marked table replaced by the code's."""
    for name, make in TABLES.items():
        pattern = re.compile(rf"(<!-- BEGIN {re.escape(name)} -->\n).*?(<!-- END {re.escape(name)} -->)", re.S)
        if not pattern.search(text):
            raise SystemExit(f"{DOC}: no <!-- BEGIN {name} --> ... <!-- END {name} --> section")
        text = pattern.sub(lambda m: m.group(1) + make() + m.group(2), text)
    return text


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="only check; exit 1 when out of date")
    args = parser.parse_args(argv)
    text = DOC.read_text(encoding="utf-8")
    new = generated(text)
    if args.check:
        if new != text:
            print(f"{DOC} is out of date: run tools/update_docs.py", file=sys.stderr)
            return 1
        return 0
    DOC.write_text(new, encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
