"""Exact laser scans of a world made of line segments, for the mapping tests (no simulator needed)."""
import math

import numpy as np


def box(x0, y0, x1, y1):
    """The four sides of an axis-aligned rectangle."""
    return [(x0, y0, x1, y0), (x1, y0, x1, y1), (x1, y1, x0, y1), (x0, y1, x0, y0)]


class SegmentWorld:
    def __init__(self, segments):
        self.segments = np.asarray(segments, dtype=np.float64).reshape(-1, 4)

    def scan(self, pose, beams=360, range_max=3.5, noise=0.0, rng=None):
        """Ranges of a full turn of beams from pose (x, y, yaw), +inf beyond range_max."""
        heading = pose[2] + np.arange(beams) * 2.0 * math.pi / beams
        dx, dy = np.cos(heading)[:, None], np.sin(heading)[:, None]
        x1, y1, x2, y2 = (self.segments[:, i][None, :] for i in range(4))
        ex, ey = x2 - x1, y2 - y1
        qx, qy = x1 - pose[0], y1 - pose[1]
        den = dx * ey - dy * ex
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (qx * ey - qy * ex) / den
            u = (qx * dy - qy * dx) / den
        hit = (np.abs(den) > 1e-12) & (t > 0.0) & (u >= 0.0) & (u <= 1.0)
        ranges = np.where(hit, t, np.inf).min(axis=1)
        if noise > 0.0:
            ranges = ranges + rng.normal(0.0, noise, beams)
        ranges[ranges > range_max] = np.inf
        return ranges


def room_world():
    """A 6 m x 4 m room with a box and a pillar."""
    return SegmentWorld(box(-3.0, -2.0, 3.0, 2.0) + box(0.5, 0.3, 1.2, 0.9) + box(-1.5, -1.2, -1.1, -0.8))


def loop_trajectory(waypoints, dt=0.2, v=0.22, omega_max=1.0):
    """Poses every dt of a turn-then-go drive through the waypoints, starting at the first one."""
    pose = (waypoints[0][0], waypoints[0][1], 0.0)
    poses = []
    for wx, wy in waypoints[1:]:
        while math.hypot(wx - pose[0], wy - pose[1]) > 0.05:
            err = math.remainder(math.atan2(wy - pose[1], wx - pose[0]) - pose[2], 2 * math.pi)
            speed, omega = (0.0, max(-omega_max, min(omega_max, 3 * err))) if abs(err) > 0.3 else (v, 2 * err)
            pose = (pose[0] + speed * dt * math.cos(pose[2]), pose[1] + speed * dt * math.sin(pose[2]),
                    math.remainder(pose[2] + omega * dt, 2 * math.pi))
            poses.append(pose)
    return poses
