"""The strict scene loader: the demo scene's values, and every error class once."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tests.helpers import DEMO_DOMAIN, DEMO_SCENE, DEMO_URDF, write_scene
from tooluse.errors import InputError, SceneError
from tooluse.scene import PLACE_KINDS, Scene, frame_with_z, load_scene


@pytest.fixture(scope="module")
def demo() -> Scene:
    return load_scene(DEMO_SCENE)


# ------------------------------------------------------------------ the demo scene


def test_demo_scene_names(demo: Scene) -> None:
    assert demo.name == "screwdriver"
    assert [s.name for s in demo.screws] == ["screw1"]
    assert [b.name for b in demo.blocks] == ["block1"]
    assert [h.name for h in demo.holes] == ["hole1"]
    assert [t.name for t in demo.tools] == ["driver1"]
    assert [p.name for p in demo.places] == ["tray1", "spot1", "rack1"]
    assert demo.hole("hole1").block == "block1"
    assert demo.goal == "(and (screwed screw1 hole1) (at driver1 rack1) (handempty))"


def test_demo_scene_relative_paths_resolve_against_the_scene_folder(demo: Scene) -> None:
    assert demo.robot.urdf == DEMO_URDF.resolve()
    assert demo.domain == DEMO_DOMAIN.resolve()
    assert demo.robot.tip_link == "tcp"
    assert demo.robot.home_deg == (0.0, 15.0, 0.0, 95.0, 0.0, 70.0, 0.0)


def test_demo_scene_values(demo: Scene) -> None:
    screw = demo.screw("screw1")
    assert (screw.length, screw.radius, screw.head_radius, screw.head_height) == (
        0.016, 0.002, 0.0045, 0.004,
    )
    assert screw.pitch == 0.005 and screw.drive == "hex4" and screw.mass == 0.005
    hole = demo.hole("hole1")
    assert (hole.radius, hole.depth, hole.seated_depth) == (0.002, 0.03, 0.016)
    assert demo.tool("driver1").fits == ("hex4",)
    assert demo.place("rack1").kind == "rack" and demo.place("tray1").kind == "spot"
    assert demo.table.top_z == pytest.approx(0.0, abs=1e-12)
    assert demo.execution.dt == 0.005
    assert demo.execution.lift_height == 0.20
    assert demo.execution.approach_distance == 0.04


def test_pddl_objects_types(demo: Scene) -> None:
    assert demo.pddl_objects() == {
        "screw1": "screw",
        "driver1": "tool",
        "hole1": "hole",
        "tray1": "spot",
        "spot1": "spot",
        "rack1": "rack",
        "table": "surface",
    }


def test_table_is_a_reserved_name(tmp_path) -> None:
    path = write_scene(tmp_path, ('name = "spot1"', 'name = "table"'))
    with pytest.raises(SceneError, match="reserved") as info:
        load_scene(path)
    assert info.value.key == "place[1].name"


def test_hole_frame_z_is_the_axis(demo: Scene) -> None:
    T = demo.hole("hole1").T_block_hole()
    np.testing.assert_allclose(T[:3, 2], [0.0, 0.0, -1.0], atol=1e-15)
    np.testing.assert_allclose(T[:3, 3], [0.0, 0.0, 0.025], atol=1e-15)
    R = T[:3, :3]
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
    assert np.linalg.det(R) == pytest.approx(1.0)


@pytest.mark.parametrize("axis", [(1.0, 2.0, -3.0), (0.95, 0.1, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)])
def test_frame_with_z_is_a_rotation_with_z_along_axis(axis: tuple[float, float, float]) -> None:
    R = frame_with_z(axis)
    np.testing.assert_allclose(R[:, 2], np.array(axis) / np.linalg.norm(axis), atol=1e-12)
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
    assert np.linalg.det(R) == pytest.approx(1.0)


def test_hole_axis_is_normalised(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("axis = [0.0, 0.0, -1.0]", "axis = [0.0, 3.0, -4.0]"))
    hole = load_scene(path).hole("hole1")
    assert hole.axis == pytest.approx((0.0, 0.6, -0.8))
    np.testing.assert_allclose(hole.T_block_hole()[:3, 2], [0.0, 0.6, -0.8], atol=1e-12)


def test_poses_are_matrices(demo: Scene) -> None:
    T = demo.block("block1").pose.matrix()
    np.testing.assert_allclose(T, np.array(
        [[1, 0, 0, 0.45], [0, 1, 0, 0.0], [0, 0, 1, 0.025], [0, 0, 0, 1]]
    ), atol=1e-15)
    # the driver's grip: rpy [180, 0, 0] degrees turns +z down the shaft
    G = demo.tool("driver1").T_tool_grip()
    np.testing.assert_allclose(G[:3, :3], np.diag([1.0, -1.0, -1.0]), atol=1e-12)
    np.testing.assert_allclose(G[:3, 3], [0.0, 0.0, 0.15], atol=1e-15)


def test_rotated_pose_matches_scipy_extrinsic_xyz_degrees(tmp_path: Path) -> None:
    rpy = [10.0, -20.0, 35.0]
    path = write_scene(
        tmp_path,
        ('xyz = [0.40, 0.20, 0.001]     # the tip; the screw stands head up\nrpy = [0.0, 0.0, 0.0]',
         f'xyz = [0.40, 0.20, 0.001]\nrpy = {rpy}'),
    )
    screw = load_scene(path).screw("screw1")
    assert screw.pose.rpy_deg == tuple(rpy)
    T = screw.pose.matrix()
    expected = Rotation.from_euler("xyz", rpy, degrees=True).as_matrix()
    np.testing.assert_allclose(T[:3, :3], expected, atol=1e-12)
    np.testing.assert_allclose(T[:3, 3], [0.40, 0.20, 0.001], atol=1e-15)
    np.testing.assert_allclose(T[3], [0, 0, 0, 1])
    # and it is not the intrinsic (XYZ) reading, which differs for these angles
    intrinsic = Rotation.from_euler("XYZ", rpy, degrees=True).as_matrix()
    assert np.abs(T[:3, :3] - intrinsic).max() > 1e-2


def test_execution_defaults_when_section_absent(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("[execution]", "[ignored_table_renamed]"))
    # the renamed section is an unknown top-level key: prove the section matters
    with pytest.raises(SceneError, match="ignored_table_renamed"):
        load_scene(path)
    text = path.read_text().split("[ignored_table_renamed]")[0]
    path.write_text(text)
    scene = load_scene(path)
    assert scene.execution.dt == 0.005
    assert scene.execution.lift_height == 0.10  # the default, not the demo's 0.20
    assert scene.execution.approach_distance == 0.05


# ------------------------------------------------------------------ errors


def raises_scene_error(path: Path, key: str, match: str) -> SceneError:
    with pytest.raises(SceneError, match=match) as info:
        load_scene(path)
    err = info.value
    assert err.file == str(path)
    assert err.key == key
    assert str(path) in str(err) and key in str(err)
    assert isinstance(err, InputError) and err.exit_code == 2
    return err


def test_malformed_toml(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ('name = "screwdriver"', 'name = "screwdriver'))
    raises_scene_error(path, "<toml>", "not valid TOML")


def test_missing_file(tmp_path: Path) -> None:
    raises_scene_error(tmp_path / "nope.toml", "<file>", "cannot read scene file")


def test_unknown_top_level_key(tmp_path: Path) -> None:
    path = write_scene(tmp_path, prepend='colour = "red"\n')
    err = raises_scene_error(path, "colour", r"unknown key; valid keys: .*goal")
    for valid in ("block", "domain", "execution", "name", "place", "robot", "screw", "table", "tool"):
        assert valid in err.detail


def test_unknown_key_in_screw_lists_valid_keys(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ('mass = 0.005', 'mass = 0.005\nthread = "metric"'))
    raises_scene_error(
        path,
        "screw[0].thread",
        r"unknown key; valid keys: drive, head_height, head_radius, length, mass, name, "
        r"pitch, radius, rpy, xyz$",
    )


def test_unknown_key_in_nested_hole(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("seated_depth = 0.016", "seated_depth = 0.016\n  chamfer = 0.001"))
    raises_scene_error(path, "block[0].hole[0].chamfer", "unknown key; valid keys: axis, depth")


def test_missing_required_key(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("length = 0.016 ", "# no length "))
    raises_scene_error(path, "screw[0].length", "missing required key")


def test_missing_required_table(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("[table]", "[tabel]"))
    raises_scene_error(path, "table", "missing required key")


def test_wrong_type_string_for_number(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("length = 0.016 ", 'length = "abc" '))
    raises_scene_error(path, "screw[0].length", r"expected a number, got 'abc'")


def test_wrong_type_bool_for_number(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("head_height = 0.004", "head_height = true"))
    raises_scene_error(path, "screw[0].head_height", "expected a number, got True")


def test_wrong_vector_length(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("size = [0.08, 0.08, 0.05]", "size = [0.08, 0.08]"))
    raises_scene_error(path, "block[0].size", "expected a list of 3 numbers")


@pytest.mark.parametrize(
    ("old", "new", "key"),
    [
        ("pitch = 0.005 ", "pitch = nan ", "screw[0].pitch"),
        ("head_height = 0.004", "head_height = inf", "screw[0].head_height"),
        ("depth = 0.03", "depth = -inf", "block[0].hole[0].depth"),
        ("dt = 0.005", "dt = nan", "execution.dt"),
    ],
)
def test_non_finite_number(tmp_path: Path, old: str, new: str, key: str) -> None:
    path = write_scene(tmp_path, (old, new))
    raises_scene_error(path, key, "expected a finite number")


def test_non_finite_vector_entry(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("xyz = [0.45, 0.0, 0.025]", "xyz = [0.45, nan, 0.025]"))
    raises_scene_error(path, "block[0].xyz", "expected finite numbers")


def test_non_finite_home_angle(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("home = [0.0, 15.0,", "home = [inf, 15.0,"))
    raises_scene_error(path, "robot.home", "expected a list of finite numbers")


def test_zero_length_hole_axis(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("axis = [0.0, 0.0, -1.0]", "axis = [0.0, 0.0, 0.0]"))
    raises_scene_error(path, "block[0].hole[0].axis", "expected a non-zero axis")


@pytest.mark.parametrize("pitch", ["-0.005", "0.0", "0"])
def test_non_positive_pitch(tmp_path: Path, pitch: str) -> None:
    path = write_scene(tmp_path, ("pitch = 0.005 ", f"pitch = {pitch} "))
    raises_scene_error(path, "screw[0].pitch", "expected a positive number")


@pytest.mark.parametrize(
    ("old", "new", "key"),
    [
        ("size = [0.08, 0.08, 0.05]", "size = [0.08, 0.0, 0.05]", "block[0].size"),
        ("size = [1.0, 1.2, 0.04]", "size = [1.0, 1.2, -0.04]", "table.size"),
        ("size = [0.08, 0.08, 0.12]", "size = [0.0, 0.08, 0.12]", "place[2].size"),
    ],
)
def test_size_with_non_positive_extent(tmp_path: Path, old: str, new: str, key: str) -> None:
    path = write_scene(tmp_path, (old, new))
    raises_scene_error(path, key, "expected three positive extents")


def test_seated_depth_deeper_than_hole(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("seated_depth = 0.016", "seated_depth = 0.031"))
    raises_scene_error(path, "block[0].hole[0].seated_depth", "deeper than the hole's depth 0.03")


def test_seated_depth_equal_to_depth_is_accepted(tmp_path: Path) -> None:
    # a screw as long as the hole is deep, seated at the bottom
    path = write_scene(tmp_path, ("seated_depth = 0.016", "seated_depth = 0.03"),
                       ("length = 0.016 ", "length = 0.03 "))
    assert load_scene(path).hole("hole1").seated_depth == 0.03


def test_head_not_wider_than_shaft(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("head_radius = 0.0045", "head_radius = 0.002"))
    raises_scene_error(path, "screw[0].head_radius", "must exceed radius 0.002")


def test_duplicate_name_same_kind(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ('name = "spot1"', 'name = "tray1"'))
    raises_scene_error(path, "place[1].name", "name 'tray1' is already used by a place")


def test_duplicate_name_across_kinds(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ('name = "driver1"', 'name = "screw1"'))
    raises_scene_error(path, "tool[0].name", "name 'screw1' is already used by a screw")


def test_duplicate_hole_name_names_the_hole_key(tmp_path: Path) -> None:
    # The offending key is the hole's own key in the file: block[0].hole[0].name
    # (there is no top-level [[hole]] array a "hole[0].name" could refer to).
    path = write_scene(tmp_path, ('name = "hole1"', 'name = "screw1"'))
    raises_scene_error(path, "block[0].hole[0].name", "name 'screw1' is already used by a screw")


def test_tool_fits_unknown_drive(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ('fits = ["hex4"]', 'fits = ["hex4", "torx8"]'))
    raises_scene_error(
        path, "tool[0].fits", r"no screw has drive 'torx8'; screw drives in this scene: hex4$"
    )


def test_unknown_place_kind_lists_kinds(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ('kind = "rack"', 'kind = "shelf"'))
    raises_scene_error(
        path, "place[2].kind", r"unknown place kind 'shelf'; valid choices: rack, spot$"
    )
    assert PLACE_KINDS == ("spot", "rack")


def test_missing_urdf_file(tmp_path: Path) -> None:
    path = write_scene(tmp_path, (f'urdf = "{DEMO_URDF.as_posix()}"', 'urdf = "robots/none.urdf"'))
    err = raises_scene_error(path, "robot.urdf", "robot model file not found")
    # resolved against the scene's folder (tmp_path), and the full path is echoed
    assert str((tmp_path / "robots" / "none.urdf").resolve()) in err.detail


def test_missing_domain_file(tmp_path: Path) -> None:
    path = write_scene(
        tmp_path, (f'domain = "{DEMO_DOMAIN.as_posix()}"', 'domain = "../domain/tooluse.pddl"')
    )
    err = raises_scene_error(path, "domain", "PDDL domain file not found")
    assert str((tmp_path.parent / "domain" / "tooluse.pddl").resolve()) in err.detail


def test_dt_too_coarse(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("dt = 0.005", "dt = 0.051"))
    raises_scene_error(path, "execution.dt", "too coarse; use at most 0.05 s")


def test_dt_at_limit_is_accepted(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ("dt = 0.005", "dt = 0.05"))
    assert load_scene(path).execution.dt == 0.05


def test_unchanged_copy_loads_like_the_demo(tmp_path: Path, demo: Scene) -> None:
    copy = load_scene(write_scene(tmp_path))
    assert copy.screws == demo.screws and copy.blocks == demo.blocks
    assert copy.tools == demo.tools and copy.places == demo.places
    assert copy.execution == demo.execution and copy.robot == demo.robot
    assert math.isclose(copy.table.top_z, demo.table.top_z)


def test_huge_scene_file_is_refused_before_parsing(tmp_path) -> None:
    from tooluse.scene.loader import MAX_SCENE_BYTES

    big = tmp_path / "big.toml"
    big.write_text("# " + "x" * MAX_SCENE_BYTES + "\n")
    with pytest.raises(SceneError, match="limit"):
        load_scene(big)


def test_binary_scene_file_is_a_scene_error(tmp_path) -> None:
    bad = tmp_path / "bin.toml"
    bad.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(SceneError, match="UTF-8"):
        load_scene(bad)
