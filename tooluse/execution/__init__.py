"""Execution: perceive, plan, run skills, check effects, report."""

from tooluse.execution.executor import RunOptions, control_params, plan_scene, refine_scene, run_scene
from tooluse.execution.faults import FAULT_KINDS, Fault, parse_fault
from tooluse.execution.planner import PlannedTask
from tooluse.execution.report import Metrics, RunReport, StepReport

__all__ = ["FAULT_KINDS", "Fault", "parse_fault", "PlannedTask", "RunOptions", "control_params", "plan_scene", "refine_scene", "run_scene", "Metrics", "RunReport", "StepReport"]
