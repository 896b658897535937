"""What the scene benchmark reads off a run's report."""

from __future__ import annotations

from tooluse.batch.bounded_task import report_fields


def _step(action: str, error: str | None) -> dict:
    return {"action": action, "ok": error is None, "error": error}


def test_the_same_action_failing_between_the_same_bodies_again_is_a_repeated_failure() -> None:
    steps = [
        _step("(pick screw1 tray1)", "collision between 'gripper_finger_left' and 'screw2' (depth 9.2e-06 m)"),
        _step("(pick screw1 tray1)", "collision between 'gripper_finger_left' and 'screw2' (depth 5.5e-07 m)"),
        _step("(pick screw1 tray1)", "collision between 'gripper_finger_left' and 'screw3' (depth 5.5e-07 m)"),
        _step("(pick screw2 tray1)", "collision between 'gripper_finger_left' and 'screw3' (depth 5.5e-07 m)"),
        _step("(insert screw1 hole1)", None),
    ]
    report = {"steps": steps, "metrics": {"collisions": 4}, "refinement": {"time_s": 0.25}}
    assert report_fields(report) == {"moved": True, "collisions": 4, "refinement_time_s": 0.25, "repeated_failures": 1}


def test_a_run_that_failed_before_moving_has_no_steps() -> None:
    assert report_fields({"steps": [], "metrics": {}})["moved"] is False
    assert report_fields(None) == {"moved": False, "collisions": 0, "refinement_time_s": None, "repeated_failures": 0}
