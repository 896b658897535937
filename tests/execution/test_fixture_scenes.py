"""The demo with the rack on a stand ([[fixture]]), end to end on both arms, kinematic and physics."""

from __future__ import annotations

import pytest

from tests.execution.test_end_to_end import EXPECTED_PLAN
from tests.helpers import ROOT
from tooluse.execution import run_scene
from tooluse.execution.executor import RunOptions
from tooluse.scene import load_scene

SCENES = {"lwa4d": ROOT / "worlds" / "rack_on_stand.toml", "panda": ROOT / "worlds" / "rack_on_stand_panda.toml"}


@pytest.mark.parametrize("physics", [False, True], ids=["kinematic", "physics"])
@pytest.mark.parametrize("arm", sorted(SCENES))
def test_the_rack_on_a_stand_task_succeeds_and_the_tool_is_back_on_the_stand(tmp_path, arm: str,
                                                                               physics: bool) -> None:
    scene = load_scene(SCENES[arm])
    report = run_scene(scene, out_dir=tmp_path, options=RunOptions(physics=physics))
    assert report.success, report.error
    assert report.plan == EXPECTED_PLAN
    assert report.metrics.collisions == 0
    stand = scene.fixture("stand1")
    top = stand.pose.xyz[2] + stand.size[2] / 2
    assert report.objects["driver1"]["position"][2] == pytest.approx(top + 1e-3, abs=1e-3)  # on the stand
    assert "(at driver1 rack1)" in report.final_facts
