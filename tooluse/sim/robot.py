"""The robot arm in DART: load a URDF, drive its chain, read poses and Jacobians.

:func:`load_arm` reads a URDF into a fixed-base DART skeleton and wraps it in a
:class:`DartArm`, the kinematic model the motion layer drives. Conventions
(DEVELOPERS.md): 4x4 transforms ``T_<to>_<from>``; Jacobians and twists are
**linear rows first**, in world coordinates, at the controlled frame's origin.
DART's own Jacobians are angular first; this module is the one place that swaps.

The controlled frame is the tip body (``tcp``) unless :meth:`DartArm.set_controlled_frame`
attaches an offset frame to it (the tip of a grasped tool or screw).

DART traps handled here (see the dartpy notes): DartLoader returns ``None`` on a
missing or broken file instead of raising; URDF joint limits are not enforced by
default; a wrong-size ``setPositions`` is silently ignored; ``getWorldTransform``
is twice as slow from Python as ``getTransform()`` (same result, world frame).
"""

from __future__ import annotations

import contextlib
import logging
import math
import os
import re
import sys
import tempfile
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path

import dartpy as dart
import numpy as np

from tooluse.errors import InputError, SceneError, UnknownName
from tooluse.sim.urdf_visuals import without_visuals

__all__ = ["RobotModelError", "DartArm", "load_arm", "load_scene_arm"]

_LOG = logging.getLogger(__name__)

_I4 = np.eye(4)
_I4.flags.writeable = False
_F64 = np.dtype(float)
# DART rows [wx wy wz vx vy vz] -> ours [vx vy vz wx wy wz]
_LINEAR_FIRST = np.array([3, 4, 5, 0, 1, 2], dtype=np.intp)
_ANSI = re.compile(r"\x1b\[[0-9;]*m")


class RobotModelError(InputError):
    """A robot model file is missing, unreadable, or not a usable arm."""


def _rigid_transform(T: np.ndarray, what: str) -> np.ndarray:
    """Return a float copy of ``T`` after checking it is a finite rigid 4x4 transform."""
    M = np.array(T, dtype=float)
    if M.shape != (4, 4) or not np.isfinite(M).all():
        raise ValueError(f"{what}: expected a finite 4x4 transform, got shape {M.shape}")
    R = M[:3, :3]
    if (
        np.abs(M[3] - (0.0, 0.0, 0.0, 1.0)).max() > 1e-9
        or np.abs(R.T @ R - np.eye(3)).max() > 1e-6
        or np.linalg.det(R) <= 0.0
    ):
        raise ValueError(
            f"{what}: not a rigid transform (rotation must be orthonormal with det +1, "
            f"bottom row [0 0 0 1])"
        )
    return M


@contextlib.contextmanager
def _captured_stderr() -> Iterator[list[str]]:
    """Collect what C++ code writes to file descriptor 2 (DART's warnings) into a list.

    Not thread-safe (it swaps the process-wide fd 2); used only around model loading.
    """
    lines: list[str] = []
    try:
        saved = os.dup(2)
    except OSError:  # no usable fd 2: nothing to capture
        yield lines
        return
    with tempfile.TemporaryFile() as tmp:
        sys.stderr.flush()
        os.dup2(tmp.fileno(), 2)
        try:
            yield lines
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            text = _ANSI.sub("", tmp.read().decode("utf-8", errors="replace"))
            lines.extend(line.strip() for line in text.splitlines() if line.strip())


def _failure_reason(messages: Sequence[str]) -> str:
    """The most informative of DART's messages about a failed load, as one line."""
    for line in messages:
        if line.startswith("Error") or "Error=" in line:
            return " ".join(line.removeprefix("Error:").split())
    return " ".join(messages[-1].split()) if messages else "no reason given"


