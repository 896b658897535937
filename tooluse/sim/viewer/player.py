"""``tooluse view RUN_DIR``: replay a run in DART's OSG viewer, with play/pause and a timeline.

The state of the replay is a :class:`Player` (pure Python: a clock over the recorded
times, playing or paused, a speed); each redraw of the window asks it for the current
trajectory row and poses the display world there (:func:`set_frame`). Keys: space or
``p`` play/pause, left/right one second back/forward, up/down speed x2 / /2,
``,``/``.`` one control step, ``0``..``9`` jump to 0 %..90 % of the run, home/end.
The timeline is a bar in front of the table with a marker at the current time.

Without a display (``DISPLAY`` unset on Linux) nothing is opened:
:func:`display_problem` says why and the CLI exits with code 2.
"""

from __future__ import annotations

import logging
import os
import socket
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from tooluse.sim.viewer.run_data import RunData, load_run

__all__ = ["NO_DISPLAY_MESSAGE", "display_problem", "Player", "set_frame", "view_run"]

log = logging.getLogger(__name__)

NO_DISPLAY_MESSAGE = (
    "tooluse: no display (DISPLAY is not set): view needs a desktop; "
    "use `tooluse render RUN_DIR` for a GIF"
)


def display_problem(environ: dict[str, str] | None = None, platform: str | None = None,
                    x_server_problem: Callable[[str], str | None] | None = None) -> str | None:
    """Why no window can open here (one line), or None. OSG uses X11 on Linux and the BSDs:
    DISPLAY must be set and its X server must accept a connection (else OSG prints its
    failures and returns as if the window had been closed)."""
    env = os.environ if environ is None else environ
    plat = sys.platform if platform is None else platform
    if plat.startswith(("win", "darwin")):
        return None
    display = env.get("DISPLAY")
    if not display:
        return NO_DISPLAY_MESSAGE
    problem = (x_server_problem or x_server_unreachable)(display)
    if problem is None:
        return None
    return (f"tooluse: no display (cannot connect to the X server of DISPLAY={display!r}: {problem}): "
            f"view needs a desktop; use `tooluse render RUN_DIR` for a GIF")


def x_server_unreachable(display: str, timeout_s: float = 2.0) -> str | None:
    """Why the X server of ``display`` (``[host]:N[.S]``) takes no connection, or None.

    Local displays (no host, or ``unix``) are the socket ``/tmp/.X11-unix/XN`` (or its
    abstract twin on Linux); others are TCP port 6000 + N on the host (SSH forwarding)."""
    host, sep, rest = display.rpartition(":")
    number = rest.split(".", 1)[0]
    if not sep or not number.isdigit():
        return "not of the form [host]:N"
    if host in ("", "unix"):
        path = f"/tmp/.X11-unix/X{number}"
        targets: list[Any] = [path, "\0" + path] if sys.platform.startswith("linux") else [path]
        family = socket.AF_UNIX
    else:
        family = socket.AF_INET6 if ":" in host else socket.AF_INET
        targets = [(host.strip("[]"), 6000 + int(number))]
    last = "no server"
    for target in targets:
        try:
            with socket.socket(family, socket.SOCK_STREAM) as sock:
                sock.settimeout(timeout_s)
                sock.connect(target)
                return None
        except OSError as exc:
            last = exc.strerror or str(exc)
    return last


