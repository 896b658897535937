"""Perception: hand-built snapshots at and just beyond every documented tolerance."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tests.helpers import DEMO_SCENE
from tooluse.perception import (
    ALIGN_ANGLE_TOL,
    ALIGN_RADIAL_TOL,
    ENGAGE_ANGLE_TOL,
    ENGAGE_DIST_TOL,
    ENTRY_MIN_DEPTH,
    SEATED_TOL,
    Snapshot,
    T_world_hole,
    is_aligned,
    perceive,
    screw_alignment,
    screw_depth,
    tool_engagement,
)
from tooluse.scene import PlaceSpec, Scene, load_scene

INSIDE, OUTSIDE = 0.9, 1.1  # fractions of a tolerance


@pytest.fixture(scope="module")
def scene() -> Scene:
    return load_scene(DEMO_SCENE)


def pose(p=(0.0, 0.0, 0.0), R: np.ndarray | None = None) -> np.ndarray:
    T = np.eye(4)
    if R is not None:
        T[:3, :3] = R
    T[:3, 3] = p
    return T


def rot_x(angle: float) -> np.ndarray:
    return Rotation.from_rotvec([angle, 0.0, 0.0]).as_matrix()


def initial_poses(scene: Scene) -> dict[str, np.ndarray]:
    return {s.name: s.pose.matrix() for s in scene.screws} | {t.name: t.pose.matrix() for t in scene.tools}


def snap(scene: Scene, held: str | None = None, **poses: np.ndarray) -> Snapshot:
    """The demo's initial layout with some object poses overridden."""
    return Snapshot(
        time=0.0,
        poses=initial_poses(scene) | poses,
        blocks={b.name: b.pose.matrix() for b in scene.blocks},
        T_world_tcp=np.eye(4),
        held=held,
    )


def hole_entry_and_axis(scene: Scene) -> tuple[np.ndarray, np.ndarray]:
    T = snap(scene).blocks["block1"] @ scene.hole("hole1").T_block_hole()
    return T[:3, 3], T[:3, 2]


def screw_in_hole(scene: Scene, depth: float, radial: float = 0.0, tilt: float = 0.0) -> np.ndarray:
    """screw1 upright (head up) with its tip ``depth`` below hole1's entry.

    ``radial`` shifts the tip along world x (perpendicular to the axis); ``tilt``
    turns the screw about world x through its tip.
    """
    entry, axis = hole_entry_and_axis(scene)
    return pose(entry + depth * axis + np.array([radial, 0.0, 0.0]), rot_x(tilt))


def tool_on_head(scene: Scene, screw_T: np.ndarray, offset=(0.0, 0.0, 0.0), tilt: float = 0.0) -> np.ndarray:
    """driver1 upright with its tip on screw1's head socket (+ offset), tilted about x."""
    head = screw_T @ scene.screw("screw1").T_screw_head()
    return pose(head[:3, 3] + np.array(offset), head[:3, :3] @ rot_x(tilt))


# ------------------------------------------------------------------ geometry helpers


def test_hole_frame_in_world(scene: Scene) -> None:
    T = T_world_hole(snap(scene), scene.hole("hole1"))
    np.testing.assert_allclose(T[:3, 3], [0.45, 0.0, 0.05], atol=1e-15)
    np.testing.assert_allclose(T[:3, 2], [0.0, 0.0, -1.0], atol=1e-15)


def test_alignment_measures(scene: Scene) -> None:
    screw, hole = scene.screw("screw1"), scene.hole("hole1")
    s = snap(scene, screw1=screw_in_hole(scene, 0.004, radial=0.0003, tilt=0.01))
    angle, radial, depth = screw_alignment(s, screw, hole)
    assert angle == pytest.approx(0.01, abs=1e-12)
    assert radial == pytest.approx(0.0003, abs=1e-12)
    assert depth == pytest.approx(0.004, abs=1e-12)
    assert screw_depth(s, screw, hole) == pytest.approx(0.004, abs=1e-12)


def test_engagement_measures(scene: Scene) -> None:
    S = screw_in_hole(scene, 0.004)
    s = snap(scene, screw1=S, driver1=tool_on_head(scene, S, offset=(0.0, 3e-4, 4e-4), tilt=0.02))
    dist, angle = tool_engagement(s, scene.tool("driver1"), scene.screw("screw1"))
    assert dist == pytest.approx(5e-4, abs=1e-12)
    assert angle == pytest.approx(0.02, abs=1e-9)


