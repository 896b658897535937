"""Scene generators a batch spec can name in ``[generator]``: the registry.

A generator makes sample *i*'s scene from the case's scene, its own random
generator (derived from the batch seed and *i* only, so the sample is the same on
every machine) and the spec's ``[generator]`` parameters; it returns the scene and
the parameters it drew (flat ``name -> number | string | bool``, the row's
``params``; the summary bins them like any varied parameter)::

    def clutter(scene: Scene, rng: numpy.random.Generator, params: dict) -> tuple[Scene, dict]: ...

A generator may offer ``check_params(params) -> (key, problem) | None``; the spec
loader calls it, so a bad ``[generator]`` key is refused when the spec is read.
Generators live in modules of the package, so that Ray workers on every node find
them by import. ``clutter`` (:mod:`tooluse.batch.clutter`) is the one of
``tools/bench_scenes.py``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

__all__ = ["GENERATORS", "PARAM_CHECKS", "Generator"]

Generator = Callable[[Any, Any, dict[str, Any]], tuple[Any, dict[str, Any]]]

from tooluse.batch import clutter as _clutter  # noqa: E402

GENERATORS: dict[str, Generator] = {"clutter": _clutter.clutter}
PARAM_CHECKS: dict[str, Callable[[dict[str, Any]], tuple[str, str] | None]] = {"clutter": _clutter.check_params}
