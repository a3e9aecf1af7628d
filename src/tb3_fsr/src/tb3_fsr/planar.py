"""Planar poses (x, y, yaw) for the Python tools: the counterpart of the core's tb3_fsr/pose.h."""
import math


def normalize_angle(angle):
    """Angle in (-pi, pi]."""
    a = math.remainder(angle, 2.0 * math.pi)  # [-pi, pi]
    return a + 2.0 * math.pi if a <= -math.pi else a


def angle_diff(a, b):
    return normalize_angle(a - b)


def compose(a, b):
    """a ⊕ b: the pose b, given in the frame of a, expressed in a's parent frame."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return (a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], normalize_angle(a[2] + b[2]))


def inverse(p):
    c, s = math.cos(p[2]), math.sin(p[2])
    return (-c * p[0] - s * p[1], s * p[0] - c * p[1], normalize_angle(-p[2]))


def relative(frame, p):
    """The pose p expressed in the frame of `frame`."""
    return compose(inverse(frame), p)
