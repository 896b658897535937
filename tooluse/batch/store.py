"""The results folder, owned by the driver alone.

``DIR/batch.json``     what the batch is: spec file and its sha256, seed, runs, machine
``DIR/results.jsonl``  one JSON row per finished sample, appended, flushed and fsynced
                       as it arrives (an interrupted driver loses no finished sample)
``DIR/reports/N.json`` the full report.json of sample N (``--keep-reports``)
``DIR/results.parquet`` the same rows as a table (pyarrow), written at the end
``DIR/summary.json``   see :mod:`tooluse.batch.summary`; ``DIR/summary.png`` its plot

``--resume`` reads the rows already there (a last line cut off by an interrupt is
dropped) and refuses a folder written by another spec or seed.
"""

from __future__ import annotations

import json
import logging
import os
from pathlib import Path
from typing import IO, Any

from tooluse.errors import InputError
from tooluse.files import write_atomically
from tooluse.execution.report import _clean

__all__ = ["ResultsStore", "RESULTS", "MANIFEST"]

log = logging.getLogger(__name__)

RESULTS, MANIFEST = "results.jsonl", "batch.json"
_IDENTITY = ("spec_sha256", "seed")  # a folder may only be resumed by the same spec and seed


def _write_json(path: Path, data: Any) -> None:
    text = (json.dumps(_clean(data), indent=2, allow_nan=False) + "\n").encode("utf-8")

    def write(f: IO[bytes]) -> None:
        f.write(text)

    write_atomically(path, write)


class ResultsStore:
    """Append-only rows in ``DIR/results.jsonl`` plus the folder's other files."""

    def __init__(self, out: str | Path) -> None:
        self.out = Path(out)
        self.path = self.out / RESULTS
        self._file: IO[str] | None = None

    def open(self, manifest: dict[str, Any], resume: bool) -> dict[int, dict[str, Any]]:
        """Start or resume; return the rows already finished, by index."""
        if self.out.exists() and not self.out.is_dir():
            raise InputError(f"--out {self.out}: exists and is not a folder")
        old = self.out / MANIFEST
        if not resume and self.path.exists() and self.path.stat().st_size > 0:
            raise InputError(f"--out {self.out}: holds a batch already; pass --resume to finish it, "
                             "or choose another folder")
        rows: dict[int, dict[str, Any]] = {}
        if resume and old.exists():
            try:
                previous = json.loads(old.read_text(encoding="utf-8"))
            except (OSError, ValueError) as exc:
                raise InputError(f"{old}: cannot read the batch manifest: {exc}") from None
            for key in _IDENTITY:
                if previous.get(key) != manifest.get(key):
                    raise InputError(f"--resume {self.out}: written with {key} {previous.get(key)!r}, "
                                     f"not {manifest.get(key)!r}; resume with the same spec and seed")
            rows = self._read_and_repair()
        try:
            self.out.mkdir(parents=True, exist_ok=True)
            _write_json(old, manifest)
            self._file = open(self.path, "a", encoding="utf-8")
        except OSError as exc:
            raise InputError(f"--out {self.out}: cannot write there: {exc.strerror or exc}") from None
        return rows

    def _read_and_repair(self) -> dict[int, dict[str, Any]]:
        """The rows on file; a torn last line (the driver died while writing) is cut off."""
        if not self.path.exists():
            return {}
        rows: dict[int, dict[str, Any]] = {}
        good_bytes = 0
        with open(self.path, "rb") as f:
            for line in f:
                try:
                    row = json.loads(line)
                    if not line.endswith(b"\n"):
                        raise ValueError("no newline")
                except ValueError:
                    log.warning("%s: dropping a torn last row at byte %d", self.path, good_bytes)
                    break
                rows.setdefault(int(row["index"]), row)
                good_bytes += len(line)
        if good_bytes < self.path.stat().st_size:
            with open(self.path, "r+b") as f:
                f.truncate(good_bytes)
        return rows

    def append(self, row: dict[str, Any]) -> None:
        assert self._file is not None, "open() first"
        self._file.write(json.dumps(_clean(row), allow_nan=False) + "\n")
        self._file.flush()
        os.fsync(self._file.fileno())

    def write_report(self, index: int, report: dict[str, Any]) -> None:
        folder = self.out / "reports"
        folder.mkdir(exist_ok=True)
        _write_json(folder / f"{index}.json", report)

    def close(self) -> None:
        if self._file is not None:
            self._file.close()
            self._file = None

    def rows(self) -> list[dict[str, Any]]:
        """Every row on file, by index (the first row of an index wins)."""
        return [r for _, r in sorted(self._read_and_repair().items())]

    def write_summary(self, summary: dict[str, Any]) -> None:
        _write_json(self.out / "summary.json", summary)

    def write_parquet(self, rows: list[dict[str, Any]]) -> Path:
        """``results.parquet``: nested fields (params, fault) become struct columns."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        path = self.out / "results.parquet"
        table = pa.Table.from_pylist([_clean(r) for r in rows])
        write_atomically(path, lambda f: pq.write_table(table, f))
        return path
