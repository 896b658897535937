"""tooluse.transit: collision-free joint-space transits between configurations.

Sampling-based planning with OMPL (RRTConnect, then OMPL's path simplifier for
shortcutting) through a validity callable, and a rest-to-rest time
parametrization within the joint speed and acceleration limits. numpy + OMPL
only: the simulator enters through the callable (``tooluse.sim``'s kinematic
copy checks arm, hand and held object with FCL).
"""

from tooluse.transit.ompl_planner import TransitPlan, path_length, plan_transit
from tooluse.transit.timing import TimedPath, time_parametrize

__all__ = ["TimedPath", "TransitPlan", "path_length", "plan_transit", "time_parametrize"]
