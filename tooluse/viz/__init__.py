"""Drawing what happened: the animation of a run and the plan's causal-link graph.

- :mod:`tooluse.viz.render`      ``run.gif`` / ``.mp4`` (matplotlib, headless)
- :mod:`tooluse.viz.plan_graph`  the plan as a causal-link graph (networkx; drawn with matplotlib)

A run folder read back, its display world and the 3-D replay viewer live together in
:mod:`tooluse.sim.viewer` (they need DART). Nothing heavy is imported here: matplotlib
and dartpy load only when a function needs them.
"""

__all__: list[str] = []
