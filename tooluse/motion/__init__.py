"""tooluse.motion: resolved-rate control of one frame of a kinematic model.

numpy + :mod:`tooluse.geometry` only; a simulator enters through the
:class:`KinematicModel` protocol and the ``on_step`` callback. Twists and
Jacobians are linear first, world frame, at the controlled frame's origin.
"""

from tooluse.motion.controller import ResolvedRateParams, rate_step
from tooluse.motion.exceptions import MotionInputError
from tooluse.motion.follow import OnStep, StopWhen, follow_path
from tooluse.motion.ik import IKParams, IKResult, configuration_cost, limit_clearance, solve_ik
from tooluse.motion.joint_moves import JointReference, follow_joint_reference, move_joints, quintic
from tooluse.motion.limits import (
    JointLimits,
    centering_gradient,
    check_joint_positions,
    limit_proximity_weights,
    limit_step_to_range,
    range_normalized_weights,
    scale_to_velocity_limits,
)
from tooluse.motion.model import KinematicModel
from tooluse.motion.paths import CartesianPath, LinePath, ScrewPath
from tooluse.motion.pseudo_inverse import DampedPinv, damped_pinv, damping_lambda2
from tooluse.motion.result import MotionResult

__all__ = [
    "CartesianPath",
    "DampedPinv",
    "IKParams",
    "IKResult",
    "JointLimits",
    "JointReference",
    "KinematicModel",
    "LinePath",
    "MotionInputError",
    "MotionResult",
    "OnStep",
    "ResolvedRateParams",
    "ScrewPath",
    "StopWhen",
    "centering_gradient",
    "check_joint_positions",
    "configuration_cost",
    "damped_pinv",
    "damping_lambda2",
    "follow_joint_reference",
    "follow_path",
    "limit_clearance",
    "limit_proximity_weights",
    "limit_step_to_range",
    "move_joints",
    "quintic",
    "range_normalized_weights",
    "rate_step",
    "scale_to_velocity_limits",
    "solve_ik",
]
