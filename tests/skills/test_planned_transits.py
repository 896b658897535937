"""Transits planned around obstacles in real DART runs (skills and executor, not only the planner)."""

from __future__ import annotations

import logging
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.skills.conftest import WORLDS, prepared
from tooluse.errors import LineCollision, NoTransitPath
from tooluse.execution import control_params, run_scene
from tooluse.scene import load_scene
from tooluse.sim import SimWorld
from tooluse.skills import SKILLS, MotionStats, SkillContext
from tooluse.skills import moves, transits

POST = WORLDS / "post_between.toml"


@pytest.mark.slow
def test_a_run_plans_the_transit_around_the_post_and_succeeds(tmp_path: Path) -> None:
    report = run_scene(load_scene(POST), out_dir=tmp_path)
    assert report.success and report.metrics.collisions == 0 and not report.replans
    insert = next(s for s in report.steps if s.action.startswith("(insert"))
    (transit,) = insert.transits
    assert transit.planner == "OMPL RRTConnect" and transit.waypoints >= 3 and transit.goals >= 2
    assert transit.planning_time_s > 0 and transit.length_rad >= transit.planned_length_rad - 1e-3
    # the post stands where the straight joint path would have gone: a planned transit
    # is never the straight segment, and each is recorded
    assert all(t.planner != "lift / cross / lower" for s in report.steps for t in s.transits)


def test_without_the_planner_the_transit_hits_the_post(monkeypatch) -> None:
    """What the transit did before it was planned: lift, cross and lower would run the hand into the
    post (its line's dry run finds the contact before the arm moves)."""

    def no_plan(*args, **kwargs):  # type: ignore[no-untyped-def]
        raise NoTransitPath("OMPL RRTConnect", "switched off for this test", 1.0)

    ctx = prepared("insert", POST)
    monkeypatch.setattr(transits, "plan_transit", no_plan)  # OMPL finds nothing
    with pytest.raises(LineCollision, match="post1"):  # found by the fallback's line dry run
        SKILLS["insert"](ctx, "screw1", "hole1")
    assert [t.planner for t in ctx.stats.transits] == []  # the transit did not finish


def test_the_planned_transit_stays_clear_of_the_post_with_the_held_screw() -> None:
    """Every executed configuration of the transit, checked again on the kinematic copy with
    the held screw: none touches anything, and the arm went around the post, not through it."""
    ctx = prepared("insert", POST)
    spec = ctx.scene.hole("hole1")
    T_hole = ctx.world.T_world(spec.block) @ spec.T_block_hole()
    T_goal = moves.offset_along_z(moves.best_about_z(ctx.arm.forward(ctx.q()), T_hole),
                                  -ctx.scene.execution.approach_distance)
    qs: list[np.ndarray] = [ctx.q().copy()]
    inner = ctx.on_step

    def record() -> None:
        qs.append(ctx.q().copy())
        inner()

    ctx.on_step = record
    straight = np.linspace(0.0, 1.0, 200)[:, None]
    record_ = transits.joint_transit(ctx, T_goal)
    assert record_ is not None and record_.planner == "OMPL RRTConnect"
    assert ctx.world.held == "screw1" and len(qs) > 100
    assert ctx.world.path_collision(np.array(qs)) is None
    # and the arm and hand kept the padding (less the tracking's last 1 mm) from the post;
    # only pairs within it at the ends are exempt, and the post is not among them
    near = transits.within_padding(ctx, [qs[0], qs[-1]], frozenset(), transits.TRANSIT_PADDING)
    assert not any("post1" in pair for pair in near)
    assert ctx.world.path_collision(np.array(qs), frozenset(), transits.TRANSIT_PADDING - 1e-3, near) is None
    # the straight joint segment between the same ends is not free (the post is in the way)
    q0, q1 = qs[0], qs[-1]
    assert ctx.world.path_collision(q0 + straight * (q1 - q0)) is not None


@pytest.mark.slow
def test_tooluse_run_keeps_stderr_clean_of_ompl_and_nanobind(tmp_path: Path) -> None:
    out = subprocess.run(
        [sys.executable, "-m", "tooluse", "run", str(POST), "--out", str(tmp_path / "run")],
        capture_output=True, text=True, timeout=600,
    )
    assert out.returncode == 0, out.stderr
    for noise in ("nanobind", "leaked", "OMPL", "Info:", "Warning:", "RRTConnect"):
        assert noise not in out.stderr, noise
    # stderr holds the progress lines only (the refinement's, then one per action)
    lines = out.stderr.strip().splitlines()
    assert lines and all(line.startswith("[") and ("/8] (" in line or "/8] refined " in line)
                         for line in lines), out.stderr


