"""Scene objects as DART skeletons: table, fixtures, blocks, screws, screwdrivers.

Every shape gets visual, collision and dynamics aspects (a collision shape
without a dynamics aspect floods stderr with ContactSurface warnings), and
every body a full inertia tensor from its shape (``setMass`` alone would leave
the identity moment of inertia).
"""

from __future__ import annotations

from typing import Any

import dartpy as dart
import numpy as np

from tooluse.scene import BlockSpec, FixtureSpec, ScrewSpec, TableSpec, ToolSpec

__all__ = [
    "iso",
    "remove_shape_nodes",
    "build_table",
    "build_fixture",
    "build_block",
    "build_screw",
    "add_screw_shapes",
    "build_tool",
    "build_obstacle",
    "stop_skeleton",
    "translate_fixed",
    "COLORS",
]

COLORS = {
    "table": [0.55, 0.45, 0.35],
    "fixture": [0.5, 0.5, 0.45],
    "block": [0.35, 0.45, 0.7],
    "screw": [0.8, 0.75, 0.2],
    "tool_shaft": [0.7, 0.7, 0.72],
    "tool_handle": [0.8, 0.2, 0.2],
}


def iso(T: np.ndarray) -> dart.math.Isometry3:
    """A 4x4 numpy transform as a DART Isometry3."""
    return dart.math.Isometry3(np.asarray(T, dtype=float))


def remove_shape_nodes(bn: Any) -> None:
    """Remove every shape node of ``bn``: dartpy 6.20's ``removeAllShapeNodes()`` removes
    only about half of them per call (checked: 3 -> 1, 5 -> 2), so call it until none is left."""
    left = bn.getNumShapeNodes()
    while left:
        bn.removeAllShapeNodes()
        now = bn.getNumShapeNodes()
        if now >= left:  # pragma: no cover - a dartpy that removes none
            raise RuntimeError(f"dartpy did not remove the shapes of {bn.getName()!r}")
        left = now


def _shape(bn: Any, shape: Any, color: Any, T_body_shape: np.ndarray | None = None) -> Any:
    sn = bn.createShapeNode(shape)
    sn.createVisualAspect().setColor(color)
    sn.createCollisionAspect()
    sn.createDynamicsAspect()
    if T_body_shape is not None:
        sn.setRelativeTransform(iso(T_body_shape))
    return sn


def _set_inertia(bn: Any, mass: float, moment: np.ndarray, com: np.ndarray) -> None:
    inertia = dart.dynamics.Inertia()
    inertia.setMass(mass)
    inertia.setLocalCOM(np.asarray(com, dtype=float))
    inertia.setMoment(np.asarray(moment, dtype=float))
    bn.setInertia(inertia)


def _cylinder_moment(mass: float, radius: float, height: float) -> np.ndarray:
    ixx = mass * (3 * radius**2 + height**2) / 12
    return np.diag([ixx, ixx, mass * radius**2 / 2])


def _box_moment(mass: float, size: tuple[float, float, float]) -> np.ndarray:
    x, y, z = size
    return np.diag([y * y + z * z, x * x + z * z, x * x + y * y]) * mass / 12


def _translate(z: float) -> np.ndarray:
    T = np.eye(4)
    T[2, 3] = z
    return T


def _fixed_skeleton(name: str, T_world_body: np.ndarray) -> Any:
    skel = dart.dynamics.Skeleton(name)
    joint, bn = skel.createWeldJointAndBodyNodePair(None)
    joint.setTransformFromParentBodyNode(iso(T_world_body))
    bn.setName(name)
    return skel, bn


def build_table(spec: TableSpec) -> Any:
    skel, bn = _fixed_skeleton("table", spec.pose.matrix())
    _shape(bn, dart.dynamics.BoxShape(np.array(spec.size)), COLORS["table"])
    _set_inertia(bn, 20.0, _box_moment(20.0, spec.size), np.zeros(3))
    return skel, bn


def build_fixture(spec: FixtureSpec) -> Any:
    """A static box fixed to the world (a stand, a wall, a shelf board), with no hole."""
    skel, bn = _fixed_skeleton(spec.name, spec.pose.matrix())
    color = list(spec.color) if spec.color is not None else COLORS["fixture"]
    _shape(bn, dart.dynamics.BoxShape(np.array(spec.size)), color)
    _set_inertia(bn, 10.0, _box_moment(10.0, spec.size), np.zeros(3))  # (never moves: any mass)
    return skel, bn


def build_block(spec: BlockSpec) -> Any:
    """A block fixed to the world (screw joints are added to its body later)."""
    skel, bn = _fixed_skeleton(spec.name, spec.pose.matrix())
    _shape(bn, dart.dynamics.BoxShape(np.array(spec.size)), COLORS["block"])
    _set_inertia(bn, spec.mass, _box_moment(spec.mass, spec.size), np.zeros(3))
    return skel, bn


