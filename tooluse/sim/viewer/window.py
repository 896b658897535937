"""A window of DART's OSG viewer that replays a posed (never stepped) world.

Only the window lives here (dartpy is imported only under ``tooluse.sim``); what to
show at each redraw and what a key does are the caller's callbacks
(:mod:`tooluse.sim.viewer.player`). The bindings of dartpy 6.20 offer no ImGui widget that
Python can subclass (``ImGuiWidget`` has no constructor), so the timeline is keyboard
driven and drawn in the scene as a bar with a moving marker.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import dartpy as dart
import numpy as np

__all__ = ["KEY_NAMES", "open_window"]

_G = dart.gui.osg.GUIEventAdapter
#: OSG key codes -> the names the callbacks get
KEY_NAMES = {
    int(_G.KEY_Space): "space", int(_G.KEY_Left): "left", int(_G.KEY_Right): "right",
    int(_G.KEY_Up): "up", int(_G.KEY_Down): "down", int(_G.KEY_Home): "home", int(_G.KEY_End): "end",
    **{ord(c): c for c in "0123456789p[],."},
}


class _ReplayNode(dart.gui.osg.WorldNode):
    """Calls ``on_refresh()`` before every redraw (the world is never simulated)."""

    def __init__(self, world, on_refresh: Callable[[], None]) -> None:
        super().__init__(world)
        self._on_refresh = on_refresh

    def customPreRefresh(self) -> None:  # noqa: N802 (DART's name)
        self._on_refresh()


class _Keys(dart.gui.osg.GUIEventHandler):
    def __init__(self, on_key: Callable[[str], None]) -> None:
        super().__init__()
        self._on_key = on_key

    def handle(self, ea, aa) -> bool:
        if ea.getEventType() != _G.KEYDOWN:
            return False
        name = KEY_NAMES.get(int(ea.getKey()))
        if name is None:
            return False
        self._on_key(name)
        return True


def open_window(
    world,
    on_refresh: Callable[[], None],
    on_key: Callable[[str], None],
    instructions: Sequence[str] = (),
    eye: Sequence[float] = (1.6, -1.4, 1.1),
    center: Sequence[float] = (0.3, 0.0, 0.15),
    size: tuple[int, int] = (1280, 800),
) -> None:
    """Open the viewer on ``world`` and block until the window is closed."""
    node = _ReplayNode(world, on_refresh)
    viewer = dart.gui.osg.Viewer()
    viewer.allowSimulation(False)  # the default space key would step the world
    viewer.addWorldNode(node)
    viewer.addEventHandler(_Keys(on_key))
    for line in instructions:
        viewer.addInstructionText(line + "\n")
    viewer.setUpViewInWindow(0, 0, int(size[0]), int(size[1]))
    viewer.setCameraHomePosition(np.array(eye, dtype=float), np.array(center, dtype=float),
                                 np.array([0.0, 0.0, 1.0]))
    viewer.run()
