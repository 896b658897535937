"""Replaying a finished run: its folder read back, a display-only world, the 3-D viewer.

- :mod:`tooluse.sim.viewer.run_data`       a run folder (report.json + trajectory.npz + scene)
- :mod:`tooluse.sim.viewer.display_world`  the scene as a posed, never simulated DART world
                                           (:class:`ReplayWorld`; the GIF renderer
                                           :mod:`tooluse.viz.render` draws its shapes)
- :mod:`tooluse.sim.viewer.player`         ``tooluse view``: a play/pause clock and the window's
                                           callbacks
- :mod:`tooluse.sim.viewer.window`         the OSG window (imported only when one opens)
"""

from tooluse.sim.viewer.display_world import ReplayWorld, ShapeView
from tooluse.sim.viewer.player import NO_DISPLAY_MESSAGE, Player, display_problem, set_frame, view_run
from tooluse.sim.viewer.run_data import RunData, RunDirError, frame_indices, load_run, parse_size

__all__ = ["ReplayWorld", "ShapeView", "NO_DISPLAY_MESSAGE", "Player", "display_problem", "set_frame",
           "view_run", "RunData", "RunDirError", "frame_indices", "load_run", "parse_size"]