# ------------------------------------------------------------------ the initial layout


def test_initial_layout_facts(scene: Scene) -> None:
    assert perceive(snap(scene), scene) == {
        ("at", "driver1", "rack1"),
        ("clear", "spot1"),
        ("clear", "table"),
        ("at", "screw1", "tray1"),
        ("fits", "driver1", "screw1"),
        ("handempty",),
    }


# ------------------------------------------------------------------ aligned / occupied


def aligned_facts(scene: Scene, **kw: float) -> frozenset:
    return perceive(snap(scene, screw1=screw_in_hole(scene, **kw)), scene)


@pytest.mark.parametrize(("frac", "expected"), [(INSIDE, True), (OUTSIDE, False)])
def test_aligned_angle_tolerance(scene: Scene, frac: float, expected: bool) -> None:
    facts = aligned_facts(scene, depth=0.004, tilt=frac * ALIGN_ANGLE_TOL)
    assert (("aligned", "screw1", "hole1") in facts) is expected
    assert (("occupied", "hole1") in facts) is expected


@pytest.mark.parametrize("sign", [1.0, -1.0])
@pytest.mark.parametrize(("frac", "expected"), [(INSIDE, True), (OUTSIDE, False)])
def test_aligned_radial_tolerance(scene: Scene, frac: float, expected: bool, sign: float) -> None:
    facts = aligned_facts(scene, depth=0.004, radial=sign * frac * ALIGN_RADIAL_TOL)
    assert (("aligned", "screw1", "hole1") in facts) is expected
    assert (("occupied", "hole1") in facts) is expected


@pytest.mark.parametrize(("frac", "expected"), [(OUTSIDE, True), (INSIDE, False)])
def test_aligned_needs_entry_min_depth(scene: Scene, frac: float, expected: bool) -> None:
    facts = aligned_facts(scene, depth=frac * ENTRY_MIN_DEPTH)
    assert (("aligned", "screw1", "hole1") in facts) is expected


def test_not_aligned_above_the_entry(scene: Scene) -> None:
    facts = aligned_facts(scene, depth=-0.002)
    assert ("aligned", "screw1", "hole1") not in facts
    assert ("occupied", "hole1") not in facts


@pytest.mark.parametrize(("frac", "expected"), [(INSIDE, True), (OUTSIDE, False)])
def test_aligned_not_past_the_bottom(scene: Scene, frac: float, expected: bool) -> None:
    hole = scene.hole("hole1")
    facts = aligned_facts(scene, depth=hole.depth + frac * SEATED_TOL)
    assert (("aligned", "screw1", "hole1") in facts) is expected


def test_upside_down_screw_is_not_aligned(scene: Scene) -> None:
    facts = aligned_facts(scene, depth=0.004, tilt=math.pi)
    assert ("aligned", "screw1", "hole1") not in facts


def test_is_aligned_agrees_with_perceive(scene: Scene) -> None:
    screw, hole = scene.screw("screw1"), scene.hole("hole1")
    for tilt in (0.0, 0.5 * ALIGN_ANGLE_TOL, 2 * ALIGN_ANGLE_TOL):
        s = snap(scene, screw1=screw_in_hole(scene, 0.003, tilt=tilt))
        assert is_aligned(s, screw, hole) == (("aligned", "screw1", "hole1") in perceive(s, scene))


# ------------------------------------------------------------------ screwed


@pytest.mark.parametrize(("frac", "expected"), [(INSIDE, True), (OUTSIDE, False)])
def test_screwed_seated_tolerance(scene: Scene, frac: float, expected: bool) -> None:
    hole = scene.hole("hole1")
    facts = aligned_facts(scene, depth=hole.seated_depth - frac * SEATED_TOL)
    assert ("aligned", "screw1", "hole1") in facts  # aligned either way
    assert (("screwed", "screw1", "hole1") in facts) is expected


def test_screwed_deeper_than_seated(scene: Scene) -> None:
    hole = scene.hole("hole1")
    facts = aligned_facts(scene, depth=hole.seated_depth + 0.002)
    assert ("screwed", "screw1", "hole1") in facts


