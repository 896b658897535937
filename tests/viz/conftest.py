"""One demo run for all viz tests (about 3 s): its folder holds report.json and trajectory.npz."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

os.environ.setdefault("MPLBACKEND", "Agg")

from tests.helpers import DEMO_SCENE  # noqa: E402


@pytest.fixture(scope="session")
def demo_scene():  # type: ignore[no-untyped-def]
    from tooluse.scene import load_scene

    return load_scene(DEMO_SCENE)


@pytest.fixture(scope="session")
def demo_run_dir(tmp_path_factory, demo_scene) -> Path:  # type: ignore[no-untyped-def]
    from tooluse.execution import run_scene

    out = tmp_path_factory.mktemp("demo_run")
    report = run_scene(demo_scene, None, out)
    assert report.success
    return out


@pytest.fixture(scope="session")
def demo_run(demo_run_dir):  # type: ignore[no-untyped-def]
    from tooluse.sim.viewer.run_data import load_run

    return load_run(demo_run_dir)


@pytest.fixture(scope="session")
def demo_plan(demo_scene):  # type: ignore[no-untyped-def]
    from tooluse.execution import plan_scene

    return plan_scene(demo_scene)
