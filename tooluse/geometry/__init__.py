"""tooluse.geometry: rotations, transforms, pose errors, interpolation (numpy only).

Conventions (DEVELOPERS.md): transforms ``T_<to>_<from>`` are 4x4 arrays; RPY is
``R = Rz(yaw) Ry(pitch) Rx(roll)``; quaternions are ``wxyz``; twists and pose
errors are linear first, in world coordinates.
"""

from tooluse.geometry.pose_error import (
    axis_angle_between,
    orientation_error,
    pose_error,
    position_error,
)
from tooluse.geometry.exceptions import GeometryError
from tooluse.geometry.interpolation import interpolate_pose
from tooluse.geometry.rotations import (
    check_rotation,
    cross3,
    matrix_from_quaternion_wxyz,
    matrix_from_rpy,
    quaternion_wxyz_from_matrix,
    rotation_about_axis,
    rpy_from_matrix,
    skew,
    so3_exp,
    so3_log,
)
from tooluse.geometry.transforms import (
    check_transform,
    check_vector3,
    invert_transform,
    make_transform,
    pose_vector,
    rotation,
    transform_from_xyz_rpy_deg,
    translation,
)

__all__ = [
    "GeometryError",
    "axis_angle_between",
    "check_rotation",
    "check_transform",
    "check_vector3",
    "cross3",
    "interpolate_pose",
    "invert_transform",
    "make_transform",
    "matrix_from_quaternion_wxyz",
    "matrix_from_rpy",
    "orientation_error",
    "pose_error",
    "pose_vector",
    "position_error",
    "quaternion_wxyz_from_matrix",
    "rotation",
    "rotation_about_axis",
    "rpy_from_matrix",
    "skew",
    "so3_exp",
    "so3_log",
    "transform_from_xyz_rpy_deg",
    "translation",
]
