"""Execution: perceive, plan, run skills, check effects, report."""

from tooluse.execution.executor import PlannedTask, control_params, plan_scene, run_scene
from tooluse.execution.report import Metrics, RunReport, StepReport

__all__ = ["PlannedTask", "control_params", "plan_scene", "run_scene", "Metrics", "RunReport", "StepReport"]
