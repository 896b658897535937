"""The simulator's own seating rule, and the edits going through the facade only."""

from __future__ import annotations

import ast
import math
from pathlib import Path

import numpy as np
import pytest

from tests.helpers import DEMO_SCENE
from tooluse.errors import ToolUseError
from tooluse.perception import is_aligned
from tooluse.scene import load_scene
from tooluse.sim import SimWorld
from tooluse.sim.screw_joints import catching_hole
from tooluse.snapshot import Snapshot

FLIP = np.diag([1.0, -1.0, -1.0, 1.0])  # a screw's +z points out of the hole


def _rot_x(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    T = np.eye(4)
    T[1:3, 1:3] = [[c, -s], [s, c]]
    return T


def _snapshot(scene, T_world_screw: np.ndarray) -> Snapshot:  # type: ignore[no-untyped-def]
    blocks = {b.name: b.pose.matrix() for b in scene.blocks}
    return Snapshot(0.0, {"screw1": T_world_screw}, blocks, np.eye(4), None)


def test_the_seating_rule_agrees_with_the_aligned_fact() -> None:
    """Around every tolerance edge: a hole catches a released screw exactly when perception
    will say it is aligned there (else the planner and the simulator disagree)."""
    scene = load_scene(DEMO_SCENE)
    rng = np.random.default_rng(0)
    caught = 0
    for hole in scene.holes:
        T_hole = scene.block(hole.block).pose.matrix() @ hole.T_block_hole()
        for _ in range(400):
            depth = rng.uniform(-1e-3, hole.depth + 1e-3)
            radial = abs(rng.normal(0.0, 0.4e-3))
            tilt = abs(rng.normal(0.0, math.radians(0.8)))
            T = T_hole @ _rot_x(tilt) @ FLIP
            T[:3, 3] = T_hole[:3, 3] + depth * T_hole[:3, 2] + radial * T_hole[:3, 0]
            snap = _snapshot(scene, T)
            aligned = [h.name for h in scene.holes if is_aligned(snap, scene.screw("screw1"), h)]
            assert catching_hole(snap, scene, "screw1") == (aligned[0] if aligned else None)
            caught += bool(aligned)
    assert 0 < caught < 400 * len(scene.holes)  # both answers were tested


def test_only_screws_are_caught() -> None:
    scene = load_scene(DEMO_SCENE)
    world = SimWorld(scene)
    assert world.catching_hole("driver1") is None
    assert catching_hole(world.snapshot(), scene, "screw1") is None  # on its tray at the start


def test_edits_go_through_the_facade_only() -> None:
    """tooluse.sim.edits changes the world through SimWorld's events: no dartpy, no body builders."""
    path = Path(__file__).resolve().parents[2] / "tooluse" / "sim" / "edits.py"
    imported = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            imported.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            imported.add(node.module)
    # (tooluse.scene.supports: the scene's support surfaces, pure geometry of the scene file)
    assert imported <= {"__future__", "numpy", "tooluse.errors", "tooluse.scene.supports", "tooluse.sim.world"}


def test_set_object_pose_refuses_what_is_not_loose() -> None:
    world = SimWorld(load_scene(DEMO_SCENE))
    with pytest.raises(ToolUseError, match="cannot move 'block1': it is not a loose object"):
        world.set_object_pose("block1", np.eye(4))
    T = world.T_world("screw1").copy()
    T[0, 3] += 0.01
    world.set_object_pose("screw1", T)
    np.testing.assert_array_equal(world.T_world("screw1"), T)
    np.testing.assert_array_equal(world.object_poses(["screw1"])[0], T)  # the cache was told
