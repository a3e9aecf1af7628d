"""tb3_fsr.orientation: the yaw <-> quaternion helpers of the Python tools, and the pose rule of the Python
nodes (pose_from_msg), the same as the C++ poseFromMsg: finite position, quaternion norm in [0.9, 1.1]
(normalised), anything else refused with a reason."""
import math
from types import SimpleNamespace

import pytest
from geometry_msgs.msg import Pose

from tb3_fsr.orientation import pose_from_msg, quaternion_from_yaw, set_yaw, yaw_of


@pytest.mark.parametrize("yaw", [0.0, 0.5, -2.0, math.pi, -math.pi / 2])
def test_yaw_round_trip(yaw):
    q = set_yaw(SimpleNamespace(x=1.0, y=1.0, z=0.0, w=0.0), yaw)
    assert (q.x, q.y) == (0.0, 0.0)
    assert math.hypot(q.z, q.w) == pytest.approx(1.0)
    assert math.remainder(yaw_of(q) - yaw, 2 * math.pi) == pytest.approx(0.0, abs=1e-12)
    assert quaternion_from_yaw(yaw) == (q.x, q.y, q.z, q.w)



def pose(x, y, qx=0.0, qy=0.0, qz=0.0, qw=1.0):
    p = Pose()
    p.position.x, p.position.y = x, y
    p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = qx, qy, qz, qw
    return p


def test_unit_and_near_unit_quaternions_are_normalised():
    yaw = 2.0
    for scale in (1.0, 0.9, 1.05, 1.1):
        got, why = pose_from_msg(pose(1.0, -2.0, qz=scale * math.sin(yaw / 2), qw=scale * math.cos(yaw / 2)))
        assert why is None
        assert got[:2] == (1.0, -2.0)
        assert got[2] == pytest.approx(yaw, abs=1e-12)


@pytest.mark.parametrize("q, words", [
    ((0.0, 0.0, 0.0, 0.0), "norm 0,"),
    ((0.0, 0.0, 0.0, 0.89), "norm 0.89"),
    ((0.0, 0.0, 0.0, 1.11), "norm 1.11"),
    ((0.0, 0.0, float("nan"), 1.0), "norm nan"),
    ((0.0, 0.0, 0.0, float("inf")), "norm inf"),
])
def test_quaternions_that_are_no_rotation_are_refused(q, words):
    got, why = pose_from_msg(pose(0.0, 0.0, *q))
    assert got is None
    assert "quaternion" in why and words in why and "[0.9, 1.1]" in why


def test_non_finite_positions_are_refused():
    got, why = pose_from_msg(pose(float("nan"), 0.0))
    assert got is None and "position" in why and "not finite" in why
