"""Collision checks of the robot side against the world side, with allowed pairs.

The robot side is the arm's bodies plus whatever the hand holds; the world
side is the table, the blocks and every object not held. Contacts that a skill
expects are *allowed* pairs of body names, declared by the skill for the span
of one motion (see ``tooluse.skills``); every other contact is a collision.

Checks use FCL (microseconds for primitive shapes),
one ``collide`` call per check in the common case. Two ways to leave out the
allowed pairs, the same answers:

- ``filtered=True`` (kinematic mode): the pairs are blacklisted in a DART
  ``BodyNodeCollisionFilter``, so FCL skips them before the narrow phase: one
  call, and an allowed contact (a hand on the object it grasps) costs nothing.
  The filter ignores bodies that are not collidable, so the monitor makes every
  body it checks collidable; that is harmless only where no constraint solver
  sees the shapes (kinematic mode empties the solver's collision group).
- ``filtered=False`` (physics mode, where collidability is the solver's): FCL
  reports every contact and the allowed ones are dropped afterwards; a pair
  that touches all the time (an arm's base on the table, :meth:`allow_always`)
  gets a group of its own, checked without those bodies.

After a control step, :meth:`CollisionMonitor.check_step` gives the same answer
as a check, but skips the check where a certified clearance rules a contact
out (tooluse.sim.clearance: most steps of a task).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import dartpy as dart

from tooluse.sim.clearance import Clearance

__all__ = ["Contact", "CollisionMonitor", "contacts_in", "HAND", "expand_hand"]

HAND = "<hand>"  # in allowed contact pairs: any body rigidly attached to the arm's tip

#: The most contacts one check reports (the deepest is the one a CollisionError names).
MAX_CONTACTS = 16


def expand_hand(pairs: Any, hand_bodies: Any) -> frozenset[frozenset[str]]:
    """Allowed pairs with HAND expanded into ``hand_bodies`` (a frozenset: the checks
    recognise the same object again without comparing it)."""
    return frozenset(frozenset((x, y)) for a, b in pairs
                     for x in (hand_bodies if a == HAND else (a,)) for y in (hand_bodies if b == HAND else (b,)))


@dataclass(frozen=True)
class Contact:
    body_a: str  # robot side
    body_b: str  # world side
    depth: float


def contacts_in(result: Any, robot_group: Any) -> list[Contact]:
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

    def __init__(self, robot_bodies: Iterable[Any], world_bodies: Iterable[Any], filtered: bool = False) -> None:
        self._detector = dart.collision.FCLCollisionDetector()
        self._robot = self._detector.createCollisionGroup()
        self._world = self._detector.createCollisionGroup()
        self.filtered = bool(filtered)
        self._robot_bodies: list[Any] = []
        self._world_bodies: list[Any] = []
        self.clearance: Clearance | None = None  # see enable_clearance
        for bn in robot_bodies:
            self._add(self._robot, self._robot_bodies, bn)
        for bn in world_bodies:
            self._add(self._world, self._world_bodies, bn)
        self._option = dart.collision.CollisionOption()
        self._result = dart.collision.CollisionResult()
        self._option.maxNumContacts = MAX_CONTACTS
        # filtered: the blacklist holds always_allowed plus the pairs of _allowed
        self._filter = dart.collision.BodyNodeCollisionFilter() if self.filtered else None
        if self._filter is not None:
            self._option.collisionFilter = self._filter
        self._option_any = dart.collision.CollisionOption()  # (whether there is one contact)
        self._option_any.maxNumContacts = 1
        self._option_any.collisionFilter = self._filter
        self._allowed: frozenset[frozenset[str]] | None = None  # None: rebuild the blacklist
        # unfiltered: world body name -> (its own group, robot group without the excluded bodies, excluded names)
        self._separate: dict[str, tuple[Any, Any, set[str]]] = {}
        self.always_allowed: set[frozenset[str]] = set()

    @property
    def detector(self) -> Any:
        """The FCL collision detector of both groups."""
        return self._detector

    @property
    def robot_group(self) -> Any:
        return self._robot

    @property
    def world_group(self) -> Any:
        return self._world

    @property
    def robot_bodies(self) -> tuple[Any, ...]:
        """The BodyNodes on the robot side (the arm's, and carriers or held objects)."""
        return tuple(self._robot_bodies)

    @property
    def world_bodies(self) -> tuple[Any, ...]:
        """The BodyNodes on the world side."""
        return tuple(self._world_bodies)

    def enable_clearance(self, arm: Any, margin: float | None = None) -> Clearance:
        """Skip the checks of :meth:`check_step` that a certified clearance rules out
        (tooluse.sim.clearance; filtered monitors only). ``arm``: the DartArm whose
        robot side this is."""
        if not self.filtered:
            raise ValueError("certified clearance needs a filtered (kinematic) monitor")
        kwargs = {} if margin is None else {"margin": margin}
        self.clearance = Clearance(self._detector, arm, **kwargs)
        self.clearance.add_bodies(self._robot_bodies)
        return self.clearance

    # ------------------------------------------------------------ membership
    def _add(self, group: Any, bodies: list[Any], bn: Any) -> None:
        if self.filtered:
            bn.setCollidable(True)  # the filter ignores non-collidable bodies
        group.addShapeFramesOf(bn)
        bodies.append(bn)
        self._allowed = None
        if self.clearance is not None:
            if group is self._robot:
                self.clearance.add_body(bn)
            else:
                self.clearance.invalidate()

    @staticmethod
    def _without(bodies: list[Any], name: str) -> list[Any]:
        return [b for b in bodies if b.getName() != name]

    def allow_always(self, bn_robot: Any, bn_world: Any) -> None:
        """Never check the robot body ``bn_robot`` against the world body ``bn_world``."""
        name = bn_world.getName()
        self.always_allowed.add(frozenset((bn_robot.getName(), name)))
        self._allowed = None
        self.invalidate_clearance()
        if self.filtered:
            return
        if name not in self._separate:
            alone = self._detector.createCollisionGroup()
            alone.addShapeFramesOf(bn_world)
            self._world.removeShapeFramesOf(bn_world)
            others = self._detector.createCollisionGroup()
            for bn in self._robot_bodies:
                others.addShapeFramesOf(bn)
            self._separate[name] = (alone, others, set())
        _, others, excluded = self._separate[name]
        others.removeShapeFramesOf(bn_robot)
        excluded.add(bn_robot.getName())

    def move_to_robot_side(self, bn: Any, carrier: Any = None) -> None:
        """A grasped ``bn`` leaves the world side; it joins the robot side, or ``carrier``
        (a body of the same name that carries its shapes, tooluse.sim.carrier) does."""
        self._world.removeShapeFramesOf(bn)
        self.invalidate_clearance()
        self._world_bodies = self._without(self._world_bodies, bn.getName())
        joining = bn if carrier is None else carrier
        self._add(self._robot, self._robot_bodies, joining)
        for _, others, excluded in self._separate.values():
            if joining.getName() not in excluded:
                others.addShapeFramesOf(joining)

    def move_to_world_side(self, bn: Any, carrier: Any = None) -> None:
        """The reverse of :meth:`move_to_robot_side` with the same arguments."""
        self._remove_robot(bn if carrier is None else carrier)
        self._add(self._world, self._world_bodies, bn)

    def _remove_robot(self, bn: Any) -> None:
        self._robot.removeShapeFramesOf(bn)
        if self.clearance is not None:
            self.clearance.remove_body(bn)
        self._robot_bodies = self._without(self._robot_bodies, bn.getName())
        self._allowed = None
        for _, others, _excluded in self._separate.values():
            others.removeShapeFramesOf(bn)

    def add_world_body(self, bn: Any) -> None:
        self._add(self._world, self._world_bodies, bn)

    def replace_world_body(self, old: Any, new: Any) -> None:
        self._world.removeShapeFramesOf(old)
        self.invalidate_clearance()
        self._world_bodies = [b for b in self._world_bodies if b is not old]
        if any(b.getName() == old.getName() for b in self._robot_bodies):
            self._remove_robot(old)
        self._add(self._world, self._world_bodies, new)

    # ------------------------------------------------------------ checking
    def _blacklist(self, allowed: frozenset[frozenset[str]]) -> None:
        """Filtered: blacklist every robot/world body pair whose names are allowed."""
        f = self._filter
        f.removeAllBodyNodePairsFromBlackList()  # type: ignore[union-attr]
        pairs = self.always_allowed | allowed
        if pairs:
            world: dict[str, list[Any]] = {}
            for bn in self._world_bodies:
                world.setdefault(bn.getName(), []).append(bn)
            ghosts = [] if self.clearance is None else self.clearance.ghost_bodies
            for bn in [*self._robot_bodies, *ghosts]:
                name = bn.getName()
                for pair in pairs:
                    if name in pair:
                        other = next(iter(pair - {name}), name)  # a pair of one name: itself
                        for bw in world.get(other, ()):
                            f.addBodyNodePairToBlackList(bn, bw)  # type: ignore[union-attr]
        self._allowed = allowed

    def _use(self, allowed: Iterable[frozenset[str]]) -> None:
        """Filtered: the blacklist for ``allowed``."""
        if allowed is not self._allowed:  # a frozenset never changes: same object, same pairs
            key = allowed if isinstance(allowed, frozenset) else frozenset(allowed)
            if key != self._allowed:
                self._blacklist(key)
            elif isinstance(allowed, frozenset):
                self._allowed = allowed

    def invalidate_clearance(self) -> None:
        """Something moved that the clearance certificate does not follow."""
        if self.clearance is not None:
            self.clearance.invalidate()

    def check_step(self, allowed: Any, key_before: object, key_after: object, qdot: Any, dt: float) -> list[Contact]:
        """:meth:`check` after a control step of the arm from the configuration with
        bytes key ``key_before`` to ``key_after`` at joint velocity ``qdot`` for ``dt``:
        the same answer, without a check where the clearance certificate rules a
        contact out (and with an inflated check that renews it where it does not)."""
        c = self.clearance
        if c is None:
            return self.check(allowed)
        if c.skip(key_before, key_after, qdot, dt, allowed):
            return []
        if c.due():
            self._use(allowed)
            result = self._result
            result.clear()
            c.checks += 1
            c.sync()
            if not c.group.collide(self._world, self._option_any, result):
                c.certify(key_after, allowed)
                return []
            result.clear()
            c.missed()
        return self.check(allowed)

    def check(self, allowed: Iterable[frozenset[str]] = ()) -> list[Contact]:
        """Contacts between the two sides that no allowed pair covers."""
        if self.filtered:
            self._use(allowed)
            result = self._result  # reused: its contacts are read before the next check
            result.clear()
            if not self._robot.collide(self._world, self._option, result):
                return []
            found = contacts_in(result, self._robot)
            result.clear()  # it outlives the check: keep nothing of the contacts in it
            allowed = self._allowed or frozenset()  # (the pairs as a set, also if a generator was passed)
        else:
            found = []
            result = dart.collision.CollisionResult()
            if self._robot.collide(self._world, self._option, result):
                found = contacts_in(result, self._robot)
            for alone, others, _ in self._separate.values():
                result = dart.collision.CollisionResult()
                if others.collide(alone, self._option, result):
                    found += contacts_in(result, others)
            if not found:
                return []
        ok = self.always_allowed.union(allowed)
        return [c for c in found if frozenset((c.body_a, c.body_b)) not in ok]
