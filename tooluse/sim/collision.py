"""Collision checks of the robot side against the world side, with allowed pairs.

The robot side is the arm's bodies plus whatever the hand holds; the world
side is the table, the blocks and every object not held. Contacts that a skill
expects are *allowed* pairs of body names, declared by the skill for the span
of one motion (see ``tooluse.skills``); every other contact is a collision.

Checks use FCL (5-10 us for primitives, ../shared/notes/dartpy.md section 7).
The solver itself does not see these shapes (bodies are not collidable for
it in kinematic mode), so checking never changes the motion.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import dartpy as dart

__all__ = ["Contact", "CollisionMonitor"]


@dataclass(frozen=True)
class Contact:
    body_a: str  # robot side
    body_b: str  # world side
    depth: float


def _contacts(result, robot_group) -> list[Contact]:  # type: ignore[no-untyped-def]
    """Contacts with the robot-side body first (FCL does not keep the groups' order)."""
    # Keep no ShapeFrame handle beyond this function: a ShapeFrame referenced at
    # interpreter exit segfaults dartpy 6.20 (checked).
    out = []
    for i in range(result.getNumContacts()):
        c = result.getContact(i)
        f1, f2 = c.collisionObject1.getShapeFrame(), c.collisionObject2.getShapeFrame()
        if not robot_group.hasShapeFrame(f1):
            f1, f2 = f2, f1
        a = f1.asShapeNode().getBodyNodePtr().getName()
        b = f2.asShapeNode().getBodyNodePtr().getName()
        out.append(Contact(a, b, float(c.penetrationDepth)))
        del c, f1, f2
    return out


class CollisionMonitor:
    """Robot-side vs world-side contacts; robot-side membership follows grasps."""

    def __init__(self, robot_bodies: Iterable, world_bodies: Iterable) -> None:  # type: ignore[type-arg]
        self._detector = dart.collision.FCLCollisionDetector()
        self._robot = self._detector.createCollisionGroup()
        self._world = self._detector.createCollisionGroup()
        for bn in robot_bodies:
            self._robot.addShapeFramesOf(bn)
        for bn in world_bodies:
            self._world.addShapeFramesOf(bn)
        self._option = dart.collision.CollisionOption()
        self._option.maxNumContacts = 16
        self.always_allowed: set[frozenset[str]] = set()

    def move_to_robot_side(self, bn) -> None:  # type: ignore[no-untyped-def]
        self._world.removeShapeFramesOf(bn)
        self._robot.addShapeFramesOf(bn)

    def move_to_world_side(self, bn) -> None:  # type: ignore[no-untyped-def]
        self._robot.removeShapeFramesOf(bn)
        self._world.addShapeFramesOf(bn)

    def add_world_body(self, bn) -> None:  # type: ignore[no-untyped-def]
        self._world.addShapeFramesOf(bn)

    def replace_world_body(self, old, new) -> None:  # type: ignore[no-untyped-def]
        self._world.removeShapeFramesOf(old)
        self._robot.removeShapeFramesOf(old)
        self._world.addShapeFramesOf(new)

    def check(self, allowed: Iterable[frozenset[str]] = ()) -> list[Contact]:
        """Contacts between the two sides that no allowed pair covers."""
        result = dart.collision.CollisionResult()
        if not self._robot.collide(self._world, self._option, result):
            return []
        ok = self.always_allowed.union(allowed)
        return [c for c in _contacts(result, self._robot) if frozenset((c.body_a, c.body_b)) not in ok]
