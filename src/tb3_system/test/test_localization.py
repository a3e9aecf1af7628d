#!/usr/bin/env python3
"""rostest node: the localizer in the simulator with noise on, the robot at rest. Started with ~initial_pose off
by ~offset (0.3 m, 10 degrees), the estimate must be within 2 cm and 1 degree of the ground truth within 2 s of
simulated time of its first scan. Then a /initialpose as far off the other way reseeds it: the simulator must not
move the robot (teleport_on_initialpose is false while the localizer runs), and the estimate must again
converge within 2 s. The statuses say when the estimate was seeded and that the scan after a seed searched.
The launch runs at the real-time rate so that this node listens before the localizer's first seconds pass."""
import math
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseWithCovarianceStamped
from nav_msgs.msg import Odometry

from tb3_fsr.msg import LocalizationStatus
from tb3_fsr.orientation import quaternion_from_yaw, yaw_of
from tb3_fsr.planar import normalize_angle

POSITION_TOL, HEADING_TOL = 0.02, math.radians(1.0)
LIMIT = 2.0  # s of simulated time


class LocalizationTest(unittest.TestCase):
    def setUp(self):
        self.truth, self.estimates, self.statuses = None, [], []
        rospy.Subscriber("/base_pose_ground_truth", Odometry, self.on_truth, queue_size=10)
        rospy.Subscriber("/localization/pose", PoseWithCovarianceStamped, self.on_estimate, queue_size=50)
        rospy.Subscriber("/localization/status", LocalizationStatus, self.statuses.append, queue_size=50)
        self.initial = rospy.Publisher("/initialpose", PoseWithCovarianceStamped, queue_size=1, latch=True)

    def on_truth(self, m):
        p = m.pose.pose
        self.truth = (p.position.x, p.position.y, yaw_of(p.orientation))

    def on_estimate(self, m):
        p = m.pose.pose
        self.estimates.append((m.header.stamp.to_sec(), p.position.x, p.position.y, yaw_of(p.orientation)))

    def error(self, estimate):
        return (math.hypot(estimate[1] - self.truth[0], estimate[2] - self.truth[1]),
                abs(normalize_angle(estimate[3] - self.truth[2])))

    def wait(self, condition, wall=60.0):
        deadline = time.monotonic() + wall
        while not condition() and time.monotonic() < deadline and not rospy.is_shutdown():
            time.sleep(0.02)
        return condition()

    def assert_converges(self, since, what):
        """The estimates stamped from `since` on reach the tolerances within LIMIT s and stay there."""
        self.assertTrue(self.wait(lambda: self.estimates and self.estimates[-1][0] >= since + LIMIT + 1.0),
                        "no /localization/pose %.1f s after %s" % (LIMIT + 1.0, what))
        window = [e for e in self.estimates if e[0] >= since]
        self.assertLessEqual(window[0][0] - since, LIMIT, "%s: this node listened too late to judge" % what)
        errors = [(e[0] - since,) + self.error(e) for e in window]
        first = next((t for t, p, h in errors if p <= POSITION_TOL and h <= HEADING_TOL), None)
        self.assertIsNotNone(first, "%s: never within 2 cm / 1 deg (errors %s)" % (what, errors[:5]))
        self.assertLessEqual(first, LIMIT, "%s: converged only after %.2f s" % (what, first))
        for t, p, h in errors:
            if t >= first:
                self.assertLessEqual(p, POSITION_TOL, "%s: %.3f m off again at %.2f s" % (what, p, t))
                self.assertLessEqual(h, HEADING_TOL, "%s: %.2f deg off again at %.2f s" % (what, math.degrees(h), t))

    def test_converges_from_wrong_initial_poses(self):
        self.assertTrue(self.wait(lambda: any(not s.seeded.is_zero() for s in self.statuses) and self.truth),
                        "no /localization/status with a seed")
        seeded = next(s for s in self.statuses if not s.seeded.is_zero()).seeded.to_sec()
        self.assert_converges(seeded, "~initial_pose")
        last = self.statuses[-1]
        self.assertEqual(last.state, LocalizationStatus.OK, last.message)
        self.assertGreater(last.returns, 100)
        self.assertGreater(last.match_quality, 0.7)
        self.assertGreater(last.cpu_ms, 0.0)

        # /initialpose 0.3 m and 10 degrees off the other way: the estimate moves, the robot does not.
        truth = self.truth
        offset = rospy.get_param("~offset")
        msg = PoseWithCovarianceStamped()
        msg.header.frame_id, msg.header.stamp = "map", rospy.Time.now()
        msg.pose.pose.position.x, msg.pose.pose.position.y = truth[0] - offset[0], truth[1] - offset[1]
        (msg.pose.pose.orientation.x, msg.pose.pose.orientation.y, msg.pose.pose.orientation.z,
         msg.pose.pose.orientation.w) = quaternion_from_yaw(truth[2] - offset[2])
        count = len(self.statuses)
        self.initial.publish(msg)
        self.assertTrue(self.wait(lambda: any(s.searched for s in self.statuses[count:])),
                        "no search after /initialpose")
        reseeded = next(s for s in self.statuses[count:] if s.searched)
        self.assertEqual(reseeded.seeded, msg.header.stamp)
        self.assert_converges(reseeded.seeded.to_sec(), "/initialpose")
        self.assertLess(math.hypot(self.truth[0] - truth[0], self.truth[1] - truth[1]), 1e-3,
                        "the simulator moved the robot on /initialpose")


if __name__ == "__main__":
    rospy.init_node("test_localization")
    rostest.rosrun("tb3_system", "test_localization", LocalizationTest)
