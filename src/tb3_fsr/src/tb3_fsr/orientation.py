"""Yaw <-> geometry_msgs quaternions for the Python tools (planar poses themselves: tb3_fsr.planar), and the
rule for poses taken from messages, the same as the C++ nodes' poseFromMsg (include/tb3_fsr/ros/conversions.h):
a finite position and a quaternion whose norm lies in [0.9, 1.1] (normalised); an all-zero or badly scaled
quaternion is a sender's bug, not a rotation."""
import math

MIN_QUATERNION_NORM = 0.9
MAX_QUATERNION_NORM = 1.1


def yaw_of(q):
    """Yaw of a unit geometry_msgs/Quaternion, rad in (-pi, pi]."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def quaternion_from_yaw(yaw):
    """(x, y, z, w) of a rotation by yaw about z."""
    return 0.0, 0.0, math.sin(0.5 * yaw), math.cos(0.5 * yaw)


def quaternion_error(q):
    """None when q passes the rule, else why not (names the quaternion and its norm)."""
    norm = math.sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w)
    if MIN_QUATERNION_NORM <= norm <= MAX_QUATERNION_NORM:  # False for NaN
        return None
    return "orientation quaternion (x %g, y %g, z %g, w %g) has norm %g, not in [%g, %g]" % (
        q.x, q.y, q.z, q.w, norm, MIN_QUATERNION_NORM, MAX_QUATERNION_NORM)


def pose_from_msg(pose):
    """((x, y, yaw), None) for a geometry_msgs/Pose that passes the rule, else (None, why not)."""
    p, q = pose.position, pose.orientation
    if not (math.isfinite(p.x) and math.isfinite(p.y)):
        return None, "position (%g, %g) is not finite" % (p.x, p.y)
    why = quaternion_error(q)
    if why:
        return None, why
    # yaw_of needs a unit quaternion: 2 (wz + xy) and 1 - 2 (y^2 + z^2) scale differently.
    n2 = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w
    yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y) / n2, 1.0 - 2.0 * (q.y * q.y + q.z * q.z) / n2)
    return (p.x, p.y, yaw), None


def set_yaw(q, yaw):
    """Sets a geometry_msgs/Quaternion (anything with x, y, z, w) to the rotation by yaw about z; returns it."""
    q.x, q.y, q.z, q.w = quaternion_from_yaw(yaw)
    return q
