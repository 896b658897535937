"""A recorded run's scene as a display-only DART world: the arm at any ``q``, objects at any pose.

The renderer (:mod:`tooluse.viz.render`) asks it for every visible shape with its world
transform (:meth:`ReplayWorld.shapes`), the viewer (:mod:`tooluse.sim.viewer.player`) shows its
``world`` in OSG. Nothing is simulated: :meth:`ReplayWorld.set_state` only sets the
arm's joint positions and the objects' free-joint poses, as recorded in ``trajectory.npz``.
Screws are free bodies here (the executor's screw joint is not needed to show a pose).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import NamedTuple

import dartpy as dart
import numpy as np

from tooluse.scene import Scene
from tooluse.sim.bodies import build_block, build_fixture, build_screw, build_table, build_tool, iso
from tooluse.sim.arm_loading import load_scene_arm
from tooluse.sim.robot import DartArm

__all__ = ["ShapeView", "ReplayWorld"]

_GREY = (0.6, 0.6, 0.62)


class ShapeView(NamedTuple):
    """One visible shape: ``kind`` is box | cylinder | sphere; ``size`` is the box's extents,
    the cylinder's (radius, height) along its local z, or the sphere's (radius,)."""

    body: str
    kind: str
    size: tuple[float, ...]
    T_world_shape: np.ndarray
    color: tuple[float, float, float]


def _kind_and_size(shape) -> tuple[str, tuple[float, ...]] | None:
    if isinstance(shape, dart.dynamics.BoxShape):
        return "box", tuple(float(v) for v in shape.getSize())
    if isinstance(shape, dart.dynamics.CylinderShape):
        return "cylinder", (float(shape.getRadius()), float(shape.getHeight()))
    if isinstance(shape, dart.dynamics.SphereShape):
        return "sphere", (float(shape.getRadius()),)
    return None  # meshes etc.: not drawn by the matplotlib renderer


class _Drawable(NamedTuple):
    node: object  # ShapeNode
    body: str
    kind: str
    size: tuple[float, ...]
    color: tuple[float, float, float]


class ReplayWorld:
    """The scene's bodies in a DART World that is posed, never stepped."""

    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        self.world = dart.simulation.World()
        self.world.setGravity(np.zeros(3))
        spec = scene.robot
        self.arm: DartArm = load_scene_arm(spec, file=str(scene.file))
        self.world.addSkeleton(self.arm.skeleton)
        self._keep: list[object] = [self.arm.skeleton]  # dartpy lifetimes: keep skeletons alive
        self.bodies: dict[str, object] = {}
        self.static_names = ["table", *(f.name for f in scene.fixtures), *(b.name for b in scene.blocks)]
        self.object_names = [s.name for s in scene.screws] + [t.name for t in scene.tools]
        pairs = [("table", build_table(scene.table))]
        pairs += [(f.name, build_fixture(f)) for f in scene.fixtures]
        pairs += [(b.name, build_block(b)) for b in scene.blocks]
        pairs += [(s.name, build_screw(s)) for s in scene.screws]
        pairs += [(t.name, build_tool(t)) for t in scene.tools]
        for name, (skel, bn) in pairs:
            self.world.addSkeleton(skel)
            self._keep.append(skel)
            self.bodies[name] = bn
        self._arm_drawables = [d for bn in self.arm.bodies() for d in _drawables(bn, "arm")]
        self._object_drawables = {n: _drawables(self.bodies[n], n) for n in self.object_names}
        self._static_drawables = [d for n in self.static_names for d in _drawables(self.bodies[n], n)]
        self.arm.set_positions(np.radians(np.array(spec.home_deg)))

    # ---------------------------------------------------------------- state
    def set_state(self, q: np.ndarray, object_poses: Mapping[str, np.ndarray] | None = None) -> None:
        """Pose the arm at ``q`` and each named object at its 4x4 ``T_world_object``."""
        self.arm.set_positions(np.asarray(q, dtype=float))
        for name, T in (object_poses or {}).items():
            bn = self.bodies[name]
            bn.getParentJoint().setTransform(iso(T))  # type: ignore[attr-defined]

    def arm_positions(self) -> np.ndarray:
        return self.arm.positions()

    def T_world(self, name: str) -> np.ndarray:
        return self.bodies[name].getWorldTransform().matrix()  # type: ignore[attr-defined]

    # ---------------------------------------------------------------- shapes
    def static_shapes(self) -> list[ShapeView]:
        """Table, fixtures and blocks (they never move)."""
        return [_view(d) for d in self._static_drawables]

    def moving_shapes(self) -> list[ShapeView]:
        """The arm's and the objects' shapes at the current state."""
        out = [_view(d) for d in self._arm_drawables]
        for name in self.object_names:
            out.extend(_view(d) for d in self._object_drawables[name])
        return out

    def shapes(self) -> list[ShapeView]:
        return self.static_shapes() + self.moving_shapes()

    # ---------------------------------------------------------------- display extras
    def add_marker_frame(self, name: str, kind: str, size: tuple[float, ...],
                         T_world: np.ndarray, color: tuple[float, float, float]) -> object:
        """A display-only SimpleFrame (e.g. the viewer's timeline bar); returns the frame."""
        shape = {
            "box": lambda: dart.dynamics.BoxShape(np.array(size, dtype=float)),
            "sphere": lambda: dart.dynamics.SphereShape(float(size[0])),
            "cylinder": lambda: dart.dynamics.CylinderShape(float(size[0]), float(size[1])),
        }[kind]()
        frame = dart.dynamics.SimpleFrame(dart.dynamics.Frame.World(), name, iso(T_world))
        frame.setShape(shape)
        frame.createVisualAspect().setColor(list(color))
        self.world.addSimpleFrame(frame)
        self._keep.append(frame)
        return frame


def _drawables(bn, label: str) -> list[_Drawable]:
    """Visual shape nodes of a body; a body without any gets its other shapes in grey
    (and a visual aspect, so the OSG viewer shows it too)."""
    nodes = [bn.getShapeNode(i) for i in range(bn.getNumShapeNodes())]
    visual = [sn for sn in nodes if sn.hasVisualAspect()]
    if not visual and nodes:
        for sn in nodes:
            sn.createVisualAspect().setColor(list(_GREY))
        visual = nodes
    out = []
    for sn in visual:
        ks = _kind_and_size(sn.getShape())
        if ks is None:
            continue
        rgba = sn.getVisualAspect().getRGBA()
        out.append(_Drawable(sn, label, ks[0], ks[1], (float(rgba[0]), float(rgba[1]), float(rgba[2]))))
    return out


def _view(d: _Drawable) -> ShapeView:
    return ShapeView(d.body, d.kind, d.size, d.node.getWorldTransform().matrix(), d.color)  # type: ignore[attr-defined]
