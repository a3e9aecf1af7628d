"""The Burger's constants for Python tools, read from config/burger.yaml (the one YAML shared with burger.h)."""
import os
from dataclasses import dataclass

import yaml

_CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "config", "burger.yaml")


@dataclass(frozen=True)
class Burger:
    radius: float
    wheel_separation: float
    wheel_radius: float
    max_linear: float
    max_angular: float
    max_wheel_rim: float
    max_linear_accel: float
    max_angular_accel: float

    def wheel_rim_speed(self, v, omega):
        """Fastest wheel rim speed for a command, m/s: |v| + (d/2)|omega| (works on scalars and arrays)."""
        return abs(v) + 0.5 * self.wheel_separation * abs(omega)


def _config_path():
    if os.path.exists(_CONFIG):
        return _CONFIG
    # Installed layout: the package's share folder, found through rospkg.
    import rospkg
    return os.path.join(rospkg.RosPack().get_path("tb3_fsr"), "config", "burger.yaml")


def load_burger(path=None):
    """Reads the `robot:` block of burger.yaml; raises ValueError naming the missing field."""
    path = path or _config_path()
    with open(path) as f:
        robot = (yaml.safe_load(f) or {}).get("robot") or {}
    fields = Burger.__dataclass_fields__
    missing = [k for k in fields if k not in robot]
    if missing:
        raise ValueError("%s: robot.%s missing" % (path, missing[0]))
    return Burger(**{k: float(robot[k]) for k in fields})
