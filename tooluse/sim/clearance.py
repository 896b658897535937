"""Certified clearance: skip per-step collision checks that cannot find a contact.

Kinematic execution checks the robot side against the world side after every
control step (:mod:`tooluse.sim.collision`), although most steps are far from
anything. This is conservative advancement (Mirtich 1996; for articulated
chains, Zhang, Redon, Lee & Kim 2007): one check of the robot side's
collision shapes *inflated* by a margin ``m`` against the world side that finds
no contact certifies that every robot point is at least ``m`` from every world
point. A point distal to revolute joint ``j`` moves on an arc about the joint's
axis when ``q_j`` changes, by at most ``|Δq_j| R_j``, with ``R_j`` a bound on
its distance from the joint's origin that holds in every configuration (the
sum of the fixed distances from joint origin to joint origin along the chain,
plus the shape's own bounding sphere). So over later steps

    D = Σ_steps Σ_j |Δq_j| R_j  (+ what world bodies moved, e.g. a screw turning)

bounds how much closer any robot point and world point can have come, and while
``D`` stays below ``m`` (less a reserve for the detector's tolerance) no contact
is possible and the step's check is skipped. Its answer would have been "none",
so execution is the same as with a check every step; only the cost drops.

Anything else that changes the geometry (the arm set by something other than a
step, a grasp or release, a fault moving an object, other allowed pairs) ends
the certificate; the next step checks again. Only revolute chains qualify (the
arms here); held objects must ride on the arm's own skeleton (a carrier).
The inflated shapes ride on a *ghost*, a clone of the arm's skeleton (see
:class:`Clearance`). Inflation: a sphere grows its radius by ``m``, a cylinder its radius by ``m``
and its length by ``2m``, a box its sides by ``2m``; any other shape becomes its
bounding box grown by ``2m``. Each contains the shape's Minkowski sum with a
ball of radius ``m``.
"""

from __future__ import annotations

import logging
import math
from typing import Any

import dartpy as dart
import numpy as np

from tooluse.sim.bodies import remove_shape_nodes

__all__ = ["Clearance", "MARGIN", "RESERVE", "inflated", "reach_from_axis"]

log = logging.getLogger(__name__)

#: Inflation of the robot side's shapes (m): the clearance a check certifies.
MARGIN = 0.03
#: Part of the margin not spent, for the collision detector's own tolerance (m).
RESERVE = 0.001
#: Steps checked plainly after an inflated check found a contact, before the next try.
COOLDOWN = 10


def _box(shape: Any) -> tuple[np.ndarray, np.ndarray]:
    """The corners ``(lo, hi)`` of a shape's bounding box in its own frame."""
    box = shape.getBoundingBox()
    return np.asarray(box.getMin(), dtype=float), np.asarray(box.getMax(), dtype=float)


def inflated(shape: Any, m: float) -> Any:
    """``(shape, offset)``: a shape that contains ``shape`` grown by ``m``, and the offset
    of its centre in the original shape's frame (None: no offset)."""
    if isinstance(shape, dart.dynamics.SphereShape):
        return dart.dynamics.SphereShape(shape.getRadius() + m), None
    if isinstance(shape, dart.dynamics.CylinderShape):
        return dart.dynamics.CylinderShape(shape.getRadius() + m, shape.getHeight() + 2 * m), None
    if isinstance(shape, dart.dynamics.BoxShape):
        return dart.dynamics.BoxShape(np.asarray(shape.getSize(), dtype=float) + 2 * m), None
    lo, hi = _box(shape)
    return dart.dynamics.BoxShape(hi - lo + 2 * m), 0.5 * (lo + hi)


def _bounding_sphere(shape_node: Any) -> tuple[np.ndarray, float]:
    """World centre and radius of a sphere around a shape node's shape."""
    lo, hi = _box(shape_node.getShape())
    T = shape_node.getWorldTransform().matrix()
    return T[:3, :3] @ (0.5 * (lo + hi)) + T[:3, 3], 0.5 * math.dist(lo, hi)


def reach_from_axis(bn: Any, axis: Any) -> float:
    """How far the collision shapes of body ``bn`` reach from the line through its frame's
    origin along ``axis`` (unit, in its frame), at most (m): the farthest corner of each
    shape's bounding box (a convex distance is largest at a corner)."""
    a = np.asarray(axis, dtype=float)
    out = 0.0
    for i in range(bn.getNumShapeNodes()):
        sn = bn.getShapeNode(i)
        if sn.hasCollisionAspect():
            corners = np.array(np.meshgrid(*zip(*_box(sn.getShape())))).reshape(3, -1).T
            T = sn.getRelativeTransform().matrix()
            points = corners @ T[:3, :3].T + T[:3, 3]
            off_axis = points - np.outer(points @ a, a)
            out = max(out, float(np.linalg.norm(off_axis, axis=1).max()))
        del sn
    return out


