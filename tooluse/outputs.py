"""What a run writes, as typed values: ``report.json`` as a frozen :class:`Report`, and the
arrays of ``trajectory.npz``.

This module is the one source of the output formats: every field of :class:`Report` and
of the values inside it carries its description, :data:`TRAJECTORY_ARRAYS` lists the
trajectory's arrays, and ``docs/outputs.md`` is generated from both
(:mod:`tooluse.output_docs`, ``tools/update_docs.py``; a test checks the document, and a real
run, against them).
Standard library only, so ``tooluse.load_report`` stays cheap.
"""

from __future__ import annotations

import dataclasses
import json
import math
import types
from collections.abc import Mapping
from pathlib import Path
from typing import Any, Union, get_args, get_origin, get_type_hints

from tooluse.errors import InputError, format_choices

__all__ = [
    "Report", "StepRecord", "TransitRecord", "RunMetrics", "ObjectPose", "ReplanRecord", "FaultRecord",
    "RefinementRecord", "RefinedActionRecord", "KnowledgeRecord", "Machine", "TRAJECTORY_ARRAYS",
    "load_report", "report_from_dict",
]


def _doc(text: str, **kwargs: Any) -> Any:
    """A dataclass field with its description (the docs' table reads it)."""
    return dataclasses.field(metadata={"doc": text}, **kwargs)


@dataclasses.dataclass(frozen=True)
class TransitRecord:
    """One free-space transit of the arm (to above a tray, a hole, a rack, ...)."""

    planner: str = _doc("how the path was found: `straight joint segment` (the straight joint path to the "
                        "cheapest IK solution was free), `OMPL RRTConnect` (planned around what is in the "
                        "way, then shortcut) or `lift / cross / lower` (the last resort when OMPL finds "
                        "no path)")
    planning_time_s: float = _doc("wall-clock seconds of goal selection, collision checks and planning")
    length_rad: float = _doc("joint path length the arm travelled (rad, L2 per control step, summed; "
                             "the final line onto the exact pose included)")
    planned_length_rad: float | None = _doc("the planned joint path's length (rad, L2; null for `lift / "
                                            "cross / lower`)")
    goals: int = _doc("IK solutions of the goal pose offered as goal configurations")
    waypoints: int = _doc("corners of the planned joint path, start and goal included (0: not planned)")


@dataclasses.dataclass(frozen=True)
class StepRecord:
    """One executed action."""

    action: str = _doc("the grounded action, e.g. `(pick screw1 tray1)`")
    ok: bool = _doc("the motion succeeded and every expected effect was perceived")
    sim_time_s: float = _doc("simulated seconds the action took")
    wall_time_s: float = _doc("wall-clock seconds the action took")
    position_error_m: float = _doc("position error of the controlled frame at the action's last target")
    orientation_error_rad: float = _doc("orientation error at the action's last target")
    iterations: int = _doc("control steps of the action's motions")
    ratchet_strokes: int = _doc("wrist strokes of a `drive` (0 for other actions)")
    max_path_deviation_m: float = _doc("largest distance of the TCP from its planned straight line")
    error: str | None = _doc("why the motion failed (`UnreachablePose`, collision, ...), or null")
    facts_missing: tuple[str, ...] = _doc("expected effects that were not perceived after the action")
    facts_unexpected: tuple[str, ...] = _doc("perceived facts the action did not predict")
    transits: tuple[TransitRecord, ...] = _doc("the action's free-space transits, in order")


@dataclasses.dataclass(frozen=True)
class ObjectPose:
    """An object's frame in the world at the end of the run."""

    position: tuple[float, float, float] = _doc("origin of the object's frame (metres)")
    quaternion_wxyz: tuple[float, float, float, float] = _doc("orientation, w first")


@dataclasses.dataclass(frozen=True)
class RunMetrics:
    """End-of-run numbers read off the world and the trajectory."""

    ratchet_strokes: int = _doc("wrist strokes of every `drive`")
    joint_limit_violations: int = _doc("control steps with a joint more than 1e-6 rad outside its range")
    collisions: int = _doc("motions ended by a contact no skill allowed")
    max_path_deviation_m: float = _doc("largest `max_path_deviation_m` of the steps")
    screw_depth_m: Mapping[str, float | None] = _doc(
        "per screw: tip depth below the entry of the hole it sits in (null: in no hole)")
    screw_axis_error_deg: Mapping[str, float | None] = _doc(
        "per screw: angle between its axis and its hole's axis (null: in no hole)")
    tool_offset_from_place_m: Mapping[str, float | None] = _doc(
        "per tool: horizontal distance of its tip from the centre of the place it rests in "
        "(null: in none)")
    control_steps: int = _doc("control steps of the whole run")
    real_time_factor: float = _doc("simulated seconds per wall-clock second, planning included")


