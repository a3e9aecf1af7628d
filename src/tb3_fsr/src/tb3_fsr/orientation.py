"""Yaw <-> geometry_msgs quaternions for the Python tools (planar poses themselves: tb3_fsr.planar)."""
import math


def yaw_of(q):
    """Yaw of a geometry_msgs/Quaternion, rad in (-pi, pi]."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def quaternion_from_yaw(yaw):
    """(x, y, z, w) of a rotation by yaw about z."""
    return 0.0, 0.0, math.sin(0.5 * yaw), math.cos(0.5 * yaw)


def set_yaw(q, yaw):
    """Sets a geometry_msgs/Quaternion (anything with x, y, z, w) to the rotation by yaw about z; returns it."""
    q.x, q.y, q.z, q.w = quaternion_from_yaw(yaw)
    return q
