#!/usr/bin/env python3
"""rostest node: in wall-clock mode (no use_sim_time) sim2d stamps its messages with the wall clock and
publishes no /clock."""
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry


class WallClockTest(unittest.TestCase):
    def test_stamps_follow_the_wall_clock(self):
        for _ in range(20):
            msg = rospy.wait_for_message("odom", Odometry, timeout=10.0)
            lag = (rospy.Time.now() - msg.header.stamp).to_sec()
            self.assertGreaterEqual(lag, -0.02)  # not from the future
            self.assertLess(lag, 0.1)
        topics = [name for name, _ in rospy.get_published_topics()]
        self.assertIn("/odom", topics)
        self.assertNotIn("/clock", topics)


if __name__ == "__main__":
    rospy.init_node("test_wall_clock")
    rostest.rosrun("tb3_sim2d", "test_wall_clock", WallClockTest)
