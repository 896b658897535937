"""Scene generators a batch spec can name in ``[generator]``: the registry.

A generator makes sample *i*'s scene from the case's scene, its own random
generator (derived from the batch seed and *i* only, so the sample is the same on
every machine) and the spec's ``[generator]`` parameters; it returns the scene and
the parameters it drew (flat ``name -> number | string | bool``, the row's
``params``; the summary bins them like any varied parameter)::

    def clutter(scene: Scene, rng: numpy.random.Generator, params: dict) -> tuple[Scene, dict]: ...

The clutter generator of ``tools/bench_scenes.py`` registers itself here when it
lands (``GENERATORS["clutter"] = clutter``, in a module of the package, so that
Ray workers on every node find it by import). Until then the registry is empty and
a spec naming a generator is refused with the valid choices.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

__all__ = ["GENERATORS", "Generator"]

Generator = Callable[[Any, Any, dict[str, Any]], tuple[Any, dict[str, Any]]]

GENERATORS: dict[str, Generator] = {}
