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
    """Robot-side vs world-side contacts; robot-side membership follows grasps.

    Pairs that touch all the time (an arm's base on the table) are not checked at
    all (:meth:`allow_always`): their world body gets a group of its own, checked
    against the robot side without those bodies. Reporting and then dropping
    their contacts every step cost more than the check itself.
    """

    def __init__(self, robot_bodies: Iterable, world_bodies: Iterable) -> None:  # type: ignore[type-arg]
        self._detector = dart.collision.FCLCollisionDetector()
        self._robot = self._detector.createCollisionGroup()
        self._world = self._detector.createCollisionGroup()
        self._robot_bodies: list = []  # type: ignore[type-arg]
        for bn in robot_bodies:
            self._robot.addShapeFramesOf(bn)
            self._robot_bodies.append(bn)
        for bn in world_bodies:
            self._world.addShapeFramesOf(bn)
        self._option = dart.collision.CollisionOption()
        self._option.maxNumContacts = 16
        # world body name -> (its own group, robot group without the excluded bodies, excluded names)
        self._separate: dict[str, tuple[object, object, set[str]]] = {}
        self.always_allowed: set[frozenset[str]] = set()

    def allow_always(self, bn_robot, bn_world) -> None:  # type: ignore[no-untyped-def]
        """Never check the robot body ``bn_robot`` against the world body ``bn_world``."""
        name = bn_world.getName()
        if name not in self._separate:
            alone = self._detector.createCollisionGroup()
            alone.addShapeFramesOf(bn_world)
            self._world.removeShapeFramesOf(bn_world)
            others = self._detector.createCollisionGroup()
            for bn in self._robot_bodies:
                others.addShapeFramesOf(bn)
            self._separate[name] = (alone, others, set())
        _, others, excluded = self._separate[name]
        others.removeShapeFramesOf(bn_robot)  # type: ignore[attr-defined]
        excluded.add(bn_robot.getName())
        self.always_allowed.add(frozenset((bn_robot.getName(), name)))

    def move_to_robot_side(self, bn) -> None:  # type: ignore[no-untyped-def]
        self._world.removeShapeFramesOf(bn)
        self._robot.addShapeFramesOf(bn)
        self._robot_bodies.append(bn)
        for _, others, excluded in self._separate.values():
            if bn.getName() not in excluded:
                others.addShapeFramesOf(bn)  # type: ignore[attr-defined]

    def move_to_world_side(self, bn) -> None:  # type: ignore[no-untyped-def]
        self._remove_robot(bn)
        self._world.addShapeFramesOf(bn)

    def _remove_robot(self, bn) -> None:  # type: ignore[no-untyped-def]
        self._robot.removeShapeFramesOf(bn)
        name = bn.getName()
        self._robot_bodies = [b for b in self._robot_bodies if b.getName() != name]
        for _, others, _excluded in self._separate.values():
            others.removeShapeFramesOf(bn)  # type: ignore[attr-defined]

    def add_world_body(self, bn) -> None:  # type: ignore[no-untyped-def]
        self._world.addShapeFramesOf(bn)

    def replace_world_body(self, old, new) -> None:  # type: ignore[no-untyped-def]
        self._world.removeShapeFramesOf(old)
        if any(b.getName() == old.getName() for b in self._robot_bodies):
            self._remove_robot(old)
        self._world.addShapeFramesOf(new)

    def check(self, allowed: Iterable[frozenset[str]] = ()) -> list[Contact]:
        """Contacts between the two sides that no allowed pair covers."""
        found: list[Contact] = []
        result = dart.collision.CollisionResult()
        if self._robot.collide(self._world, self._option, result):
            found = _contacts(result, self._robot)
        for alone, others, _ in self._separate.values():
            result = dart.collision.CollisionResult()
            if others.collide(alone, self._option, result):  # type: ignore[attr-defined]
                found += _contacts(result, others)
        if not found:
            return []
        ok = self.always_allowed.union(allowed)
        return [c for c in found if frozenset((c.body_a, c.body_b)) not in ok]
