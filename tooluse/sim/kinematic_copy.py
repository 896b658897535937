"""The kinematic copy of the arm: goal selection and dry runs, never stepped by a World.

A second DartArm on a clone of the arm's skeleton (``forward``/``jacobian`` set
its joints, so they must not run on the arm a World steps), with its own
collision check against the same world bodies. The grasp sets its controlled
frame with the arm's (tooluse.sim.grasp).
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

import dartpy as dart
import numpy as np

from tooluse.sim.bodies import iso
from tooluse.sim.clearance import RESERVE
from tooluse.sim.collision import CollisionMonitor, Contact, contacts_in
from tooluse.sim.robot import DartArm

__all__ = ["KinematicCopy"]


class KinematicCopy:
    """The arm's kinematic copy and its collision check (``monitor``)."""

    def __init__(self, arm: DartArm, world_bodies: Iterable[Any], filtered: bool) -> None:
        self._source = arm
        self.arm: DartArm = arm.kinematic_copy()
        self.monitor = CollisionMonitor(self.arm.bodies(), world_bodies, filtered)
        self._padding = 0.0  # the grown shapes' margin (m); 0: none made yet
        self._padded_key: object = None  # what the padded check's blacklist was built for
        self._padded_filter = dart.collision.BodyNodeCollisionFilter()
        self._padded_option = dart.collision.CollisionOption()
        self._padded_option.maxNumContacts = 1
        self._padded_option.collisionFilter = self._padded_filter

    def at(self, q: np.ndarray) -> DartArm:
        """The copy, at joint positions ``q``."""
        self.arm.set_positions(q)
        return self.arm

    def can_pad(self) -> bool:
        """Whether :meth:`path_collision` can pad (a filtered, i.e. kinematic, monitor)."""
        return self.monitor.filtered

    def _padded_hit(self, allowed: frozenset[frozenset[str]], padding: float) -> Contact | None:
        """A contact of the copy's shapes grown by ``padding`` (arm and hand; a held object
        not on the arm's skeleton is not grown) with the world side, or None."""
        m = self.monitor
        if self._padding != padding:
            m.enable_clearance(self.arm, margin=padding + RESERVE)  # new grown shapes
            self._padding, self._padded_key = padding, None
        c = m.clearance
        assert c is not None
        key = (allowed, tuple(id(g) for g in c.ghost_bodies), tuple(id(b) for b in m.world_bodies))
        if key != self._padded_key:  # its own blacklist: the plain check's stays as it is
            self._padded_filter.removeAllBodyNodePairsFromBlackList()
            pairs = m.always_allowed | allowed
            for g in c.ghost_bodies:
                name = g.getName()
                for bw in m.world_bodies:
                    if frozenset((name, bw.getName())) in pairs:
                        self._padded_filter.addBodyNodePairToBlackList(g, bw)
            self._padded_key = key
        c.sync()
        result = dart.collision.CollisionResult()
        if not c.group.collide(m.world_group, self._padded_option, result):
            return None
        hits = contacts_in(result, c.group)
        # depth 0: within the padding, not a contact of the true shapes
        return Contact(hits[0].body_a, hits[0].body_b, 0.0) if hits else Contact("(padded)", "(world)", 0.0)

    def path_collision(self, qs: Iterable[np.ndarray], allowed: Iterable[frozenset[str]],
                       held: tuple[Any, np.ndarray] | None = None, padding: float = 0.0,
                       unpadded: frozenset[frozenset[str]] = frozenset()) -> Contact | None:
        """The deepest contact (not in ``allowed``) of the copy at any of the configurations
        ``qs``; ``held``: (FreeJoint, T_world) of the object the arm holds, carried along as
        the arm holds it and put back at that pose afterwards. ``padding`` (m, > 0 on a
        kinematic world only, see :meth:`can_pad`): also a contact of the arm's and hand's
        shapes grown by that much (depth 0), so a free answer keeps them that far from the
        world side; pairs in ``unpadded`` are checked without it."""
        if held is not None:
            joint, T_world_held = held
            T_tip_held = np.linalg.inv(self._source.T_world_tip()) @ T_world_held
            saved = joint.getPositions()  # (put back bit for bit: a transform round trip is not)
        worst: Contact | None = None
        allowed = allowed if isinstance(allowed, frozenset) else frozenset(allowed)
        allowed_padded = allowed | unpadded if unpadded else allowed
        try:
            for q in qs:
                self.arm.set_positions(q)
                if held is not None:
                    joint.setTransform(iso(self.arm.T_world_tip() @ T_tip_held))
                hits = self.monitor.check(allowed)
                if hits:
                    worst = max(hits, key=lambda h: h.depth)
                    break
                if padding > 0.0:
                    worst = self._padded_hit(allowed_padded, padding)
                    if worst is not None:
                        break
        finally:
            if held is not None:
                joint.setPositions(saved)
        return worst