class Player:
    """A play/pause clock over the recorded times ``time`` (ascending, seconds)."""

    def __init__(self, time_s: np.ndarray, speed: float = 1.0) -> None:
        self.time = np.asarray(time_s, dtype=float)
        self.t = float(self.time[0])
        self.speed = speed
        self.playing = True

    @property
    def index(self) -> int:
        """The trajectory row shown: the last one recorded at or before the clock."""
        return int(np.clip(np.searchsorted(self.time, self.t + 1e-12, side="right") - 1, 0, len(self.time) - 1))

    @property
    def fraction(self) -> float:
        span = self.time[-1] - self.time[0]
        return float((self.t - self.time[0]) / span) if span > 0 else 1.0

    def advance(self, wall_dt: float) -> None:
        """Move the clock by ``wall_dt`` wall seconds times the speed (if playing); stop at the end."""
        if self.playing:
            self.seek_time(self.t + wall_dt * self.speed)
            if self.t >= self.time[-1]:
                self.playing = False

    def seek_time(self, t: float) -> None:
        self.t = float(np.clip(t, self.time[0], self.time[-1]))

    def seek_fraction(self, f: float) -> None:
        self.seek_time(self.time[0] + f * (self.time[-1] - self.time[0]))

    def step(self, rows: int) -> None:
        self.playing = False
        self.t = float(self.time[int(np.clip(self.index + rows, 0, len(self.time) - 1))])

    def key(self, name: str) -> None:
        """Apply a key (names as in :data:`tooluse.sim.viewer.window.KEY_NAMES`)."""
        if name in ("space", "p"):
            if not self.playing and self.t >= self.time[-1]:
                self.t = float(self.time[0])  # play again from the start
            self.playing = not self.playing
        elif name in ("left", "right"):
            self.seek_time(self.t + (1.0 if name == "right" else -1.0) * max(1.0, self.speed))
        elif name in ("up", "down"):
            self.speed = float(np.clip(self.speed * (2.0 if name == "up" else 0.5), 0.125, 64.0))
        elif name in (",", "."):
            self.step(1 if name == "." else -1)
        elif name == "home":
            self.seek_fraction(0.0)
        elif name == "end":
            self.seek_fraction(1.0)
        elif name.isdigit():
            self.seek_fraction(int(name) / 10)


def set_frame(replay: Any, run: RunData, k: int) -> None:
    """Pose ``replay`` (a :class:`tooluse.sim.viewer.display_world.ReplayWorld`) at trajectory row ``k``."""
    replay.set_state(run.traj["q"][k], run.object_poses(k))


def _timeline_bar(replay: Any) -> Callable[[float], None]:
    """A bar along the table's front edge and a marker; returns a function placing the marker."""
    table = replay.scene.table
    cx, cy, _ = table.pose.xyz
    sx, sy, _ = table.size
    x, z = cx + sx / 2 + 0.04, table.top_z + 0.01
    y0, y1 = cy - sy / 2 * 0.9, cy + sy / 2 * 0.9
    T = np.eye(4)
    T[:3, 3] = (x, (y0 + y1) / 2, z)
    replay.add_marker_frame("timeline", "box", (0.01, y1 - y0, 0.01), T, (0.3, 0.3, 0.3))
    marker = replay.add_marker_frame("timeline_marker", "sphere", (0.02,), T, (0.9, 0.3, 0.1))

    def place(fraction: float) -> None:
        Tm = T.copy()
        Tm[1, 3] = y0 + fraction * (y1 - y0)  # the camera looks from +x: time runs left to right
        marker.setTranslation(Tm[:3, 3])

    return place


def view_run(run_dir: str | Path, scene_file: str | Path | None = None,
             say: Callable[[str], None] = print) -> None:
    """Open the viewer on a run folder and block until its window is closed."""
    from tooluse.sim.viewer.window import open_window
    from tooluse.sim.viewer.display_world import ReplayWorld

    run = load_run(run_dir)
    scene = run.load_scene(scene_file)
    replay = ReplayWorld(scene)
    run.check_matches(replay.arm.n_dofs, replay.object_names, scene.file)
    t = run.traj["time"]
    player = Player(t, speed=max(1.0, float(t[-1] - t[0]) / 20.0))
    place_marker = _timeline_bar(replay)
    state = {"wall": time.perf_counter(), "action": -2}

    def refresh() -> None:
        now = time.perf_counter()
        player.advance(now - state["wall"])
        state["wall"] = now
        k = player.index
        set_frame(replay, run, k)
        place_marker(player.fraction)
        a, name = run.action_at(k)
        if a != state["action"]:
            state["action"] = a
            say(f"t = {t[k]:6.2f} s  [{a + 1}/{len(run.actions)}] {name}")

    open_window(
        replay.world, refresh, player.key,
        instructions=[
            f"tooluse view {run.run_dir}: {len(run.actions)} actions, {t[-1]:.1f} s simulated",
            "space/p: play/pause   left/right: -/+ 1 s   up/down: speed x2 / /2   ,/.: one step",
            "0..9: jump to 0%..90% of the run   home/end: start/end (the bar in front: the timeline)",
        ],
    )
