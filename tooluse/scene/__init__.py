"""Scene files: the TOML format read into frozen values (numpy only, no dartpy)."""

from tooluse.scene.loader import PLACE_KINDS, load_scene
from tooluse.scene.specs import (
    TABLE_PLACE,
    TABLE_REGION_HEIGHT,
    BlockSpec,
    ExecutionSpec,
    FixtureSpec,
    HoleSpec,
    PlaceSpec,
    Pose,
    RobotSpec,
    Scene,
    ScrewSpec,
    TableSpec,
    ToolSpec,
    frame_with_z,
)

__all__ = [
    "TABLE_PLACE",
    "TABLE_REGION_HEIGHT",
    "PLACE_KINDS",
    "load_scene",
    "BlockSpec",
    "ExecutionSpec",
    "FixtureSpec",
    "HoleSpec",
    "PlaceSpec",
    "Pose",
    "RobotSpec",
    "Scene",
    "ScrewSpec",
    "TableSpec",
    "ToolSpec",
    "frame_with_z",
]