class Clearance:
    """The certificate of one arm's robot side against a monitor's world group.

    ``arm``: the :class:`~tooluse.sim.robot.DartArm` whose robot side this is.
    :meth:`add_body` / :meth:`remove_body` follow the robot side; :meth:`skip` is
    asked once per step.

    The inflated shapes ride on a *ghost*: a clone of the arm's skeleton that no
    World steps, set to the arm's joints only for an inflated check. (On the arm's
    own bodies, every step would pay DART's transform updates of the extra shapes.)
    A ghost body has the name of the body it stands for, so the monitor's filter
    of allowed pairs covers it too (:attr:`ghost_bodies`).
    """

    def __init__(self, detector: Any, arm: Any, margin: float = MARGIN) -> None:
        if not margin > RESERVE:
            raise ValueError(f"clearance margin: expected more than {RESERVE} m, got {margin!r}")
        self.margin = float(margin)
        self.group = detector.createCollisionGroup()  # the robot side inflated by the margin
        self.arm = arm
        self._skeleton = arm.skeleton
        self._joints = list(arm.joint_names)
        self._ghost = arm.clone_skeleton()
        for i in range(self._ghost.getNumBodyNodes()):
            remove_shape_nodes(self._ghost.getBodyNode(i))
        self._ghosts: dict[str, Any] = {}  # name -> ghost body, made on demand
        self.ghost_bodies: list[Any] = []  # those on the robot side now
        self._bodies: list[Any] = []  # (robot-side body, its R_j or None)
        self._reach: np.ndarray | None = None
        self._budget = 0.0  # displacement still certified free of contact
        self._key: object = None  # the arm configuration (its bytes key) the budget is for; None: none
        self._allowed: object = None  # the allowed pairs it was certified with
        self._cooldown = 0  # checked steps left before the next inflated check
        self.checks = 0  # inflated checks taken
        self.skips = 0  # steps whose check was skipped

    # ------------------------------------------------------------ robot side
    @property
    def reach(self) -> np.ndarray | None:
        """Per joint, how far (m) a point of the robot side moves at most per radian of it."""
        return self._reach

    @property
    def budget(self) -> float:
        """The displacement (m) still certified free of contact."""
        return self._budget

    def add_bodies(self, bodies: Any) -> None:
        """:meth:`add_body` for each of ``bodies``, in one pass."""
        joints = self._joint_origins()
        for bn in bodies:
            self.add_body(bn, joints)

    def add_body(self, bn: Any, joints: Any = False) -> None:
        """Inflated copies of ``bn``'s collision shapes join the inflated robot side.
        (``joints``: :meth:`_joint_origins` at the current configuration, if known.)"""
        self.invalidate()
        if joints is False:
            joints = self._joint_origins()
        shapes = []
        for i in range(bn.getNumShapeNodes()):
            sn = bn.getShapeNode(i)
            if sn.hasCollisionAspect():
                shapes.append((sn.getShape(), sn.getRelativeTransform().matrix(), _bounding_sphere(sn)))
            del sn  # no ShapeFrame handle may outlive this call (dartpy exit crash)
        self._bodies.append((bn, self._body_reach(bn, joints, [sphere for _, _, sphere in shapes])))
        self._reach = self._chain_reach()
        ghost = self._ghost_of(bn)
        if ghost is None:
            return
        for shape, T_body_shape, _ in shapes:
            grown, offset = inflated(shape, self.margin)
            node = ghost.createShapeNode(grown)
            T = T_body_shape.copy()
            if offset is not None:
                T[:3, 3] += T[:3, :3] @ offset
            node.setRelativeTransform(dart.math.Isometry3(T))
            node.createCollisionAspect()
            self.group.addShapeFrame(node)
            del node
        ghost.setCollidable(True)  # (the filter of allowed pairs ignores bodies that are not)
        self.ghost_bodies.append(ghost)

    def _ghost_of(self, bn: Any) -> Any:
        """The ghost body for arm body ``bn`` (a carrier's is made at its first grasp);
        None for a body of another skeleton."""
        name = bn.getName()
        if bn.getSkeleton() is not self._skeleton:
            return None
        ghost = self._ghosts.get(name)
        if ghost is None:
            ghost = self._ghost.getBodyNode(name)
            if ghost is None:  # a body made after the clone: a carrier, welded to its parent
                parent = self._ghost.getBodyNode(bn.getParentBodyNode().getName())
                _, ghost = self._ghost.createWeldJointAndBodyNodePair(parent)
                ghost.setName(name)
            self._ghosts[name] = ghost
        joint = bn.getParentJoint()
        if isinstance(joint, dart.dynamics.WeldJoint):  # a carrier's grasp differs per grasp
            ghost.getParentJoint().setTransformFromParentBodyNode(joint.getTransformFromParentBodyNode())
        return ghost

    def remove_body(self, bn: Any) -> None:
        """``bn`` leaves the robot side."""
        self.invalidate()
        self._bodies = [(b, r) for b, r in self._bodies if b is not bn]
        self._reach = self._chain_reach()
        ghost = self._ghosts.get(bn.getName())
        if ghost is not None and ghost in self.ghost_bodies:
            self.group.removeShapeFramesOf(ghost)
            remove_shape_nodes(ghost)
            self.ghost_bodies = [g for g in self.ghost_bodies if g is not ghost]

    def sync(self) -> None:
        """Put the ghost at the arm's joints (before an inflated check)."""
        self._ghost.setPositions(self._skeleton.getPositions())

    def _joint_origins(self) -> dict[str, tuple[int, np.ndarray]] | None:
        """Chain joint name -> (index, world origin); None unless every one is revolute."""
        skel, out = self._skeleton, {}
        for k, name in enumerate(self._joints):
            joint = skel.getJoint(name)
            if not isinstance(joint, dart.dynamics.RevoluteJoint):
                log.debug("clearance off: joint %s is a %s", name, type(joint).__name__)
                return None
            T = joint.getChildBodyNode().getWorldTransform().matrix()
            out[name] = (k, T[:3, :3] @ joint.getTransformFromChildBodyNode().translation() + T[:3, 3])
        return out

    def _body_reach(self, bn: Any, joints: Any, spheres: list[tuple[np.ndarray, float]]) -> np.ndarray | None:
        """``R_j`` of one body's shapes (``spheres``: world centre and radius of each)."""
        if joints is None:
            return None
        if bn.getSkeleton() is not self._skeleton:
            log.debug("clearance off: %s is not on the arm's skeleton", bn.getName())
            return None
        path = []  # the chain joints from bn up to the root: (index, origin)
        body = bn
        while body is not None:
            name = body.getParentJoint().getName()
            if name in joints:
                path.append(joints[name])
            body = body.getParentBodyNode()
        reach = [0.0] * len(self._joints)
        # the distances from joint origin to joint origin are the same in every configuration
        links = [(k, math.dist(near, far)) for (_, near), (k, far) in zip(path, path[1:])]
        for centre, radius in spheres if path else ():
            r = math.dist(centre, path[0][1]) + radius
            reach[path[0][0]] = max(reach[path[0][0]], r)
            for k, length in links:
                r += length
                reach[k] = max(reach[k], r)
        return np.array(reach)

    def _chain_reach(self) -> np.ndarray | None:
        """``R_j`` per chain joint over the robot side, or None when the bound does not apply."""
        if not self._bodies:
            return np.zeros(len(self._joints))
        if any(r is None for _, r in self._bodies):
            return None
        return np.max([r for _, r in self._bodies], axis=0)

    # ------------------------------------------------------------ the certificate
    def invalidate(self) -> None:
        self._key = None

    def world_moved(self, distance: float) -> None:
        """A world body moved by at most ``distance`` (m) since the last step."""
        self._budget -= distance

    def skip(self, key_before: object, key_after: object, qdot: np.ndarray, dt: float,
             allowed: object) -> bool:
        """True if the step from configuration ``key_before`` (the bytes key of the arm's
        joints) to ``key_after`` at ``qdot`` for ``dt`` cannot have made a contact."""
        if key_before is not self._key or allowed is not self._allowed:
            return False
        budget = self._budget - dt * float(np.abs(qdot).dot(self._reach))
        if not budget > 0.0:  # (NaN: check)
            self._key = None
            return False
        self._budget, self._key = budget, key_after
        self.skips += 1
        return True

    def due(self) -> bool:
        """Whether to try an inflated check at this step (not right after one that found a contact)."""
        if self._reach is None:
            return False
        if self._cooldown:
            self._cooldown -= 1
            return False
        return True

    def missed(self) -> None:
        """The inflated check found a contact: check plainly for a while."""
        self._cooldown = COOLDOWN

    def certify(self, key: object, allowed: object) -> None:
        """The inflated check found nothing at configuration ``key`` (asked only when :meth:`due`)."""
        self._budget, self._key, self._allowed = self.margin - RESERVE, key, allowed
