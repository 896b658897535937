"""Shared moves on both arms: dry-run lines, joint-space transits, the kinematic copy."""

from __future__ import annotations

import numpy as np
import pytest

from tooluse.errors import UnreachablePose
from tooluse.geometry import orientation_error, position_error
from tooluse.skills.moves import dry_run_line, move_line
from tooluse.skills.transits import joint_transit
from tooluse.motion import LinePath


def test_a_line_out_of_reach_fails_in_the_dry_run_before_the_arm_moves(prepare) -> None:
    ctx = prepare("pick")
    q0, t0 = ctx.q().copy(), ctx.world.time
    T = ctx.arm.forward(q0).copy()
    T[0, 3] += 2.0  # 2 m further out: no arm reaches that
    with pytest.raises(UnreachablePose):
        move_line(ctx, T)
    np.testing.assert_array_equal(ctx.q(), q0)  # the executing arm did not move
    assert ctx.world.time == t0


def test_a_feasible_line_passes_the_dry_run_and_leaves_the_arm_alone(prepare) -> None:
    ctx = prepare("pick")
    q0 = ctx.q().copy()
    T = ctx.arm.forward(q0).copy()
    T[2, 3] += 0.03
    assert dry_run_line(ctx, LinePath(ctx.arm.forward(q0), T, 0.1, 0.5)) is None  # plain line
    np.testing.assert_array_equal(ctx.q(), q0)


def test_a_line_the_plain_method_strays_from_is_planned_and_followed(prepare, monkeypatch,
                                                                     caplog) -> None:
    import logging

    from tooluse.skills import moves

    monkeypatch.setattr(moves, "LINE_DEVIATION_LIMIT", -1.0)  # every plain line "strays"
    ctx = prepare("pick")
    q0 = ctx.q().copy()
    T0 = ctx.arm.forward(q0).copy()
    T = T0.copy()
    T[:3, 3] += [0.04, -0.03, 0.05]
    with caplog.at_level(logging.INFO, logger="tooluse.skills.moves"):
        result = move_line(ctx, T)
    assert "following a planned joint chain" in caplog.text
    T_now = ctx.arm.forward(ctx.q())
    assert position_error(T_now, T) <= ctx.params.position_tolerance
    assert orientation_error(T_now, T) <= ctx.params.orientation_tolerance
    assert result.max_path_deviation_m <= 2e-3
    q = ctx.q()
    assert np.all(q >= ctx.arm.lower - 1e-9) and np.all(q <= ctx.arm.upper + 1e-9)


def test_joint_transit_reaches_the_goal_without_collisions(prepare) -> None:
    ctx = prepare("pick")
    scene = ctx.scene
    T = ctx.arm.forward(ctx.q()).copy()
    place = scene.place("spot1")
    T[:3, 3] = [place.center[0], place.center[1], scene.table.top_z + 0.15]
    assert joint_transit(ctx, T)
    T_now = ctx.arm.forward(ctx.q())
    assert position_error(T_now, T) <= ctx.params.position_tolerance
    assert orientation_error(T_now, T) <= ctx.params.orientation_tolerance
    q = ctx.q()
    assert np.all(q >= ctx.arm.lower - 1e-9) and np.all(q <= ctx.arm.upper + 1e-9)


def test_transit_into_the_table_is_refused_by_the_collision_check(prepare) -> None:
    """A goal below the table top: goal selection may find it, the dry run rejects the path."""
    ctx = prepare("pick")
    T = ctx.arm.forward(ctx.q()).copy()
    T[2, 3] = ctx.scene.table.top_z - 0.05
    q0 = ctx.q().copy()
    assert not joint_transit(ctx, T)
    np.testing.assert_array_equal(ctx.q(), q0)


def test_the_kinematic_copy_never_moves_the_executing_arm(prepare) -> None:
    ctx = prepare("pick")
    q0 = ctx.q().copy()
    model = ctx.world.kinematic_copy()
    model.forward(q0 + 0.2)
    ctx.world.path_collision([q0 + 0.1, q0 - 0.1])
    np.testing.assert_array_equal(ctx.q(), q0)
    np.testing.assert_allclose(ctx.arm.forward(q0), model.forward(q0), atol=1e-12)
