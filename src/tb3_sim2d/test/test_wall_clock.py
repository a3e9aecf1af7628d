#!/usr/bin/env python3
"""rostest node: in wall-clock mode (no use_sim_time) sim2d stamps its messages with the wall clock and
publishes no /clock."""
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry


class WallClockTest(unittest.TestCase):
    def test_stamps_follow_the_wall_clock(self):
        lags = []
        for _ in range(21):
            msg = rospy.wait_for_message("odom", Odometry, timeout=10.0)
            lags.append((rospy.Time.now() - msg.header.stamp).to_sec())
        lags.sort()
        self.assertGreaterEqual(lags[0], -0.02)  # not from the future
        # Typical delivery is milliseconds; one scheduling hiccup on a loaded 2-core machine may take longer,
        # but a stamp on another clock would be off by seconds or more.
        self.assertLess(lags[len(lags) // 2], 0.1)
        self.assertLess(lags[-1], 0.5)
        topics = [name for name, _ in rospy.get_published_topics()]
        self.assertIn("/odom", topics)
        self.assertNotIn("/clock", topics)


if __name__ == "__main__":
    rospy.init_node("test_wall_clock")
    rostest.rosrun("tb3_sim2d", "test_wall_clock", WallClockTest)