def add_screw_shapes(bn: Any, spec: ScrewSpec) -> None:
    """Shaft from the tip (z=0) to ``length``, head above it; inertia of both."""
    _shape(
        bn,
        dart.dynamics.CylinderShape(spec.radius, spec.length),
        COLORS["screw"],
        _translate(spec.length / 2),
    )
    _shape(
        bn,
        dart.dynamics.CylinderShape(spec.head_radius, spec.head_height),
        COLORS["screw"],
        _translate(spec.length + spec.head_height / 2),
    )
    v_shaft = spec.radius**2 * spec.length
    v_head = spec.head_radius**2 * spec.head_height
    m_shaft = spec.mass * v_shaft / (v_shaft + v_head)
    m_head = spec.mass - m_shaft
    z_shaft, z_head = spec.length / 2, spec.length + spec.head_height / 2
    com = (m_shaft * z_shaft + m_head * z_head) / spec.mass
    moment = (
        _cylinder_moment(m_shaft, spec.radius, spec.length)
        + _cylinder_moment(m_head, spec.head_radius, spec.head_height)
        + np.diag([1.0, 1.0, 0.0]) * (m_shaft * (z_shaft - com) ** 2 + m_head * (z_head - com) ** 2)
    )
    _set_inertia(bn, spec.mass, moment, np.array([0.0, 0.0, com]))


def _free_skeleton(name: str, T_world_body: np.ndarray) -> Any:
    skel = dart.dynamics.Skeleton(name)
    joint, bn = skel.createFreeJointAndBodyNodePair(None)
    bn.setName(name)
    joint.setTransform(iso(T_world_body))
    return skel, bn


def build_screw(spec: ScrewSpec) -> Any:
    skel, bn = _free_skeleton(spec.name, spec.pose.matrix())
    add_screw_shapes(bn, spec)
    return skel, bn


def build_tool(spec: ToolSpec) -> Any:
    """A screwdriver: shaft from the tip (z=0) up, handle above it."""
    skel, bn = _free_skeleton(spec.name, spec.pose.matrix())
    _shape(
        bn,
        dart.dynamics.CylinderShape(spec.shaft_radius, spec.shaft_length),
        COLORS["tool_shaft"],
        _translate(spec.shaft_length / 2),
    )
    _shape(
        bn,
        dart.dynamics.CylinderShape(spec.handle_radius, spec.handle_length),
        COLORS["tool_handle"],
        _translate(spec.shaft_length + spec.handle_length / 2),
    )
    m_handle = 0.8 * spec.mass
    m_shaft = spec.mass - m_handle
    z_shaft = spec.shaft_length / 2
    z_handle = spec.shaft_length + spec.handle_length / 2
    com = (m_shaft * z_shaft + m_handle * z_handle) / spec.mass
    moment = (
        _cylinder_moment(m_shaft, spec.shaft_radius, spec.shaft_length)
        + _cylinder_moment(m_handle, spec.handle_radius, spec.handle_length)
        + np.diag([1.0, 1.0, 0.0])
        * (m_shaft * (z_shaft - com) ** 2 + m_handle * (z_handle - com) ** 2)
    )
    _set_inertia(bn, spec.mass, moment, np.array([0.0, 0.0, com]))
    return skel, bn


def build_obstacle(name: str, size: np.ndarray, T_world_body: np.ndarray) -> tuple[Any, Any]:
    """A fixed dark box of ``size`` (m) at ``T_world_body``, not collidable in the solver
    (the collision checks see it; it appears during a run, tooluse.sim.edits)."""
    skel, bn = _fixed_skeleton(name, T_world_body)
    sn = bn.createShapeNode(dart.dynamics.BoxShape(np.asarray(size, dtype=float)))
    sn.createVisualAspect().setColor([0.2, 0.2, 0.2])
    sn.createCollisionAspect()
    sn.createDynamicsAspect()
    bn.setCollidable(False)
    return skel, bn


def stop_skeleton(bn: Any) -> None:
    """Zero the velocities of the skeleton that carries ``bn``."""
    skel = bn.getSkeleton()
    skel.setVelocities(np.zeros(skel.getNumDofs()))


def translate_fixed(bn: Any, offset: np.ndarray) -> None:
    """Move a body fixed to the world (a block) by ``offset`` (world frame)."""
    T = bn.getWorldTransform().matrix()
    T[:3, 3] += np.asarray(offset, dtype=float)
    bn.getParentJoint().setTransformFromParentBodyNode(iso(T))
