"""tooluse.motion.line_planning: plan a joint chain inside the ranges along a Cartesian line.

Resolved-rate control picks the arm's posture one step at a time; these modules
pick it for the whole path before the arm moves:

- :mod:`~tooluse.motion.line_planning.chain_planner`: :func:`plan_path` (the beam
  search over the self-motion at each waypoint, then the timing) and
  :func:`follow_planned` (plan, then follow with the chain as null-space reference);
- :mod:`~tooluse.motion.line_planning.chain_search`: the search's steps (waypoints,
  carrying a layer to the next waypoint, branching, penalties, the beam);
- :mod:`~tooluse.motion.line_planning.self_motion`: configurations that keep one
  pose (projection onto a pose, steps along the null space, tracing);
- :mod:`~tooluse.motion.line_planning.joint_reference`: the planned chain over path
  time, as the null-space input of :func:`tooluse.motion.follow.follow_path`.
"""

from tooluse.motion.line_planning.chain_planner import (
    PlannedPath,
    RedundancyParams,
    follow_planned,
    plan_path,
)
from tooluse.motion.line_planning.joint_reference import JointReference

__all__ = ["JointReference", "PlannedPath", "RedundancyParams", "follow_planned", "plan_path"]
