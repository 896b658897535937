"""Physics mode: an object standing in a place (a tray, a rack) is held there until grasped.

The tray and the rack keep slender objects upright; DART would need a fine
contact model to do that, so an object released in a place region is welded to
the world (a one-body WeldJointConstraint) and freed when the hand takes it or
it is seated in a hole.
"""

from __future__ import annotations

from collections.abc import Callable

import dartpy as dart
import numpy as np

from tooluse.scene import Scene

__all__ = ["PlaceHolds"]


class PlaceHolds:
    """The place welds of one physics world."""

    def __init__(self, scene: Scene, T_world: Callable[[str], np.ndarray], bodies: dict, solver, keep: list) -> None:  # type: ignore[no-untyped-def,type-arg]
        self._scene, self._T_world, self._bodies = scene, T_world, bodies
        self._solver, self._keep = solver, keep
        self._welds: dict[str, object] = {}

    def in_place(self, name: str) -> bool:
        """Whether ``name``'s origin lies in a place region."""
        p = self._T_world(name)[:3, 3]
        for place in self._scene.places:
            half = 0.5 * np.asarray(place.size)
            if np.all(np.abs(p - np.asarray(place.center)) <= half):
                return True
        return False

    def hold(self, name: str) -> None:
        """Weld ``name`` to the world if it stands in a place region (and is not held there yet)."""
        if name in self._welds or not self.in_place(name):
            return
        weld = dart.constraint.WeldJointConstraint(self._bodies[name])
        self._solver.addConstraint(weld)
        self._keep.append(weld)
        self._welds[name] = weld

    def free(self, name: str) -> None:
        """Remove ``name``'s place weld, if it has one."""
        weld = self._welds.pop(name, None)
        if weld is not None:
            self._solver.removeConstraint(weld)

    def holds(self, name: str) -> bool:
        return name in self._welds
