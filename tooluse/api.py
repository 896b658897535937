"""The Python face of tooluse: load a scene, plan, run, read a report back.

``tooluse.load_scene``, ``tooluse.plan``, ``tooluse.run`` and ``tooluse.load_report``
are these functions (``docs/python-api.md`` shows them in use). They do what
``tooluse plan`` and ``tooluse run`` do, return typed values instead of printing, and
raise the :class:`tooluse.errors.ToolUseError` hierarchy instead of exiting. The heavy
layers (DART, the executor) are imported only when a function needs them.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any, Union

from tooluse.errors import InputError, ToolUseError, UnknownName
from tooluse.outputs import Report, load_report, report_from_dict

if TYPE_CHECKING:
    from tooluse.execution import Fault, PlannedTask
    from tooluse.scene import Scene

__all__ = ["Skill", "load_scene", "plan", "run", "load_report", "PLANNER_OPTIONS", "RUN_OPTIONS"]

#: A skill performs one grounded action: ``skill(ctx, *args)`` with the action's arguments
#: (object names) in the schema's parameter order; it raises a ``MotionError`` when it fails.
Skill = Callable[..., None]

SceneLike = Union["Scene", str, "os.PathLike[str]"]

#: Keyword options of :func:`plan` (and of :func:`run`): what ``tooluse.planning.plan`` takes.
PLANNER_OPTIONS = ("search", "heuristic", "config", "time_limit", "memory_limit")

#: Keyword options of :func:`run` besides the planner's.
RUN_OPTIONS = ("max_replans", "faults", "seed", "physics", "progress", "skills")


def load_scene(path: str | os.PathLike[str]) -> Scene:
    """Read and check a scene file (TOML); a bad one raises ``SceneError`` naming the key."""
    from tooluse.scene import load_scene as _load

    return _load(path)


def _scene(scene: SceneLike) -> Scene:
    if isinstance(scene, (str, os.PathLike)):
        return load_scene(scene)
    return scene


def _check_options(given: Iterable[str], valid: Iterable[str], what: str) -> None:
    valid = tuple(valid)
    for name in given:
        if name not in valid:
            raise UnknownName(f"{what} option", name, valid)


def _check_limits(options: Mapping[str, Any]) -> None:
    for name in ("time_limit", "memory_limit"):
        value = options.get(name)
        if value is not None and not (isinstance(value, (int, float)) and value > 0):
            raise InputError(f"{name}: expected a positive number, got {value!r}")


def plan(scene: SceneLike, goal: str | None = None, **planner_options: Any) -> PlannedTask:
    """Perceive the scene's world, plan for ``goal`` (default: the scene's), return the plan.

    The result holds the plan (``.plan.actions``, ``.plan.cost``, ``.plan.stats``), the
    perceived initial facts (``.init_facts``), the PDDL ``problem`` and grounded ``task``.
    ``planner_options``: ``search``, ``heuristic``, ``config`` (a name of
    ``tooluse.planning.CONFIGS``), ``time_limit`` (s), ``memory_limit`` (MiB).
    Raises ``NoPlanFound`` (no plan exists), ``LimitReached``, or an ``InputError``.
    """
    _check_options(planner_options, PLANNER_OPTIONS, "planner")
    _check_limits(planner_options)
    from tooluse.execution import plan_scene

    options = dict(planner_options)
    search, heuristic = options.pop("search", "gbfs"), options.pop("heuristic", "hff")
    return plan_scene(_scene(scene), goal, search=search, heuristic=heuristic, **options)


def _faults(specs: Iterable[str | Fault], scene: Scene) -> tuple[Fault, ...]:
    from tooluse.execution import parse_fault

    if isinstance(specs, str):
        specs = [specs]
    return tuple(parse_fault(s, scene) if isinstance(s, str) else s for s in specs)


def run(scene: SceneLike, goal: str | None = None, out: str | os.PathLike[str] | None = None,
        **options: Any) -> Report:
    """Plan and execute in DART; return the run's :class:`~tooluse.outputs.Report`.

    ``out``: a folder for ``report.json``, ``trajectory.npz`` and ``summary.png``
    (nothing is written without it). ``options``: the planner's (see :func:`plan`) and
    ``max_replans`` (default 3), ``faults`` (``"KIND@N[:ARGS]"`` strings or ``Fault``
    values), ``seed``, ``physics`` (DART dynamics instead of kinematic stepping),
    ``progress`` (called as ``progress(i, n, action, sim_time)`` before each action) and
    ``skills`` (action schema -> :data:`Skill`, added to or replacing ``tooluse.skills.SKILLS``).

    A run that fails raises its ``ToolUseError`` (``MotionError``, ``ExecutionError``,
    ``NoPlanFound``, ...) with the run's :class:`Report` as ``exc.report``; the files in
    ``out`` are written either way.
    """
    _check_options(options, PLANNER_OPTIONS + RUN_OPTIONS, "run")
    _check_limits(options)
    from tooluse.execution import RunOptions, run_scene

    the_scene = _scene(scene)
    settings = dict(options)
    progress = settings.pop("progress", None)
    if "faults" in settings:
        settings["faults"] = _faults(settings["faults"], the_scene)
    if "skills" in settings:
        settings["skills"] = _skills(settings["skills"])
    try:
        built = run_scene(the_scene, goal, Path(out) if out is not None else None,
                          progress=progress, options=RunOptions(**settings))
    except ToolUseError as exc:
        to_dict = getattr(exc.report, "to_dict", None)  # the executor's report, being built
        if callable(to_dict):
            exc.report = report_from_dict(to_dict())
        raise
    return report_from_dict(built.to_dict())


def _skills(skills: Mapping[str, Skill]) -> Mapping[str, Skill]:
    if not isinstance(skills, Mapping):
        raise InputError(f"skills: expected a mapping of action schema -> skill, got {skills!r:.60}")
    for name, skill in skills.items():
        if not callable(skill):
            raise InputError(f"skills: '{name}': expected a callable skill(ctx, *args), got {skill!r:.60}")
    return dict(skills)

