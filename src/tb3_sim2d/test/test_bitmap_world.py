#!/usr/bin/env python3
"""rostest node: sim2d on a map_server bitmap world (skips when the map is absent). The scan sees the
map's walls, and driving at the wall ahead stops the robot at the contact the scan predicts."""
import math
import os
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseWithCovarianceStamped, Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Bool

from tb3_fsr.burger import load_burger
from tb3_fsr.orientation import set_yaw

LASER_X = -0.032  # base_scan behind base_footprint (Burger URDF)


class BitmapWorldTest(unittest.TestCase):
    def setUp(self):
        world = rospy.get_param("~world")
        if not os.path.exists(world):
            self.skipTest("world absent: %s" % world)
        self.collision = None
        self.truth = None
        rospy.Subscriber("collision", Bool, self.on_collision)
        rospy.Subscriber("base_pose_ground_truth", Odometry, self.on_truth)
        while not rospy.is_shutdown() and rospy.Time.now().is_zero():
            rospy.sleep(0.01)

    def on_collision(self, msg):
        self.collision = msg.data

    def on_truth(self, msg):
        self.truth = msg.pose.pose

    def test_scan_and_contact_on_the_bitmap(self):
        x, y, yaw = (rospy.get_param("~" + k) for k in ("x", "y", "yaw"))
        radius = load_burger().radius  # what sim2d.launch loads from burger.yaml
        pub = rospy.Publisher("initialpose", PoseWithCovarianceStamped, queue_size=1)
        while pub.get_num_connections() == 0:
            rospy.sleep(0.01)
        msg = PoseWithCovarianceStamped()
        msg.header.frame_id = "map"
        msg.pose.pose.position.x, msg.pose.pose.position.y = x, y
        set_yaw(msg.pose.pose.orientation, yaw)
        pub.publish(msg)
        rospy.sleep(0.5)
        self.assertAlmostEqual(self.truth.position.x, x, places=6)

        scan = rospy.wait_for_message("scan", LaserScan, timeout=10.0)
        finite = [r for r in scan.ranges if math.isfinite(r)]
        self.assertGreater(len(finite), 100)  # walls, shelves and tables around
        self.assertTrue(all(scan.range_min <= r <= scan.range_max for r in finite))
        ahead = scan.ranges[0]
        self.assertTrue(math.isfinite(ahead))
        # The wall ahead is at laser + ahead; the disc touches it (or a cell beside the beam) a radius
        # before it.
        expected = (x - LASER_X) - ahead + radius  # heading -x: the laser sits at x + 0.032
        self.assertFalse(self.collision)

        cmd = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        while cmd.get_num_connections() == 0:  # commands sent before the connection would be lost
            rospy.sleep(0.01)
        rate = rospy.Rate(20)
        end = rospy.Time.now() + rospy.Duration((ahead + 0.5) / 0.2)
        while not rospy.is_shutdown() and rospy.Time.now() < end:
            t = Twist()
            t.linear.x = 0.2
            cmd.publish(t)
            rate.sleep()
        self.assertTrue(self.collision)
        self.assertAlmostEqual(self.truth.position.x, expected, delta=0.06)
        self.assertAlmostEqual(self.truth.position.y, y, places=6)


if __name__ == "__main__":
    rospy.init_node("test_bitmap_world")
    rostest.rosrun("tb3_sim2d", "test_bitmap_world", BitmapWorldTest)
