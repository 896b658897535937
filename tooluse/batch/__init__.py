"""Batch evaluation: many samples of a spec (scenes x faults x seeds) as Ray tasks.

``spec`` (the TOML spec), ``sampling`` (sample *i* from the seed and *i* alone),
``task`` (one sample -> one row), ``ray_pool`` (the only module that imports Ray,
lazily), ``store`` (the results folder, driver-owned), ``summary`` and ``plot``,
``runner`` (spec -> stored rows -> summary), ``command`` (``tooluse batch``).

Importing this package imports nothing heavy; the names below load on first use.
"""

from __future__ import annotations

import importlib
from typing import Any

__all__ = ["BatchSpec", "load_spec", "Sample", "draw_sample", "draw_samples", "build_scene", "run_sample",
           "BatchOptions", "BatchResult", "run_batch", "summarize", "wilson_interval", "GENERATORS"]

_WHERE = {
    "BatchSpec": "spec", "load_spec": "spec",
    "Sample": "sampling", "draw_sample": "sampling", "draw_samples": "sampling", "build_scene": "sampling",
    "run_sample": "task",
    "BatchOptions": "runner", "BatchResult": "runner", "run_batch": "runner",
    "summarize": "summary", "wilson_interval": "summary",
    "GENERATORS": "generators",
}


def __getattr__(name: str) -> Any:
    if name not in _WHERE:
        raise AttributeError(f"module 'tooluse.batch' has no attribute '{name}'")
    return getattr(importlib.import_module(f"tooluse.batch.{_WHERE[name]}"), name)
