"""The scene as frozen values: robot, table, fixtures, screws, blocks with holes, tools, places.

Poses are kept as they were written (``xyz`` metres, ``rpy`` degrees,
``R = Rz(yaw) Ry(pitch) Rx(roll)``); ``.matrix()`` gives the 4x4 transform.
Frame conventions are in DEVELOPERS.md.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Protocol, TypeVar

import numpy as np

from tooluse.errors import UnknownName
from tooluse.geometry import make_transform, transform_from_xyz_rpy_deg

__all__ = [
    "Pose",
    "RobotSpec",
    "TableSpec",
    "FixtureSpec",
    "ScrewSpec",
    "HoleSpec",
    "BlockSpec",
    "ToolSpec",
    "PlaceSpec",
    "ExecutionSpec",
    "Scene",
    "frame_with_z",
    "TABLE_PLACE",
    "TABLE_REGION_HEIGHT",
]

TABLE_PLACE = "table"  # reserved object name: the table top as a place of type `surface`
TABLE_REGION_HEIGHT = 0.10  # m: the table region reaches this far above the table top


def frame_with_z(axis: tuple[float, ...] | np.ndarray) -> np.ndarray:
    """A rotation whose +z is ``axis`` (unit), x chosen deterministically."""
    z = np.asarray(axis, dtype=float)
    z = z / np.linalg.norm(z)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = helper - z * (helper @ z)
    x /= np.linalg.norm(x)
    y = np.array([z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]])
    return np.column_stack([x, y, z])


@dataclass(frozen=True)
class Pose:
    xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rpy_deg: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def matrix(self) -> np.ndarray:
        return transform_from_xyz_rpy_deg(self.xyz, self.rpy_deg)


@dataclass(frozen=True)
class RobotSpec:
    urdf: Path
    tip_link: str
    pose: Pose
    home_deg: tuple[float, ...]
    base_link: str | None = None
    package_dirs: tuple[tuple[str, str], ...] = ()
    locked_joints: tuple[str, ...] = ()


@dataclass(frozen=True)
class TableSpec:
    pose: Pose
    size: tuple[float, float, float]

    @property
    def top_z(self) -> float:
        return self.pose.xyz[2] + self.size[2] / 2


@dataclass(frozen=True)
class FixtureSpec:
    """A static box of the cell (a stand, a wall, a shelf board): no hole, never moved.

    Not a PDDL object: the planner never sees it; the collision checks and the
    support surfaces (tooluse.scene.supports) do."""

    name: str
    pose: Pose  # the box's centre
    size: tuple[float, float, float]
    color: tuple[float, float, float] | None = None  # RGB in [0, 1]; None: the default


@dataclass(frozen=True)
class ScrewSpec:
    """A screw; its frame: origin at the tip, +z along the shaft toward the head."""

    name: str
    pose: Pose
    length: float
    radius: float
    head_radius: float
    head_height: float
    pitch: float
    drive: str
    mass: float

    def T_screw_head(self) -> np.ndarray:
        """The head's top centre (where a driver tip engages), +z out of the head."""
        return make_transform(p=np.array([0.0, 0.0, self.length + self.head_height]))

    def T_screw_grip(self) -> np.ndarray:
        """Where the TCP goes to hold the screw: the head, approach (+z) pointing at the tip."""
        R = np.diag([1.0, -1.0, -1.0])
        return make_transform(R, np.array([0.0, 0.0, self.length + self.head_height / 2]))

    def T_screw_tip(self) -> np.ndarray:
        """The controlled frame while held: the tip, +z pointing out of the tip."""
        return make_transform(np.diag([1.0, -1.0, -1.0]), np.zeros(3))


@dataclass(frozen=True)
class HoleSpec:
    """A threaded hole; its frame: origin at the entry, +z pointing into the block."""

    name: str
    block: str
    xyz: tuple[float, float, float]
    axis: tuple[float, float, float]
    radius: float
    depth: float
    seated_depth: float

    def T_block_hole(self) -> np.ndarray:
        """The hole's frame in its block's frame (read-only, computed once)."""
        return self._T_block_hole

    @cached_property
    def _T_block_hole(self) -> np.ndarray:
        T = make_transform(frame_with_z(self.axis), np.array(self.xyz))
        T.setflags(write=False)
        return T