@dataclasses.dataclass(frozen=True)
class ReplanRecord:
    """One replan: when, why, and the new plan."""

    at_step: int = _doc("actions executed before the replan")
    sim_time_s: float = _doc("simulated time of the replan")
    reason: str = _doc("why the rest of the old plan no longer works, or which motion failed")
    facts_missing: tuple[str, ...] = _doc("facts the old plan expected and perception did not find")
    facts_unexpected: tuple[str, ...] = _doc("facts perception found and the old plan did not expect")
    plan: tuple[str, ...] = _doc("the new plan (empty when no plan was found)")


@dataclasses.dataclass(frozen=True)
class RefinedActionRecord:
    """One action of the refined plan (docs/refinement.md)."""

    action: str = _doc("the ground action, `(pick screw1 tray1)`")
    motion_time_s: float = _doc("simulated seconds of its motions, found on the kinematic fork")


@dataclasses.dataclass(frozen=True)
class RefinementRecord:
    """The plan refined on a kinematic fork before the arm moves (docs/refinement.md)."""

    rounds: int = _doc("refinements in the run (of a whole plan, or of its rest after a fault or a replan)")
    time_s: float = _doc("wall-clock seconds spent refining, all rounds")
    ok: bool = _doc("the last refinement found every action's motions")
    actions: tuple[RefinedActionRecord, ...] = _doc(
        "the refined plan executed last (from the state it was refined in), with its motion times")


@dataclasses.dataclass(frozen=True)
class KnowledgeRecord:
    """What a failed motion taught the planner (docs/refinement.md)."""

    phase: str = _doc("`refinement` (found on the fork, before the arm moved) or `execution`")
    at_step: int = _doc("the run's step number (1-based) of the action that failed")
    action: str = _doc("the ground action that failed, `(insert screw1 hole1)`")
    kind: str = _doc("`obstructs` (a fact the planner sees), `excluded` (the ground action is never "
                     "planned again); `blocked` is reserved (not produced yet)")
    fact: str | None = _doc("the fact learnt, `(obstructs screw2 hole1)`, or null")
    reason: str = _doc("the motion's error, in words")
    bodies: tuple[str, ...] = _doc("the two bodies that touched (robot side first), or empty")
    joint: str | None = _doc("the joint at its limit, or null")


@dataclasses.dataclass(frozen=True)
class FaultRecord:
    """A fault as it was applied (`--fault KIND@N[:ARGS]`)."""

    kind: str = _doc("`displace`, `drop`, `move-block`, `slip` or `block`")
    at: int = _doc("applied just before this executed action (1-based)")
    target: str | None = _doc("the object, block or place it acts on")
    offset: tuple[float, float, float] | None = _doc("the offset applied (metres), random ones as drawn")
    distance: float = _doc("the slip distance (metres)")
    spec: str = _doc("the specification as given")
    applied: bool = _doc("false for a fault due after the run's last action (never applied)")
    sim_time_s: float | None = _doc("simulated time at which it was applied (null: not applied)")
    effect: str = _doc("what happened, in words")


@dataclasses.dataclass(frozen=True)
class Machine:
    """The machine the run ran on: real-time factors differ between machines."""

    cpu: str = _doc("CPU model name")
    cpus: int = _doc("CPU count")
    system: str = _doc("operating system and release")


@dataclasses.dataclass(frozen=True)
class Report:
    """``report.json``: what a run did. Written atomically, also when the run fails."""

    scene: str = _doc("the scene file")
    goal: str = _doc("the goal formula")
    success: bool = _doc("the goal was perceived at the end")
    plan: tuple[str, ...] = _doc("the first plan, one action per entry")
    steps: tuple[StepRecord, ...] = _doc("the executed actions, in order (replans included)")
    initial_facts: tuple[str, ...] = _doc("facts perceived before planning")
    final_facts: tuple[str, ...] = _doc("facts perceived at the end")
    objects: Mapping[str, ObjectPose] = _doc("final pose of every screw, tool and block")
    metrics: RunMetrics = _doc("end-of-run numbers")
    error: str | None = _doc("the error that ended the run (`interrupted by SIGINT` and the like), or null")
    error_type: str | None = _doc("its class: a `ToolUseError` subclass, or `Interrupted`")
    exit_code: int = _doc("the command's exit code: 0, 1 failed, 2 bad input, 3 no plan, 4 limit, "
                          "129/130/143 interrupted by SIGHUP/SIGINT/SIGTERM")
    planning_time_s: float = _doc("planner seconds, replans included")
    sim_time_s: float = _doc("simulated seconds")
    wall_time_s: float = _doc("wall-clock seconds of the whole run")
    replans: tuple[ReplanRecord, ...] = _doc("every replan (those of refinement included: reason `refinement: ...`)")
    refinement: RefinementRecord = _doc("the plan's motions found on a kinematic fork before the arm moved")
    knowledge: tuple[KnowledgeRecord, ...] = _doc("what failed motions taught the planner, in order")
    faults: tuple[FaultRecord, ...] = _doc("the injected faults, as applied")
    seed: int | None = _doc("the seed of random faults")
    options: Mapping[str, Any] = _doc(
        "the run's options: `max_replans`, `physics`, `search`, `heuristic`, `config`, "
        "`time_limit`, `memory_limit`, `plan_file`")
    files: tuple[str, ...] = _doc("the files this run wrote into its folder, `report.json` last")
    notes: tuple[str, ...] = _doc("outputs not written, and why")
    versions: Mapping[str, str] = _doc("versions of python, tooluse, dartpy, numpy, scipy, networkx")
    machine: Machine = _doc("the machine it ran on")

    def to_dict(self) -> dict[str, Any]:
        """The JSON form (NaN and infinities become null)."""
        data: dict[str, Any] = _jsonable(self)
        return data