class DartArm:
    """A serial chain of a DART skeleton, driven by joint velocity commands.

    The chain runs from ``base_link`` to ``tip_link``; its 1-dof joints (minus locked
    ones) are the arm's ``n_dofs`` joints, in base-to-tip order. Chain joints are
    VELOCITY-actuated (exact, kinematic: DART ignores position and force limits for
    them, so callers must respect ``lower``/``upper``/``velocity_limits``); every other
    dof of the skeleton is LOCKED.

    ``forward`` and ``jacobian`` set the chain to ``q`` first. They skip that when
    ``q`` equals the configuration this object last set or read (:meth:`positions`),
    so ``forward(q)`` then ``jacobian(q)`` costs one update; the tip body's pose is
    read from DART once per configuration (``forward``, :meth:`T_world_tip`). If a
    World stepped the skeleton since, read :meth:`positions` (or call
    :meth:`invalidate_cache`) before asking for an *old* ``q`` or the tip's pose again.
    """

    def __init__(
        self,
        skeleton: dart.dynamics.Skeleton,
        base_link: str | None = None,
        tip_link: str = "tcp",
        locked_joints: Sequence[str] = (),
        source: str = "",
    ) -> None:
        self.skeleton = skeleton
        self.source = source or skeleton.getName()
        links = self.body_names()
        tip = skeleton.getBodyNode(tip_link)
        if tip is None:
            raise UnknownName("link", tip_link, links, where=self.source)
        if base_link is None:
            base = skeleton.getRootBodyNode()
        else:
            base = skeleton.getBodyNode(base_link)
            if base is None:
                raise UnknownName("link", base_link, links, where=self.source)
        base_name = base.getName()

        all_joints = [skeleton.getJoint(i) for i in range(skeleton.getNumJoints())]
        joint_names = [j.getName() for j in all_joints]
        locked = {locked_joints} if isinstance(locked_joints, str) else set(locked_joints)
        for name in locked:
            if name not in joint_names:
                raise UnknownName("joint", name, joint_names, where=self.source)

        chain = []
        body = tip
        while body is not None and body.getName() != base_name:
            chain.append(body.getParentJoint())
            body = body.getParentBodyNode()
        if body is None:
            raise RobotModelError(
                f"{self.source}: tip link '{tip_link}' is not below base link '{base_name}'"
            )
        chain.reverse()
        for joint in chain:
            if joint.getNumDofs() > 1:
                raise RobotModelError(
                    f"{self.source}: joint '{joint.getName()}' has {joint.getNumDofs()} dofs; "
                    f"an arm chain may only hold 1-dof and fixed joints"
                )
        movable = [j for j in chain if j.getNumDofs() == 1 and j.getName() not in locked]
        if not movable:
            raise RobotModelError(
                f"{self.source}: no movable joint between '{base_name}' and '{tip_link}'"
            )
        movable_names = {j.getName() for j in movable}
        for joint in all_joints:
            joint.setLimitEnforcement(True)
            if joint.getNumDofs() > 0:
                joint.setActuatorType(
                    dart.dynamics.ActuatorType.VELOCITY
                    if joint.getName() in movable_names
                    else dart.dynamics.ActuatorType.LOCKED
                )

        self.tip_body = tip
        self.n_dofs = len(movable)
        self.joint_names = tuple(j.getName() for j in movable)
        self.dof_indices = np.array([j.getIndexInSkeleton(0) for j in movable], dtype=np.intp)
        self.lower = np.array([j.getPositionLowerLimit(0) for j in movable])
        self.upper = np.array([j.getPositionUpperLimit(0) for j in movable])
        self.velocity_limits = np.array([j.getVelocityUpperLimit(0) for j in movable])
        for a in (self.dof_indices, self.lower, self.upper, self.velocity_limits):
            a.flags.writeable = False

        # Fast paths: the chain is the whole skeleton / the tip's Jacobian columns.
        n_all = skeleton.getNumDofs()
        self._whole = self.n_dofs == n_all and bool(
            (self.dof_indices == np.arange(n_all)).all()
        )
        first = int(self.dof_indices[0]) if self.n_dofs else 0
        # a contiguous chain (e.g. the arm before its locked fingers): slice, not fancy, indexing
        self._dofs: slice | np.ndarray = (
            slice(first, first + self.n_dofs)
            if (self.dof_indices == np.arange(first, first + self.n_dofs)).all()
            else self.dof_indices
        )
        n_dep = tip.getNumDependentGenCoords()
        dependent = [tip.getDependentGenCoordIndex(i) for i in range(n_dep)]
        columns = np.array([dependent.index(d) for d in self.dof_indices], dtype=np.intp)
        same = len(dependent) == self.n_dofs and bool((columns == np.arange(self.n_dofs)).all())
        self._jac_columns: np.ndarray | None = None if same else columns

        self._base_link = base_link
        self._locked = tuple(sorted(locked))
        self._q_key: bytes | None = None
        # all of the skeleton's positions as this object last set them (None: ask DART)
        self._all: np.ndarray | None = None
        # the tip body's world pose at the configuration _T_key (read-only; see _tip_matrix)
        self._T_key: bytes | None = None
        self._T_tip = _I4
        self._frame_name = tip_link
        self._T_tip_frame: np.ndarray | None = None
        self._offset = np.zeros(3)
        self.set_velocity_commands(np.zeros(self.n_dofs))

    # -- the kinematic model protocol ------------------------------------------------

    @property
    def frame_name(self) -> str:
        """Name of the controlled frame (the tip link, or the one given to set_controlled_frame)."""
        return self._frame_name

    @property
    def T_tip_frame(self) -> np.ndarray:
        """Pose of the controlled frame in the tip body's frame (a copy)."""
        return _I4.copy() if self._T_tip_frame is None else self._T_tip_frame.copy()

    def forward(self, q: np.ndarray) -> np.ndarray:
        """``T_world_frame`` (4x4) of the controlled frame at joint positions ``q``."""
        self._apply(q)
        T = self._tip_matrix()
        return T.copy() if self._T_tip_frame is None else T.dot(self._T_tip_frame)

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        """(6, n_dofs) world Jacobian at the controlled frame's origin, linear rows first."""
        self._apply(q)
        J = self.tip_body.getWorldJacobian(self._offset)
        if self._jac_columns is not None:
            J = J.take(self._jac_columns, axis=1)
        return J.take(_LINEAR_FIRST, axis=0)  # take(): 3x faster than fancy indexing

    # -- state ---------------------------------------------------------------------

    def positions(self) -> np.ndarray:
        """The chain's current joint positions (n_dofs,), read from DART."""
        p = self.skeleton.getPositions()
        q = p if self._whole else p[self._dofs]
        self._q_key = q.tobytes()
        self._all = None
        return q

    def applied_positions(self) -> np.ndarray:
        """The joint positions this object last set or read (read-only), without asking DART.

        The same as :meth:`positions` unless something else moved the skeleton since
        (a World step: then call :meth:`positions` or :meth:`invalidate_cache` first).
        """
        key = self._q_key
        return self.positions() if key is None else np.frombuffer(key)

    def applied_positions_bytes(self) -> bytes:
        """:meth:`applied_positions` as the bytes of its float64 values (immutable, no copy):
        a recorder keeps them per step and makes one array of all at the end."""
        key = self._q_key
        if key is None:
            self.positions()
            key = self._q_key
        return key  # type: ignore[return-value]

    def set_positions(self, q: np.ndarray) -> None:
        """Set the chain's joint positions. Raises ValueError on a wrong size or non-finite q.

        Limits are not clamped (DART does not either): keeping q in range is the caller's job.
        """
        q = self._vector(q, "joint positions")
        self._set(q, q.tobytes())

    def velocities(self) -> np.ndarray:
        """The chain's current joint velocities (n_dofs,)."""
        v = self.skeleton.getVelocities()
        return v if self._whole else v[self._dofs]

    def set_velocity_commands(self, qdot: np.ndarray) -> None:
        """Command the chain's joint velocities (VELOCITY actuators, applied at the next step).

        Velocity limits are not enforced here (scale the whole vector before calling).
        DART trap: ``World.step()`` clears all commands after integrating
        (``resetCommand=True``); command again before every step, or step with
        ``world.step(False)``.
        """
        qdot = self._vector(qdot, "velocity commands")
        if self._whole:
            self.skeleton.setCommands(qdot)
        else:
            self.skeleton.setCommands(self.dof_indices, qdot)

    def invalidate_cache(self) -> None:
        """Forget the last configuration, so the next forward/jacobian sets q again."""
        self._q_key = None
        self._T_key = None
        self._all = None

    # -- frames ----------------------------------------------------------------------

    def set_controlled_frame(self, name: str, T_tip_frame: np.ndarray) -> None:
        """Control a frame rigidly attached to the tip body, at ``T_tip_frame`` in its frame."""
        if not isinstance(name, str) or not name:
            raise ValueError(f"controlled frame name must be a non-empty string, got {name!r}")
        T = _rigid_transform(T_tip_frame, f"T_tip_frame of controlled frame '{name}'")
        T.flags.writeable = False
        self._frame_name = name
        self._T_tip_frame = T
        self._offset = T[:3, 3].copy()

    def reset_controlled_frame(self) -> None:
        """Control the tip body itself again."""
        self._frame_name = self.tip_body.getName()
        self._T_tip_frame = None
        self._offset = np.zeros(3)

    def kinematic_copy(self) -> DartArm:
        """A second arm on a clone of the skeleton, at the same joints and controlled frame.

        For goal selection and dry runs: ``forward``/``jacobian`` set the skeleton's
        joints, so they must never run on an arm that a World is stepping.
        """
        skeleton = self.clone_skeleton()
        copy = DartArm(
            skeleton, self._base_link, self.tip_body.getName(), self._locked,
            source=f"{self.source} (kinematic copy)",
        )
        copy.set_positions(self.positions())
        copy.copy_frame_from(self)
        return copy

    def clone_skeleton(self):  # type: ignore[no-untyped-def]
        """A clone of the arm's skeleton (DART's load warnings, which clone() repeats, are dropped)."""
        with _captured_stderr():
            return self.skeleton.clone()

    def copy_frame_from(self, other: DartArm) -> None:
        """Control the same frame as ``other`` (same tip body name assumed)."""
        if other._T_tip_frame is None:
            self.reset_controlled_frame()
        else:
            self.set_controlled_frame(other.frame_name, other._T_tip_frame)

    def T_world_tip(self, copy: bool = True) -> np.ndarray:
        """Pose of the tip body (the tcp) at the skeleton's current state.

        A new array, or with ``copy=False`` the arm's own read-only one (valid until
        the joints change).
        """
        T = self._tip_matrix()
        return T.copy() if copy else T

    def body_names(self) -> list[str]:
        """Names of all bodies of the skeleton (arm and gripper)."""
        return [b.getName() for b in self.bodies()]

    def bodies(self) -> list[dart.dynamics.BodyNode]:
        """All BodyNodes of the skeleton (arm and gripper), e.g. for collision groups."""
        skel = self.skeleton
        return [skel.getBodyNode(i) for i in range(skel.getNumBodyNodes())]

    def __repr__(self) -> str:
        return (
            f"DartArm({self.source!r}, n_dofs={self.n_dofs}, tip={self.tip_body.getName()!r}, "
            f"frame={self._frame_name!r})"
        )

    # -- internals -------------------------------------------------------------------

    def _vector(self, v: np.ndarray, what: str) -> np.ndarray:
        a = np.asarray(v, dtype=float)
        if a.shape != (self.n_dofs,):
            raise ValueError(
                f"{what}: expected shape ({self.n_dofs},) for joints "
                f"{', '.join(self.joint_names)}; got shape {a.shape}"
            )
        if not math.isfinite(a.dot(a)):
            raise ValueError(f"{what}: non-finite value in {a}")
        return a

    def _tip_matrix(self) -> np.ndarray:
        """The tip body's world pose (read-only), read from DART once per configuration.

        The pose is a function of the joints alone (the base is fixed), so it is kept
        for the configuration key it was read at; a World step of the skeleton must be
        followed by :meth:`positions` or :meth:`invalidate_cache` (see the class doc).
        """
        key = self._q_key
        if key is None or key != self._T_key:
            # getTransform() is the world pose, about twice as fast as getWorldTransform()
            T = self.tip_body.getTransform().matrix()
            T.flags.writeable = False
            self._T_tip, self._T_key = T, key
            return T
        return self._T_tip

    def _apply(self, q: np.ndarray) -> None:
        """Set the chain to q unless it is already there (per the cache key)."""
        if type(q) is np.ndarray and q.dtype == _F64 and q.tobytes() == self._q_key:
            return  # the common case: the configuration set or read last (checked when it was)
        q = np.asarray(q, dtype=float)
        if q.shape != (self.n_dofs,):
            raise ValueError(f"q: expected shape ({self.n_dofs},), got shape {q.shape}")
        key = q.tobytes()
        if key != self._q_key:
            self._set(q, key)

    def _set(self, q: np.ndarray, key: bytes) -> None:
        if self._whole:
            self.skeleton.setPositions(q)
        else:  # faster than the indexed setPositions overload
            p = self._all  # the whole skeleton's positions as last set (the others stay)
            if p is None:
                p = self.skeleton.getPositions()
            p[self._dofs] = q
            self.skeleton.setPositions(p)
            self._all = p
        self._q_key = key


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
    T = _rigid_transform(T_world_base, "T_world_base")

    loader = dart.utils.DartLoader()
    for package, directory in (package_dirs or {}).items():
        loader.addPackageDirectory(package, str(Path(directory).resolve()))
    options = dart.utils.DartLoaderOptions()
    options.mDefaultRootJointType = dart.utils.DartLoaderRootJointType.FIXED
    loader.setOptions(options)
    text = None if visuals else without_visuals(path.read_text(encoding="utf-8", errors="replace"))
    with _captured_stderr() as messages:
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


def load_scene_arm(spec, visuals: bool = True, file: str = "") -> DartArm:  # type: ignore[no-untyped-def]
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


def _robot_key(spec, exc: Exception) -> str:  # type: ignore[no-untyped-def]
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
