#!/usr/bin/env python3
"""rostest node: mission_markers draws the footprint at once, then the driven path (points 1 cm apart or
more), the desired pose, point B and its reference from /controller/reference; a new /plan restarts the path."""
import math
import unittest

import rospy
import rostest
from nav_msgs.msg import Path
from visualization_msgs.msg import MarkerArray

from tb3_fsr.burger import load_burger
from tb3_fsr.msg import ControllerReference


class MissionMarkersTest(unittest.TestCase):
    def setUp(self):
        self.latest = None
        rospy.Subscriber("/mission/markers", MarkerArray, self.on_markers, queue_size=10)
        self.ref_pub = rospy.Publisher("/controller/reference", ControllerReference, queue_size=100)
        self.plan_pub = rospy.Publisher("/plan", Path, queue_size=1)
        for pub in (self.ref_pub, self.plan_pub):
            while pub.get_num_connections() == 0 and not rospy.is_shutdown():
                rospy.sleep(0.05)

    def on_markers(self, m):
        self.latest = {mk.ns: mk for mk in m.markers}

    def wait_for(self, predicate, timeout=10.0):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while rospy.Time.now() < deadline and not (self.latest and predicate(self.latest)):
            rospy.sleep(0.05)
        self.assertTrue(self.latest and predicate(self.latest), "markers: %s" % self.latest)
        return self.latest

    def reference(self, x, y):
        r = ControllerReference(controller="iofl")
        r.pose.x, r.pose.y = x, y
        r.desired.x, r.desired.y, r.desired.theta = 2.0, 1.0, math.pi / 2
        r.b_point.x, r.b_point.y = x + 0.08, y
        r.b_reference.x, r.b_reference.y = x + 0.09, y + 0.01
        self.ref_pub.publish(r)

    def test_markers(self):
        fp = self.wait_for(lambda m: "footprint" in m)["footprint"]
        self.assertEqual(fp.header.frame_id, "base_footprint")
        radius = load_burger().radius
        for p in fp.points:
            self.assertAlmostEqual(math.hypot(p.x, p.y), radius, places=6)
        for k in range(21):  # 6 mm steps: every other one is stored
            self.reference(0.006 * k, 0.0)
            rospy.sleep(0.01)
        m = self.wait_for(lambda m: "driven_path" in m and len(m["driven_path"].points) == 11)
        self.assertAlmostEqual(m["driven_path"].points[-1].x, 0.12, places=6)
        self.assertEqual(m["driven_path"].header.frame_id, "map")
        self.assertAlmostEqual(m["desired_pose"].pose.position.x, 2.0)
        self.assertAlmostEqual(m["desired_pose"].pose.orientation.z, math.sin(math.pi / 4))
        self.assertAlmostEqual(m["b_point"].pose.position.x, 0.20)
        self.assertAlmostEqual(m["b_reference"].pose.position.y, 0.01)
        self.plan_pub.publish(Path())
        rospy.sleep(0.3)
        self.reference(1.0, 1.0)
        m = self.wait_for(lambda m: len(m["driven_path"].points) == 1)
        self.assertAlmostEqual(m["driven_path"].points[0].x, 1.0)


if __name__ == "__main__":
    rospy.init_node("test_mission_markers")
    rostest.rosrun("tb3_fsr", "test_mission_markers", MissionMarkersTest)