#: The arrays of ``trajectory.npz``: (name, shape, description); N control steps,
#: n joints, M objects (screws, then tools), S screws, A actions.
TRAJECTORY_ARRAYS: tuple[tuple[str, str, str], ...] = (
    ("time", "(N,)", "simulated seconds of each recorded control step"),
    ("action_index", "(N,)", "index into `actions` of the action running (-1 before the first)"),
    ("q", "(N, n)", "joint positions (rad)"),
    ("tcp_xyz", "(N, 3)", "the hand's TCP position in the world (m)"),
    ("tcp_quat_wxyz", "(N, 4)", "the TCP's orientation, w first"),
    ("object_xyz", "(N, M, 3)", "object positions, in the order of `object_names`"),
    ("object_quat_wxyz", "(N, M, 4)", "object orientations, w first"),
    ("screw_depth", "(N, S)", "tip depth below its hole's entry once the screw is seated on a screw joint, NaN before"),
    ("actions", "(A,)", "the executed actions' names, in order"),
    ("object_names", "(M,)", "the screws, then the tools"),
    ("screw_names", "(S,)", "the screws"),
    ("joint_names", "(n,)", "the arm's joints"),
    ("joint_lower", "(n,)", "lower joint limits (rad)"),
    ("joint_upper", "(n,)", "upper joint limits (rad)"),
)


def _jsonable(value: Any) -> Any:
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: _jsonable(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, Mapping):
        return {k: _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _convert(tp: Any, value: Any, where: str) -> Any:
    """``value`` (parsed JSON) as type ``tp``, or an :class:`InputError` naming ``where``."""
    origin, args = get_origin(tp), get_args(tp)
    if tp is Any:
        return value
    if origin in (Union, types.UnionType):
        if value is None and type(None) in args:
            return None
        (inner,) = [a for a in args if a is not type(None)]
        return _convert(inner, value, where)
    if isinstance(tp, type) and dataclasses.is_dataclass(tp):
        return _build(tp, value, where)
    if origin is tuple:
        if not isinstance(value, list) or (args[-1] is not Ellipsis and len(value) != len(args)):
            raise InputError(f"{where}: expected a list{'' if args[-1] is Ellipsis else f' of {len(args)}'}, got {value!r:.60}")
        kinds = [args[0]] * len(value) if args[-1] is Ellipsis else list(args)
        return tuple(_convert(k, v, f"{where}[{i}]") for i, (k, v) in enumerate(zip(kinds, value)))
    if origin is Mapping:
        if not isinstance(value, dict):
            raise InputError(f"{where}: expected a table of names, got {value!r:.60}")
        return {str(k): _convert(args[1], v, f"{where}.{k}") for k, v in value.items()}
    if tp is float:
        if value is None:  # JSON null: the value was not a finite number
            return math.nan
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            return float(value)
    elif tp is int and isinstance(value, int) and not isinstance(value, bool):
        return value
    elif tp in (str, bool) and isinstance(value, tp):
        return value
    raise InputError(f"{where}: expected {tp.__name__}, got {value!r:.60}")


def _build(cls: type, data: Any, where: str) -> Any:
    if not isinstance(data, dict):
        raise InputError(f"{where}: expected a table, got {data!r:.60}")
    hints = get_type_hints(cls)
    names = [f.name for f in dataclasses.fields(cls)]
    for key in data:
        if key not in hints:
            raise InputError(f"{where}: unknown key '{key}'; valid choices: {format_choices(names, limit=len(names))}")
    missing = [n for n in names if n not in data]
    if missing:
        raise InputError(f"{where}: missing key '{missing[0]}'")
    return cls(**{n: _convert(hints[n], data[n], f"{where}.{n}") for n in names})


def report_from_dict(data: Any, where: str = "report") -> Report:
    """A :class:`Report` from its JSON form; a bad key or value is an :class:`InputError`."""
    report: Report = _build(Report, data, where)
    return report


def load_report(path: str | Path) -> Report:
    """Read a run's ``report.json`` (or the run folder holding it) as a :class:`Report`."""
    p = Path(path)
    if p.is_dir():
        p = p / "report.json"
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
    except OSError as exc:
        raise InputError(f"{p}: cannot read report: {exc.strerror or exc}") from None
    except ValueError as exc:
        raise InputError(f"{p}: not JSON: {exc}") from None
    return report_from_dict(data, str(p))
