"""Loading a robot arm: a URDF (or a scene's ``[robot]`` section) as a fixed-base DartArm.

DART traps handled here (see the dartpy notes): DartLoader returns ``None`` on a
missing or broken file instead of raising, and says why only on stderr (captured
and put in the error); a URDF's root gets a floating joint unless told otherwise.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import dartpy as dart
import numpy as np

from tooluse.errors import SceneError, UnknownName
from tooluse.scene import RobotSpec
from tooluse.sim.dart_stderr import captured_stderr
from tooluse.sim.robot import DartArm, RobotModelError, rigid_transform
from tooluse.sim.urdf_visuals import without_visuals

__all__ = ["check_home", "load_arm", "load_scene_arm"]

_LOG = logging.getLogger(__name__)

_I4 = np.eye(4)
_I4.flags.writeable = False


def _failure_reason(messages: Sequence[str]) -> str:
    """The most informative of DART's messages about a failed load, as one line."""
    for line in messages:
        if line.startswith("Error") or "Error=" in line:
            return " ".join(line.removeprefix("Error:").split())
    return " ".join(messages[-1].split()) if messages else "no reason given"


def load_arm(
    urdf_path: str | Path,
    T_world_base: np.ndarray = _I4,
    base_link: str | None = None,
    tip_link: str = "tcp",
    package_dirs: Mapping[str, str] | None = None,
    locked_joints: Sequence[str] = (),
    visuals: bool = True,
) -> DartArm:
    """Load a URDF as a fixed-base DART arm.

    ``T_world_base`` places the skeleton's root body (the URDF's root link) in the world.
    ``base_link`` (default: the root) and ``tip_link`` bound the controlled chain;
    ``locked_joints`` are held still. ``package_dirs`` maps ``package://`` names to
    directories. ``visuals=False`` leaves the links' ``<visual>`` elements out
    (:mod:`tooluse.sim.urdf_visuals`: no visual meshes to load, for a world that
    is simulated but never drawn). Every joint gets limit enforcement on. DART's
    load messages are logged at DEBUG level.

    Raises RobotModelError (missing or unreadable file), UnknownName (link or joint),
    ValueError (T_world_base not a rigid transform).
    """
    path = Path(urdf_path)
    if not path.is_file():
        raise RobotModelError(f"{path}: robot model file not found")
    T = rigid_transform(T_world_base, "T_world_base")

    loader = dart.utils.DartLoader()
    for package, directory in (package_dirs or {}).items():
        loader.addPackageDirectory(package, str(Path(directory).resolve()))
    options = dart.utils.DartLoaderOptions()
    options.mDefaultRootJointType = dart.utils.DartLoaderRootJointType.FIXED
    loader.setOptions(options)
    text = None if visuals else without_visuals(path.read_text(encoding="utf-8", errors="replace"))
    with captured_stderr() as messages:
        try:
            if text is None:
                skeleton = loader.parseSkeleton(str(path.resolve()))
            else:  # relative mesh paths resolve against the file's own URI
                skeleton = loader.parseSkeletonString(text, dart.common.Uri(str(path.resolve())))
        except RuntimeError as exc:  # e.g. an empty file: "Failed reading data from a resource"
            messages.append(str(exc))
            skeleton = None
    for line in messages:
        _LOG.debug("%s: dart: %s", path, line)
    if skeleton is None:
        reason = _failure_reason(messages)
        raise RobotModelError(f"{path}: DART could not load the robot model: {reason}")
    skeleton.getRootJoint().setTransformFromParentBodyNode(dart.math.Isometry3(T))
    return DartArm(skeleton, base_link, tip_link, locked_joints, source=str(path))


def load_scene_arm(spec: RobotSpec, visuals: bool = True, file: str = "") -> DartArm:
    """The arm a scene's ``[robot]`` section describes (a :class:`~tooluse.scene.RobotSpec`).

    With ``file`` (the scene file), an unusable URDF, tip or base link, locked joint or
    home configuration is a :class:`~tooluse.errors.SceneError` naming ``robot.urdf``,
    ``robot.tip_link``, ``robot.base_link``, ``robot.lock`` or ``robot.home``.
    """
    try:
        arm = load_arm(
            spec.urdf,
            spec.pose.matrix(),
            base_link=spec.base_link,
            tip_link=spec.tip_link,
            package_dirs=dict(spec.package_dirs),
            locked_joints=spec.locked_joints,
            visuals=visuals,
        )
    except (UnknownName, RobotModelError) as exc:
        if not file:
            raise
        raise SceneError(file, _robot_key(spec, exc), str(exc)) from None
    if file:
        check_home(arm, spec.home_deg, file)
    return arm


def _robot_key(spec: RobotSpec, exc: Exception) -> str:
    """Which ``[robot]`` key a load error of ``load_arm`` is about."""
    if isinstance(exc, UnknownName):
        if exc.kind == "joint":
            return "robot.lock"
        return "robot.base_link" if exc.name == spec.base_link and spec.base_link != spec.tip_link else "robot.tip_link"
    text = str(exc)
    if "tip link" in text or "no movable joint" in text or "dofs" in text:
        return "robot.tip_link"
    return "robot.urdf"


HOME_TOLERANCE = 1e-9  # rad: a home angle this far outside a limit is on it (degree round-off)


def check_home(arm: DartArm, home_deg: Sequence[float], file: str) -> None:
    """``robot.home``: one angle per movable joint, each inside the joint's limits."""
    if len(home_deg) != arm.n_dofs:
        raise SceneError(
            file, "robot.home",
            f"expected {arm.n_dofs} joint angles ({', '.join(arm.joint_names)}), got {len(home_deg)}",
        )
    home = np.radians(np.asarray(home_deg, dtype=float))
    for name, q, lo, hi in zip(arm.joint_names, home, arm.lower, arm.upper):
        if not lo - HOME_TOLERANCE <= q <= hi + HOME_TOLERANCE:
            raise SceneError(
                file, "robot.home",
                f"joint '{name}' at {math.degrees(q):.6g} deg is outside its limits "
                f"[{math.degrees(lo):.6g}, {math.degrees(hi):.6g}] deg",
            )
