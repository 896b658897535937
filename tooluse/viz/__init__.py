"""Seeing what happened: the animation of a run, the plan's causal-link graph, a 3-D replay viewer.

- :mod:`tooluse.viz.run_data`    a run folder read back (report.json + trajectory.npz + scene)
- :mod:`tooluse.viz.render`      ``run.gif`` / ``.mp4`` (matplotlib, headless)
- :mod:`tooluse.viz.plan_graph`  the plan as a causal-link graph (networkx; drawn with matplotlib)
- :mod:`tooluse.viz.viewer`      replay in DART's OSG viewer where a display exists

Nothing heavy is imported here: matplotlib and dartpy load only when a function needs them.
"""

from tooluse.viz.run_data import RunData, RunDirError, frame_indices, load_run, parse_size

__all__ = ["RunData", "RunDirError", "frame_indices", "load_run", "parse_size"]
