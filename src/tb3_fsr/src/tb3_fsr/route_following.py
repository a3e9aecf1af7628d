"""The mapping run's route: waypoints from a YAML file, driven by a simple turn-then-go follower.

Route file (map frame, metres):

    waypoints:
      - [x, y]
      - ...

The follower turns on the spot while the heading error is large, then drives with proportional heading
correction; it picks the angular rate first and the forward speed within what the wheels have left (the rim
speed |v| + |omega| * separation / 2 stays within the Burger's limit).
"""
import math
from dataclasses import dataclass

import yaml

from tb3_fsr.burger import load_burger
from tb3_fsr.planar import angle_diff

_BURGER = load_burger()


class RouteError(ValueError):
    pass


def load_route(path):
    """Waypoints [(x, y), ...] from a route YAML; RouteError names the file and the problem."""
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except OSError as e:
        raise RouteError("%s: cannot read the route: %s" % (path, e.strerror))
    except yaml.YAMLError as e:
        raise RouteError("%s: malformed YAML: %s" % (path, str(e).replace("\n", " ")))
    if not isinstance(doc, dict) or "waypoints" not in doc:
        raise RouteError("%s: field 'waypoints' missing" % path)
    points = doc["waypoints"]
    if not isinstance(points, list) or not points:
        raise RouteError("%s: field 'waypoints' must be a non-empty list of [x, y]" % path)
    route = []
    for i, p in enumerate(points):
        if (not isinstance(p, list) or len(p) != 2 or
                not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in p)):
            raise RouteError("%s: field 'waypoints' entry %d must be [x, y] with finite numbers, got %r" % (path, i, p))
        route.append((float(p[0]), float(p[1])))
    return route


@dataclass
class FollowerParams:
    max_linear: float = _BURGER.max_linear              # m/s
    max_angular: float = 1.5                            # rad/s, below the Burger's so scans do not smear in turns
    max_wheel_rim: float = _BURGER.max_wheel_rim        # m/s
    wheel_separation: float = _BURGER.wheel_separation  # m
    k_linear: float = 1.0           # 1/s, speed per metre to the waypoint
    k_angular: float = 2.5          # 1/s, turn rate per radian of heading error
    turn_in_place: float = 0.5      # rad, heading error above which the robot turns on the spot
    tolerance: float = 0.1          # m, a waypoint counts as reached within this distance

    def validate(self):
        for name, value in vars(self).items():
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0.0):
                raise ValueError("follower parameter %s must be a positive number, got %r" % (name, value))


class RouteFollower:
    def __init__(self, waypoints, params=None):
        if not waypoints:
            raise ValueError("a route needs at least one waypoint")
        self.waypoints = list(waypoints)
        self.params = params or FollowerParams()
        self.params.validate()
        self.index = 0

    @property
    def done(self):
        return self.index >= len(self.waypoints)

    @property
    def target(self):
        return None if self.done else self.waypoints[self.index]

    def skip(self):
        """Gives up the current waypoint (the driver's timeout)."""
        self.index += 1

    def command(self, pose):
        """(v, omega) towards the current waypoint from pose (x, y, yaw); advances past reached waypoints
        and returns (0, 0) once the route is done."""
        p = self.params
        while not self.done:
            tx, ty = self.waypoints[self.index]
            dist = math.hypot(tx - pose[0], ty - pose[1])
            if dist > p.tolerance:
                break
            self.index += 1
        if self.done:
            return 0.0, 0.0
        error = angle_diff(math.atan2(ty - pose[1], tx - pose[0]), pose[2])
        omega = max(-p.max_angular, min(p.max_angular, p.k_angular * error))
        if abs(error) > p.turn_in_place:
            return 0.0, omega
        wheel_left = max(0.0, p.max_wheel_rim - abs(omega) * p.wheel_separation / 2.0)
        v = min(p.max_linear, p.k_linear * dist, wheel_left)
        return v, omega