def test_screwed_requires_aligned(scene: Scene) -> None:
    hole = scene.hole("hole1")
    facts = aligned_facts(scene, depth=hole.seated_depth, radial=OUTSIDE * ALIGN_RADIAL_TOL)
    assert ("aligned", "screw1", "hole1") not in facts
    assert ("screwed", "screw1", "hole1") not in facts


# ------------------------------------------------------------------ engaged / in-use


def engaged_facts(scene: Scene, **kw) -> frozenset:  # type: ignore[no-untyped-def]
    S = screw_in_hole(scene, 0.004)
    return perceive(snap(scene, screw1=S, driver1=tool_on_head(scene, S, **kw)), scene)


@pytest.mark.parametrize(
    "direction", [(1.0, 0.0, 0.0), (0.0, 0.0, 1.0), (0.0, 0.6, -0.8)]
)
@pytest.mark.parametrize(("frac", "expected"), [(INSIDE, True), (OUTSIDE, False)])
def test_engaged_distance_tolerance(scene: Scene, frac: float, expected: bool, direction) -> None:  # type: ignore[no-untyped-def]
    offset = frac * ENGAGE_DIST_TOL * np.array(direction)
    facts = engaged_facts(scene, offset=tuple(offset))
    assert (("engaged", "driver1", "screw1") in facts) is expected
    assert (("in-use", "driver1") in facts) is expected


@pytest.mark.parametrize(("frac", "expected"), [(INSIDE, True), (OUTSIDE, False)])
def test_engaged_angle_tolerance(scene: Scene, frac: float, expected: bool) -> None:
    facts = engaged_facts(scene, tilt=frac * ENGAGE_ANGLE_TOL)
    assert (("engaged", "driver1", "screw1") in facts) is expected
    assert (("in-use", "driver1") in facts) is expected


def test_engaged_upside_down_tool_is_not_engaged(scene: Scene) -> None:
    assert ("engaged", "driver1", "screw1") not in engaged_facts(scene, tilt=math.pi)


def test_engaged_tool_is_not_at_a_place(scene: Scene) -> None:
    # the tool sits on the screw head in the block, outside every named region:
    # only the table surface holds it
    facts = engaged_facts(scene)
    assert {f[2] for f in facts if f[0] == "at" and f[1] == "driver1"} <= {"table"}


# ------------------------------------------------------------------ at / regions


@pytest.mark.parametrize("axis", [0, 1, 2])
@pytest.mark.parametrize(("frac", "expected"), [(0.99, True), (1.01, False)])
def test_at_region_boundary(scene: Scene, axis: int, frac: float, expected: bool) -> None:
    rack = scene.place("rack1")
    p = np.array(rack.center)
    p[axis] += frac * rack.size[axis] / 2
    facts = perceive(snap(scene, driver1=pose(p)), scene)
    assert (("at", "driver1", "rack1") in facts) is expected
    p[axis] = rack.center[axis] - frac * rack.size[axis] / 2
    facts = perceive(snap(scene, driver1=pose(p)), scene)
    assert (("at", "driver1", "rack1") in facts) is expected


def test_at_uses_the_object_frame_origin(scene: Scene) -> None:
    # a tool lying on its side: its tip in tray1, the handle far outside it
    T = pose(scene.place("tray1").center, rot_x(math.pi / 2))
    facts = perceive(snap(scene, driver1=T), scene)
    assert ("at", "driver1", "tray1") in facts
    assert ("at", "driver1", "rack1") not in facts


def test_object_in_two_overlapping_regions_is_at_both(scene: Scene) -> None:
    tray = scene.place("tray1")
    bigger = PlaceSpec("bin1", "spot", tray.center, (0.5, 0.5, 0.5))
    sc = dataclasses.replace(scene, places=scene.places + (bigger,))
    facts = perceive(snap(sc), sc)
    assert {("at", "screw1", "tray1"), ("at", "screw1", "bin1")} <= facts


def test_held_object_is_not_at_anywhere(scene: Scene) -> None:
    facts = perceive(snap(scene, held="screw1"), scene)  # still inside tray1's box
    assert ("holding", "screw1") in facts
    assert ("handempty",) not in facts
    assert not any(f[0] == "at" and f[1] == "screw1" for f in facts)
    assert ("at", "driver1", "rack1") in facts


