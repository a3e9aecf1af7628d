#!/usr/bin/env python3
"""rostest node: with noise on, the laser's ranges scatter about the true walls (sigma 0.01 m) and the
odometry drifts from the ground truth by centimetres over a metre, while the truth stays exact."""
import math
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan


class NoiseTest(unittest.TestCase):
    def test_laser_and_odometry_noise(self):
        while not rospy.is_shutdown() and rospy.Time.now().is_zero():
            rospy.sleep(0.01)
        # The robot stands at the room's centre, facing +x; the laser is 0.032 m behind the centre. Beam i
        # meets the wall x = 3 at 3.032 / cos(angle), within range for |angle| < 30 deg.
        errors = []
        for _ in range(3):
            scan = rospy.wait_for_message("scan", LaserScan, timeout=10.0)
            for i in list(range(0, 30)) + list(range(331, 360)):
                a = scan.angle_min + i * scan.angle_increment
                errors.append(scan.ranges[i] - 3.032 / math.cos(a))
        mean = sum(errors) / len(errors)
        sigma = math.sqrt(sum((e - mean) ** 2 for e in errors) / len(errors))
        self.assertLess(abs(mean), 0.003)
        self.assertAlmostEqual(sigma, 0.01, delta=0.003)

        cmd = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        while cmd.get_num_connections() == 0:  # commands sent before the connection would be lost
            rospy.sleep(0.01)
        rate = rospy.Rate(20)
        end = rospy.Time.now() + rospy.Duration(5.0)  # 1 m at 0.2 m/s
        while not rospy.is_shutdown() and rospy.Time.now() < end:
            t = Twist()
            t.linear.x = 0.2
            cmd.publish(t)
            rate.sleep()
        rospy.sleep(0.7)  # the watchdog stops the robot
        odom = rospy.wait_for_message("odom", Odometry, timeout=5.0).pose.pose.position
        truth = rospy.wait_for_message("base_pose_ground_truth", Odometry, timeout=5.0).pose.pose.position
        self.assertAlmostEqual(truth.y, 0.0, places=9)  # the true motion is exact
        self.assertGreater(truth.x, 0.9)
        drift = math.hypot(odom.x - truth.x, odom.y - truth.y)  # odom starts at the true start (the origin)
        self.assertGreater(drift, 1e-4)
        self.assertLess(drift, 0.15)


if __name__ == "__main__":
    rospy.init_node("test_noise")
    rostest.rosrun("tb3_sim2d", "test_noise", NoiseTest)