@dataclass(frozen=True)
class BlockSpec:
    name: str
    pose: Pose
    size: tuple[float, float, float]
    mass: float
    holes: tuple[HoleSpec, ...]


@dataclass(frozen=True)
class ToolSpec:
    """A screwdriver; its frame: origin at the tip, +z along the shaft toward the handle."""

    name: str
    pose: Pose
    shaft_length: float
    shaft_radius: float
    handle_length: float
    handle_radius: float
    mass: float
    grip: Pose
    tip: Pose
    fits: tuple[str, ...]

    def T_tool_grip(self) -> np.ndarray:
        return self.grip.matrix()

    def T_tool_tip(self) -> np.ndarray:
        return self.tip.matrix()


@dataclass(frozen=True)
class PlaceSpec:
    """A named region (axis-aligned box in the world): a table spot or a tool rack."""

    name: str
    kind: str  # "spot" or "rack" (scene files); "surface" for the table
    center: tuple[float, float, float]
    size: tuple[float, float, float]

    def contains(self, p: np.ndarray) -> bool:
        d = np.abs(np.asarray(p, dtype=float) - np.array(self.center))
        return bool(np.all(d <= np.array(self.size) / 2))


@dataclass(frozen=True)
class ExecutionSpec:
    """Execution settings (all optional in the scene file)."""

    dt: float = 0.005
    linear_speed: float = 0.15
    angular_speed: float = 0.8
    drive_speed: float = 1.0
    approach_distance: float = 0.05
    lift_height: float = 0.10
    insert_depth: float = 0.002
    ratchet_margin: float = 0.15
    seed: int = 0


@dataclass(frozen=True)
class Scene:
    file: Path
    name: str
    domain: Path
    goal: str
    robot: RobotSpec
    table: TableSpec
    screws: tuple[ScrewSpec, ...]
    blocks: tuple[BlockSpec, ...]
    tools: tuple[ToolSpec, ...]
    places: tuple[PlaceSpec, ...]
    execution: ExecutionSpec = field(default_factory=ExecutionSpec)
    fixtures: tuple[FixtureSpec, ...] = ()

    @property
    def holes(self) -> tuple[HoleSpec, ...]:
        return tuple(h for b in self.blocks for h in b.holes)

    def pddl_objects(self) -> dict[str, str]:
        """Object name -> PDDL type, for the problem file."""
        objects: dict[str, str] = {}
        objects.update({s.name: "screw" for s in self.screws})
        objects.update({t.name: "tool" for t in self.tools})
        objects.update({h.name: "hole" for h in self.holes})
        objects.update({p.name: p.kind for p in self.places})
        objects[TABLE_PLACE] = "surface"
        return objects

    @property
    def table_place(self) -> PlaceSpec:
        """The table top as a region: where loose objects lie outside every named place."""
        t = self.table
        return PlaceSpec(
            TABLE_PLACE,
            "surface",
            (t.pose.xyz[0], t.pose.xyz[1], t.top_z + TABLE_REGION_HEIGHT / 2),
            (t.size[0], t.size[1], TABLE_REGION_HEIGHT),
        )

    def screw(self, name: str) -> ScrewSpec:
        return _by_name(self.screws, name, "screw", self.file)

    def tool(self, name: str) -> ToolSpec:
        return _by_name(self.tools, name, "tool", self.file)

    def hole(self, name: str) -> HoleSpec:
        return _by_name(self.holes, name, "hole", self.file)

    def block(self, name: str) -> BlockSpec:
        return _by_name(self.blocks, name, "block", self.file)

    def place(self, name: str) -> PlaceSpec:
        return _by_name(self.places, name, "place", self.file)

    def fixture(self, name: str) -> FixtureSpec:
        return _by_name(self.fixtures, name, "fixture", self.file)


class _HasName(Protocol):
    @property
    def name(self) -> str: ...


_Named = TypeVar("_Named", bound=_HasName)


def _by_name(items: Sequence[_Named], name: str, kind: str, file: object) -> _Named:
    for item in items:
        if item.name == name:
            return item
    raise UnknownName(kind, name, [i.name for i in items], where=str(file))
