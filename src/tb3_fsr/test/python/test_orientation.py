"""Yaw <-> quaternion helpers of the Python tools (tb3_fsr.orientation)."""
import math
from types import SimpleNamespace

import pytest

from tb3_fsr.orientation import quaternion_from_yaw, set_yaw, yaw_of


@pytest.mark.parametrize("yaw", [0.0, 0.5, -2.0, math.pi, -math.pi / 2])
def test_yaw_round_trip(yaw):
    q = set_yaw(SimpleNamespace(x=1.0, y=1.0, z=0.0, w=0.0), yaw)
    assert (q.x, q.y) == (0.0, 0.0)
    assert math.hypot(q.z, q.w) == pytest.approx(1.0)
    assert math.remainder(yaw_of(q) - yaw, 2 * math.pi) == pytest.approx(0.0, abs=1e-12)
    assert quaternion_from_yaw(yaw) == (q.x, q.y, q.z, q.w)