def test_handempty_vs_holding(scene: Scene) -> None:
    empty = perceive(snap(scene), scene)
    assert ("handempty",) in empty
    assert not any(f[0] == "holding" for f in empty)
    held = perceive(snap(scene, held="driver1"), scene)
    assert ("holding", "driver1") in held
    assert ("handempty",) not in held
    assert not any(f[0] == "holding" and f[1] != "driver1" for f in held)


def test_screw_in_hole_is_not_at_a_place(scene: Scene) -> None:
    # a region around the block: the screw's tip lies inside it in both cases below
    block = scene.block("block1")
    bench = PlaceSpec("bench1", "spot", block.pose.xyz, (0.2, 0.2, 0.2))
    sc = dataclasses.replace(scene, places=scene.places + (bench,))
    in_hole = perceive(snap(sc, screw1=screw_in_hole(sc, 0.004)), sc)
    assert ("aligned", "screw1", "hole1") in in_hole
    assert ("at", "screw1", "bench1") not in in_hole
    off_axis = perceive(snap(sc, screw1=screw_in_hole(sc, 0.004, radial=0.003)), sc)
    assert ("aligned", "screw1", "hole1") not in off_axis
    assert ("at", "screw1", "bench1") in off_axis


def test_held_screw_in_hole_is_inserted(scene: Scene) -> None:
    facts = perceive(snap(scene, held="screw1", screw1=screw_in_hole(scene, 0.002)), scene)
    assert {("holding", "screw1"), ("aligned", "screw1", "hole1"), ("inserted", "screw1")} <= facts
    released = perceive(snap(scene, screw1=screw_in_hole(scene, 0.002)), scene)
    assert ("inserted", "screw1") not in released
    assert ("aligned", "screw1", "hole1") in released


# ------------------------------------------------------------------ fits


def test_fits_from_drives(scene: Scene) -> None:
    assert ("fits", "driver1", "screw1") in perceive(snap(scene), scene)
    tool = dataclasses.replace(scene.tool("driver1"), fits=("torx8",))
    other = dataclasses.replace(scene, tools=(tool,))
    assert not any(f[0] == "fits" for f in perceive(snap(other), other))


def test_fits_is_static(scene: Scene) -> None:
    # fits holds wherever the objects are, held or not
    facts = perceive(snap(scene, held="driver1", driver1=pose((2.0, 2.0, 2.0))), scene)
    assert ("fits", "driver1", "screw1") in facts


def test_fits_per_screw(scene: Scene) -> None:
    screw2 = dataclasses.replace(scene.screw("screw1"), name="screw2", drive="torx8")
    sc = dataclasses.replace(scene, screws=scene.screws + (screw2,))
    facts = perceive(snap(sc, screw2=pose((0.0, 0.5, 0.001))), sc)
    assert ("fits", "driver1", "screw1") in facts
    assert ("fits", "driver1", "screw2") not in facts


# ------------------------------------------------------------------ the real world


def test_perceive_real_sim_world(scene: Scene) -> None:
    from tooluse.sim import SimWorld

    world = SimWorld(scene)
    assert perceive(world.snapshot(), scene) == {
        ("at", "driver1", "rack1"),
        ("clear", "spot1"),
        ("clear", "table"),
        ("at", "screw1", "tray1"),
        ("fits", "driver1", "screw1"),
        ("handempty",),
    }


def test_clear_places_and_obstacles(scene: Scene) -> None:
    base = perceive(snap(scene), scene)
    assert ("clear", "spot1") in base
    assert ("clear", "tray1") not in base and ("clear", "rack1") not in base  # objects in them
    spot = scene.place("spot1")
    blocked = Snapshot(
        time=0.0,
        poses=snap(scene).poses,
        blocks=snap(scene).blocks,
        T_world_tcp=np.eye(4),
        held=None,
        obstacles={"box": np.array(spot.center)},
    )
    assert ("clear", "spot1") not in perceive(blocked, scene)


def test_loose_object_outside_every_place_is_at_the_table(scene: Scene) -> None:
    T = np.eye(4)
    T[:3, 3] = [0.20, -0.35, scene.table.top_z + 0.001]  # on the table, in no named region
    facts = perceive(snap(scene, screw1=T), scene)
    assert ("at", "screw1", "table") in facts
    T[2, 3] = -0.7  # on the floor
    assert not any(f[0] == "at" and f[1] == "screw1" for f in perceive(snap(scene, screw1=T), scene))
