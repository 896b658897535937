"""The robot arm in DART: drive its chain, read poses and Jacobians (:class:`DartArm`).

:class:`DartArm` is the kinematic model the motion layer drives (loading a URDF into
one: tooluse.sim.arm_loading). Conventions (DEVELOPERS.md): 4x4 transforms
``T_<to>_<from>``; Jacobians and twists are **linear rows first**, in world
coordinates, at the controlled frame's origin. DART's own Jacobians are angular
first; this module is the one place that swaps.

The controlled frame is the tip body (``tcp``) unless :meth:`DartArm.set_controlled_frame`
attaches an offset frame to it (the tip of a grasped tool or screw: tooluse.sim.grasp).

DART traps handled here (see the dartpy notes): URDF joint limits are not enforced
by default; a wrong-size ``setPositions`` is silently ignored; ``getWorldTransform``
is twice as slow from Python as ``getTransform()`` (same result, world frame).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import dartpy as dart
import numpy as np

from tooluse.sim.arm_chain import RobotModelError, arm_chain
from tooluse.sim.dart_stderr import captured_stderr

__all__ = ["RobotModelError", "DartArm", "rigid_transform"]

_I4 = np.eye(4)
_I4.flags.writeable = False
_F64 = np.dtype(float)
# DART rows [wx wy wz vx vy vz] -> ours [vx vy vz wx wy wz]
_LINEAR_FIRST = np.array([3, 4, 5, 0, 1, 2], dtype=np.intp)


def rigid_transform(T: np.ndarray, what: str) -> np.ndarray:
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
        tip, movable, locked = arm_chain(skeleton, base_link, tip_link, locked_joints, self.source)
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
        #: Name of the controlled frame (the tip link, or the one given to set_controlled_frame).
        self.frame_name: str = tip_link
        self._T_tip_frame: np.ndarray | None = None
        self._offset = np.zeros(3)
        self.set_velocity_commands(np.zeros(self.n_dofs))

    # -- the kinematic model protocol ------------------------------------------------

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

    def set_positions_bytes(self, key: bytes, T_world_tip: np.ndarray | None = None) -> None:
        """Set the chain from the bytes of its float64 joint positions, unchecked: bytes that
        :meth:`applied_positions_bytes` gave before (a replay, tooluse.sim.replay); they
        become this arm's key, the very object. ``T_world_tip``: the tip's pose there as
        :meth:`T_world_tip` of an arm of the same skeleton gave it (read-only), kept instead
        of read from DART (the pose is a function of the joints: the same bits)."""
        self._set(np.frombuffer(key), key)
        if T_world_tip is not None:
            self._T_tip, self._T_key = T_world_tip, key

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
        T = rigid_transform(T_tip_frame, f"T_tip_frame of controlled frame '{name}'")
        T.flags.writeable = False
        self.frame_name = name
        self._T_tip_frame = T
        self._offset = T[:3, 3].copy()

    def reset_controlled_frame(self) -> None:
        """Control the tip body itself again."""
        self.frame_name = self.tip_body.getName()
        self._T_tip_frame = None
        self._offset = np.zeros(3)

    def kinematic_copy(self) -> DartArm:
        """A second arm on a clone of the skeleton, at the same joints and controlled frame.

        For goal selection and dry runs: ``forward``/``jacobian`` set the skeleton's
        joints, so they must never run on an arm that a World is stepping.
        """
        copy = self.clone(f"{self.source} (kinematic copy)")
        copy.set_positions(self.positions())
        copy.copy_frame_from(self)
        return copy

    def clone(self, source: str | None = None) -> DartArm:
        """A new arm on a clone of the skeleton (its bodies, joints and their positions, as
        they are now), the same chain, controlling the tip body; named ``source``."""
        return DartArm(self.clone_skeleton(), self._base_link, self.tip_body.getName(), self._locked,
                       source=self.source if source is None else source)

    def clone_skeleton(self) -> Any:
        """A clone of the arm's skeleton (DART's load warnings, which clone() repeats, are dropped)."""
        with captured_stderr():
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
            f"frame={self.frame_name!r})"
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
