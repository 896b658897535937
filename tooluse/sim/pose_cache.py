"""Kinematic mode's cache of object poses and screw depths, with one :meth:`PoseCache.invalidate`.

In kinematic mode nothing moves unless the simulator moves it (a step's screw
turn, a tool following its screw, grasp, release, seating, couplings, an edit),
so an object's pose is read from DART once after each such change and kept.
The held object's pose is the grasp's (:class:`tooluse.sim.grasp.Grasp`), set
by each step. Physics mode caches nothing (contacts move objects every step).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

__all__ = ["PoseCache"]


class PoseCache:
    """Object poses and seated-screw depths as last read, until something moves them."""

    def __init__(self, read_pose: Callable[[str], np.ndarray], on_invalidate: Callable[[], None],
                 enabled: bool = True) -> None:
        self.enabled = bool(enabled)  # False (physics): every pose is read, nothing kept
        self._read = read_pose
        self._on_invalidate = on_invalidate  # what else must forget (the certified clearance)
        self._poses: dict[str, np.ndarray] = {}
        self._depths: tuple[list[str], tuple[float, ...]] | None = None

    def invalidate(self) -> None:
        """Something moved (which, the caller does not say): read every pose again."""
        self._poses.clear()
        self._depths = None
        self._on_invalidate()

    def moved(self, name: str) -> None:
        """``name`` alone moved (the certified clearance is told by the mover)."""
        self._poses.pop(name, None)

    def turned(self, screw: str) -> None:
        """A seated screw turned: its pose and the depths are read again."""
        self._poses.pop(screw, None)
        self._depths = None

    def pose(self, name: str) -> np.ndarray:
        """``T_world`` of ``name`` (read-only when kept), read once per change."""
        if not self.enabled:
            return self._read(name)
        T = self._poses.get(name)
        if T is None:
            T = self._poses[name] = self._read(name)
            T.flags.writeable = False
        return T

    def depths(self, names: list[str], depth: Callable[[str], float | None],
               seated: dict[str, str]) -> tuple[float, ...]:
        """``depth`` of each named screw, NaN for one not seated, kept for the same
        ``names`` list until a screw turns or is seated."""
        cached = self._depths
        if cached is not None and cached[0] is names:
            return cached[1]
        out = tuple([depth(n) if n in seated else math.nan for n in names])  # type: ignore[misc]
        if self.enabled:
            self._depths = (names, out)
        return out
