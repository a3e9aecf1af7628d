#!/usr/bin/env python3
"""rostest node: the localizer and the navigator together, the simulator's noise on (demo.launch noise:=true).
A goal south along the left wall; once the robot has driven ~KIDNAP m, /sim/reset carries it back to the start,
turned by a quarter (a kidnapping: odometry continues, the scans no longer fit the estimate). The localizer must say DEGRADED, then
LOST within lost_timeout plus a scan, and the navigator must abort the goal with "localization lost: ..." and
stop the robot. A /initialpose at the robot's true pose then reseeds the localizer: OK again within 2 s, the
estimate within 2 cm and 1 degree of the truth."""
import math
import time
import unittest

import actionlib
import rospy
import rostest
from actionlib.action_client import CommState, get_name_of_constant
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid, Odometry
from std_srvs.srv import Empty

from tb3_fsr.msg import LocalizationStatus
from tb3_fsr.orientation import quaternion_from_yaw, yaw_of
from tb3_fsr.planar import normalize_angle

START = (-6.5, 6.3, 0.0)     # the demo's start
GOAL = (-7.0, 2.0, -math.pi / 2)  # south along the left wall, past the tables
KIDNAP = 2.0                 # m driven south before the kidnapping
LOST_TIMEOUT = 2.0           # s, config/localizer.yaml
WALL_TIMEOUT = 60.0


class LocalizationLostTest(unittest.TestCase):
    def setUp(self):
        self.truth, self.twist, self.estimate, self.statuses, self.jump = None, None, None, [], None
        rospy.Subscriber("/base_pose_ground_truth", Odometry, self.on_truth, queue_size=10)
        rospy.Subscriber("/localization/status", LocalizationStatus, self.statuses.append, queue_size=100)
        rospy.Subscriber("/localization/pose", PoseWithCovarianceStamped, self.on_estimate, queue_size=10)
        self.initial = rospy.Publisher("/initialpose", PoseWithCovarianceStamped, queue_size=1, latch=True)
        self.client = actionlib.ActionClient("move_base", MoveBaseAction)
        self.assertTrue(self.client.wait_for_server(rospy.Duration(60.0)), "no move_base action server")
        rospy.wait_for_message("/costmap", OccupancyGrid, timeout=60.0)
        rospy.wait_for_service("/sim/reset", timeout=30.0)

    def on_truth(self, m):
        p = m.pose.pose
        truth = (p.position.x, p.position.y, yaw_of(p.orientation))
        if self.truth and math.hypot(truth[0] - self.truth[0], truth[1] - self.truth[1]) > 0.5:
            self.jump = m.header.stamp.to_sec()  # the first step after the reset
        self.truth = truth
        self.twist = (m.header.stamp.to_sec(), m.twist.twist.linear.x, m.twist.twist.angular.z)

    def on_estimate(self, m):
        p = m.pose.pose
        self.estimate = (m.header.stamp.to_sec(), p.position.x, p.position.y, yaw_of(p.orientation))

    def wait(self, condition, what, wall=WALL_TIMEOUT):
        deadline = time.monotonic() + wall
        while not condition():
            self.assertLess(time.monotonic(), deadline, what)
            time.sleep(0.02)

    def test_kidnapped_robot_is_lost_and_the_goal_aborted(self):
        self.wait(lambda: self.statuses and self.statuses[-1].state == LocalizationStatus.OK, "never OK at the start")
        target = PoseStamped()
        target.header.frame_id, target.header.stamp = "map", rospy.Time.now()
        target.pose.position.x, target.pose.position.y = GOAL[:2]
        q = target.pose.orientation
        q.x, q.y, q.z, q.w = quaternion_from_yaw(GOAL[2])
        handle = self.client.send_goal(MoveBaseGoal(target_pose=target))
        self.wait(lambda: self.truth and self.truth[1] < START[1] - KIDNAP, "the robot did not drive %.1f m" % KIDNAP)

        rospy.ServiceProxy("/sim/reset", Empty)()
        # The first step at the start again (the stamps this node has seen lag the simulator's).
        self.wait(lambda: self.jump is not None, "no reset")
        kidnapped = self.jump
        self.wait(lambda: handle.get_comm_state() == CommState.DONE, "the goal did not end after the kidnapping")
        state = get_name_of_constant(GoalStatus, handle.get_goal_status())
        text = handle.get_goal_status_text()
        self.assertEqual(state, "ABORTED", text)
        self.assertTrue(text.startswith("localization lost: "), text)
        after = [s for s in self.statuses if s.header.stamp.to_sec() > kidnapped]
        lost = next((s for s in after if s.state == LocalizationStatus.LOST), None)
        self.assertIsNotNone(lost, "no LOST status")
        self.assertLessEqual(lost.header.stamp.to_sec() - kidnapped, LOST_TIMEOUT + 0.5)
        self.assertTrue(all(s.state != LocalizationStatus.OK for s in after if s.header.stamp <= lost.header.stamp),
                        "OK on a scan that did not fit")
        # Stopped: the truth's twist at rest within a second of simulated time.
        ended = self.twist[0]
        self.wait(lambda: self.twist[0] > ended + 1.0, "simulated time stopped")
        self.assertLess(abs(self.twist[1]) + abs(self.twist[2]), 1e-3, "the robot still moves after the abort")

        # The true pose as the estimate: the localizer finds its feet again.
        msg = PoseWithCovarianceStamped()
        msg.header.frame_id, msg.header.stamp = "map", rospy.Time.now()
        msg.pose.pose.position.x, msg.pose.pose.position.y = self.truth[:2]
        q = msg.pose.pose.orientation
        q.x, q.y, q.z, q.w = quaternion_from_yaw(self.truth[2])
        self.initial.publish(msg)
        seeded = msg.header.stamp.to_sec()
        self.wait(lambda: any(s.seeded.to_sec() == seeded and s.state == LocalizationStatus.OK
                              and s.header.stamp.to_sec() <= seeded + 2.0 for s in self.statuses),
                  "not OK within 2 s of /initialpose")
        self.wait(lambda: self.estimate and self.estimate[0] > seeded + 0.5, "no estimate after /initialpose")
        self.assertLess(math.hypot(self.estimate[1] - self.truth[0], self.estimate[2] - self.truth[1]), 0.02)
        self.assertLess(abs(normalize_angle(self.estimate[3] - self.truth[2])), math.radians(1.0))


if __name__ == "__main__":
    rospy.init_node("test_localization_lost")
    rostest.rosrun("tb3_system", "test_localization_lost", LocalizationLostTest)
