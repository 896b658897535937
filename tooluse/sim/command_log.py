"""A command log: the state changes a world's facade made, cut into segments at action boundaries.

While a :class:`~tooluse.sim.world.SimWorld` logs (``with world.logging() as log:``),
every facade method that changes the world appends one command: a control step
(the joint positions it set, bit for bit, and its ``dt``), or an event (``grasp``,
``release``, ``couple``, ``uncouple``, ``seat_screw``, ``update_controlled_frame``,
``set_object_pose``, ``move_block``, ``add_obstacle``) with the arguments that make it
happen again the same way (a grasp's pose in the hand, a coupling's weld). The caller
marks action boundaries (``log.mark("(pick screw1 tray1)")``); each mark starts a
:class:`Segment` and records the world's :class:`WorldState` there, the state the
segment's commands were made from. :mod:`tooluse.sim.replay` applies a log to another
world that is in that state.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

import numpy as np

from tooluse.scene import Scene

if TYPE_CHECKING:
    from tooluse.sim.world import SimWorld

__all__ = ["STATE_TOL", "WorldState", "Steps", "Event", "Segment", "CommandLog"]

#: How far (m, rad, matrix entries) a world may be from a logged state and still count as in it:
#: a replay from there is the logged motion to within rounding; any edit moves things by far more.
STATE_TOL = 1e-9


@dataclass(frozen=True)
class WorldState:
    """What a boundary check compares: the scene, the arm's joints, the pose of every object
    and block, what the hand holds, the couplings, the seated screws and the obstacles."""

    scene: Scene
    q: np.ndarray
    poses: MappingProxyType[str, np.ndarray]
    held: str | None
    couplings: frozenset[tuple[str, str]]
    seated_in: MappingProxyType[str, str]
    obstacles: frozenset[str]

    @classmethod
    def of(cls, world: SimWorld) -> WorldState:
        scene = world.scene
        names = [s.name for s in scene.screws] + [t.name for t in scene.tools] + [b.name for b in scene.blocks]
        q = np.array(world.arm.applied_positions(), dtype=float)  # (not positions(): it renews the arm's key)
        q.flags.writeable = False
        poses = {}
        for n in names:
            T = np.array(world.T_world(n), dtype=float)
            T.flags.writeable = False
            poses[n] = T
        return cls(scene, q, MappingProxyType(poses), world.held, world.couplings.pairs,
                   MappingProxyType(dict(world.seated_in)), frozenset(world.obstacles))

    def difference(self, other: WorldState, tol: float = STATE_TOL) -> str | None:
        """How ``other`` differs from this state (one line), or ``None`` if it is in it."""
        if other.scene is not self.scene and other.scene != self.scene:  # (the same geometry)
            return f"the world is of scene {other.scene.file}, logged on another scene ({self.scene.file})"
        for what, mine, theirs in (("the hand holds", self.held, other.held),
                                   ("tool-screw couplings", sorted(self.couplings), sorted(other.couplings)),
                                   ("seated screws", dict(self.seated_in), dict(other.seated_in)),
                                   ("obstacles", sorted(self.obstacles), sorted(other.obstacles))):
            if mine != theirs:
                return f"{what} {theirs!r}, logged {mine!r}"
        dq = np.abs(other.q - self.q)
        if not (dq.shape == self.q.shape and float(dq.max(initial=0.0)) <= tol):
            worst = int(np.argmax(dq)) if dq.shape == self.q.shape else -1
            return f"arm joint {worst} is {float(dq[worst]) if worst >= 0 else math.nan:.3g} rad from the logged state"
        for name, T in self.poses.items():
            dT = float(np.abs(other.poses[name] - T).max())
            if not dT <= tol:
                moved = float(np.linalg.norm(other.poses[name][:3, 3] - T[:3, 3]))
                return f"'{name}' is {moved * 1000:.4g} mm (pose entries {dT:.3g}) from its logged pose"
        return None


@dataclass
class Steps:
    """A run of consecutive control steps: the bytes of the joint positions each set (float64)
    and its ``dt``. ``collision``: the last step hit something, was put back (its key is the
    configuration it was put back to) and raised ``CollisionError(body_a, body_b, depth)``."""

    keys: list[bytes] = field(default_factory=list)
    dts: list[float] = field(default_factory=list)
    tips: list[np.ndarray | None] = field(default_factory=list)  # T_world_tip there (read-only), as read
    collision: tuple[str, str, float] | None = None

    def __len__(self) -> int:
        return len(self.keys)


@dataclass(frozen=True)
class Event:
    """A facade event: ``getattr(world, method)(*args, **kwargs)`` makes it again."""

    method: str
    args: tuple[Any, ...] = ()
    kwargs: MappingProxyType[str, Any] = field(default_factory=lambda: MappingProxyType({}))


@dataclass
class Segment:
    """The commands between two marks: ``name`` (the action), the state they start from
    (``start``) and, once the next segment begins or the log ends, the state they lead to."""

    name: str
    start: WorldState
    commands: list[Steps | Event] = field(default_factory=list)
    end: WorldState | None = None

    @property
    def n_steps(self) -> int:
        return sum(len(c) for c in self.commands if isinstance(c, Steps))

    @property
    def duration(self) -> float:
        """The simulated seconds its steps take (s)."""
        return float(sum(sum(c.dts) for c in self.commands if isinstance(c, Steps)))

    def __iter__(self) -> Iterator[Steps | Event]:
        return iter(self.commands)


class CommandLog:
    """The segments one world logged (see the module doc); appended to by its facade only."""

    def __init__(self, world: SimWorld, name: str = "") -> None:
        self._world = world
        self.segments: list[Segment] = [Segment(name, WorldState.of(world))]
        self.closed = False
        self._steps: Steps | None = None  # the run of steps being appended to, if the last command is one

    @property
    def current(self) -> Segment:
        return self.segments[-1]

    @property
    def n_steps(self) -> int:
        return sum(s.n_steps for s in self.segments)

    def mark(self, name: str) -> Segment:
        """An action boundary: the commands from here on form a segment named ``name``,
        starting from the world's state now. An empty segment before it is renamed instead."""
        if self.closed:
            raise ValueError("the command log is closed: mark() only while the world logs")
        seg = self.current
        if not seg.commands:
            seg.name = name
            return seg
        seg.end = WorldState.of(self._world)
        self.segments.append(Segment(name, seg.end))
        self._steps = None
        return self.current

    def segment(self, name: str) -> Segment:
        """The first segment named ``name`` (KeyError naming the segments there are)."""
        for seg in self.segments:
            if seg.name == name:
                return seg
        raise KeyError(f"no segment {name!r} in the command log; segments: {[s.name for s in self.segments]}")

    def close(self) -> None:
        """The world stops logging: the last segment's end state is taken."""
        if not self.closed:
            self.current.end = WorldState.of(self._world)
            self.closed, self._steps = True, None

    # -- appended by the facade ---------------------------------------------------------
    def step(self, key: bytes, dt: float, T_world_tip: np.ndarray | None = None) -> None:
        """A control step set the joints to ``key`` (float64 bytes) for ``dt``; the tip is at
        ``T_world_tip`` there (the arm's read-only array, kept by reference)."""
        steps = self._steps
        if steps is None:
            steps = self._steps = Steps()
            self.current.commands.append(steps)
        steps.keys.append(key)
        steps.dts.append(dt)
        steps.tips.append(T_world_tip)

    def collided(self, key: bytes, dt: float, body_a: str, body_b: str, depth: float) -> None:
        """A control step hit ``body_a``/``body_b`` and was put back to ``key``."""
        self.step(key, dt)
        assert self._steps is not None
        self._steps.collision = (body_a, body_b, depth)
        self._steps = None

    def event(self, method: str, *args: Any, **kwargs: Any) -> None:
        self.current.commands.append(Event(method, args, MappingProxyType(kwargs)))
        self._steps = None
