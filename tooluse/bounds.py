"""Step bounds of execution, shared by the motion layer (enforced while stepping), the
recorder (per run) and the scene loader (speeds and steps refused at load time).

One motion may take at most :data:`MAX_MOTION_STEPS` control steps, one run at
most :data:`MAX_RUN_STEPS` (a recorded step costs about 1 kB of memory, so a run
stays below about 0.5 GB). The demo scenes take about 10 000 steps a run and
at most a few thousand a motion. Standard library only.
"""

__all__ = ["MAX_MOTION_STEPS", "MAX_RUN_STEPS"]

MAX_MOTION_STEPS = 100_000
MAX_RUN_STEPS = 500_000