def test_a_planned_path_refused_for_a_contact_between_its_states_is_planned_again(caplog) -> None:
    """In the clutter scene, once screw3 is moved away and screw1 inserted, the grasp-tool
    transit's first OMPL path touches the screwdriver between its checked states (the open
    fingers pass over the handle near the goal): the fine check refuses it, and the planner
    runs again with another seed instead of falling back to lift / cross / lower (whose
    crossing line would touch the handle) or repeating the same path."""
    scene = load_scene(WORLDS / "clutter.toml")
    ctx = SkillContext(SimWorld(scene), scene, control_params(scene))
    for action in [("pick", "screw3", "table"), ("place", "screw3", "spot1"), ("pick", "screw1", "tray1"),
                   ("insert", "screw1", "hole1"), ("release", "screw1", "hole1")]:
        SKILLS[action[0]](ctx, *action[1:])
    ctx.stats = MotionStats()
    with caplog.at_level(logging.INFO, logger="tooluse.skills.transits"):
        SKILLS["grasp-tool"](ctx, "driver1", "rack1")
    assert "unpadded transit touches between its checked states" in caplog.text
    (transit,) = ctx.stats.transits
    assert transit.planner == "OMPL RRTConnect"
    assert ctx.world.held == "driver1" and ctx.world.collisions_now() == []


def _clutter_sample(index: int, actions: list[tuple[str, ...]]) -> SkillContext:
    """Scene ``index`` of the LWA-4D clutter bench (worlds/batch_clutter.toml, seed 0) on a
    kinematic fork, with ``actions`` run as refinement runs them."""
    from tooluse.batch.sampling import build_scene, draw_sample
    from tooluse.batch.spec import load_spec

    scene = build_scene(draw_sample(load_spec(WORLDS / "batch_clutter.toml"), 0, index))
    ctx = SkillContext(SimWorld(scene).fork(), scene, control_params(scene))
    for action in actions:
        ctx.world.update_controlled_frame()
        SKILLS[action[0]](ctx, *action[1:])
    ctx.stats = MotionStats()
    ctx.world.update_controlled_frame()
    return ctx


def test_a_transit_carrying_the_tool_is_fine_checked_where_the_padding_does_not_reach() -> None:
    """Clutter scene 4: the engage transit's padded OMPL path keeps the arm and hand a padding
    away from clutter_box2, but the padding does not grow the held screwdriver, whose shaft
    grazes the box between the path's checked states. The plan is fine-checked like an
    unpadded one, refused, planned again, and the engage goes through with no contact (a
    collision would stop the step)."""
    ctx = _clutter_sample(4, [("pick", "screw1", "tray1"), ("insert", "screw1", "hole1"),
                              ("release", "screw1", "hole1"), ("grasp-tool", "driver1", "rack1")])
    assert any(f.name == "clutter_box2" for f in ctx.scene.fixtures)
    SKILLS["engage"](ctx, "driver1", "screw1", "hole1")
    (transit,) = ctx.stats.transits
    assert transit.planner == "OMPL RRTConnect"
    assert ctx.world.collisions_now(ctx.world.expand_allowed([("driver1", "screw1")])) == []


def test_a_straight_joint_transit_is_checked_at_its_control_steps() -> None:
    """Clutter scene 102: the straight joint segment into the insert's approach pose is free at
    the coarse checks (0.01 rad apart), but the held screw grazes clutter_box2 within one
    control step of it (27 µm deep, free half a step either side). The joint move's own steps,
    dry-run on the copy, find it, so the transit is planned instead and the insert goes
    through with no contact."""
    ctx = _clutter_sample(102, [("pick", "screw1", "tray1")])
    SKILLS["insert"](ctx, "screw1", "hole1")
    (transit,) = ctx.stats.transits
    assert transit.planner == "OMPL RRTConnect"
    assert ctx.world.collisions_now(ctx.world.expand_allowed([("screw1", "block1")])) == []


def test_a_planned_transit_is_checked_at_its_control_steps() -> None:
    """Clutter scene 35: the grasp-tool transit's OMPL path ends next to the handle (within the
    padding, so it is fine-checked), is free at the fine check's states, and still puts
    gripper_finger_left 22 µm into driver1 at one control step of the time law. The path is
    dry-run at the control steps too, refused, planned again, and the grasp goes through."""
    ctx = _clutter_sample(35, [("pick", "screw1", "tray1"), ("insert", "screw1", "hole1"),
                               ("release", "screw1", "hole1")])
    SKILLS["grasp-tool"](ctx, "driver1", "rack1")
    (transit,) = ctx.stats.transits
    assert transit.planner == "OMPL RRTConnect"
    assert ctx.world.held == "driver1"
