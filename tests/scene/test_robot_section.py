"""The scene's [robot] section: any URDF arm, package:// URDFs from installed packages."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.helpers import ROOT, write_scene
from tooluse.errors import SceneError
from tooluse.scene import load_scene
from tooluse.scene.packages import find_package_dir

PANDA = ROOT / "worlds" / "screwdriver_panda.toml"


def test_panda_scene_reads_the_urdf_from_the_installed_package() -> None:
    scene = load_scene(PANDA)
    erd = find_package_dir("example-robot-data")
    assert scene.robot.urdf == Path(erd) / "robots/panda_description/urdf/panda_collision.urdf"
    assert scene.robot.urdf.is_file()
    assert dict(scene.robot.package_dirs) == {"example-robot-data": erd}
    assert scene.robot.tip_link == "panda_hand_tcp" and scene.robot.base_link == "panda_link0"
    assert scene.robot.locked_joints == ("panda_finger_joint1", "panda_finger_joint2")
    assert len(scene.robot.home_deg) == 7


def test_unknown_package_is_a_scene_error(tmp_path: Path) -> None:
    path = write_scene(tmp_path, ('urdf = "', 'urdf = "package://no-such-package-xyz/robot.urdf" #'))
    with pytest.raises(SceneError, match=r"robot.urdf.*package 'no-such-package-xyz' is not installed"):
        load_scene(path)


def test_missing_package_dir_is_a_scene_error(tmp_path: Path) -> None:
    path = write_scene(tmp_path, append='\n[robot.package_dirs]\nmeshes = "no/such/dir"\n')
    with pytest.raises(SceneError, match=r"package directory not found"):
        load_scene(path)


def test_find_package_dir_explains_where_it_looked() -> None:
    with pytest.raises(LookupError, match="install it with pip or map it"):
        find_package_dir("no-such-package-xyz")
