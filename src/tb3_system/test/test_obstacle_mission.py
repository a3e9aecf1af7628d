#!/usr/bin/env python3
"""rostest node for missions among obstacles that are not on the map (issue 14), through the demo's launch: it
sends ~goal to the move_base action and waits for the result. Asserts the result (~expect: SUCCEEDED or
ABORTED), for an abort its reason (~reason, a prefix) and that it came within ~abort_within simulated seconds of
the first sign of the blockage on /navigator/status; the replans and waits the navigator reported (at least
~min_replans, ~expect_wait), and no contact with the static world at all, nor with a mover, on /sim/contact."""
import math
import time
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid, Odometry
from tb3_fsr.msg import Contact, NavigatorStatus
from tb3_fsr.orientation import quaternion_from_yaw

RESULTS = {"SUCCEEDED": GoalStatus.SUCCEEDED, "ABORTED": GoalStatus.ABORTED}
SIGNS = ("replanning round", "waiting for a moving", "recovery", "blocked")


class ObstacleMissionTest(unittest.TestCase):
    def setUp(self):
        self.contacts, self.status = [], []
        rospy.Subscriber("/sim/contact", Contact, self.contacts.append, queue_size=100)
        rospy.Subscriber("/navigator/status", NavigatorStatus, self.status.append, queue_size=1000)
        self.client = actionlib.SimpleActionClient("move_base", MoveBaseAction)

    def first_sign(self):
        """Simulated time of the first status that says the way is blocked (None if none)."""
        return next((s.header.stamp.to_sec() for s in self.status if any(k in s.message for k in SIGNS)), None)

    def test_mission(self):
        rospy.wait_for_message("/odom", Odometry, timeout=60.0)
        rospy.wait_for_message("/costmap", OccupancyGrid, timeout=60.0)
        self.assertTrue(self.client.wait_for_server(rospy.Duration(60.0)), "no move_base action server")
        gx, gy, gyaw = (float(rospy.get_param("~goal_" + k)) for k in ("x", "y", "yaw"))
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id, goal.target_pose.header.stamp = "map", rospy.Time.now()
        goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = gx, gy
        q = goal.target_pose.pose.orientation
        q.x, q.y, q.z, q.w = quaternion_from_yaw(gyaw)
        self.client.send_goal(goal)
        deadline = time.monotonic() + float(rospy.get_param("~wall_timeout", 200.0))
        while self.client.get_state() in (GoalStatus.PENDING, GoalStatus.ACTIVE) and not rospy.is_shutdown():
            self.assertLess(time.monotonic(), deadline, "no result before the wall-clock timeout")
            time.sleep(0.05)
        end = rospy.Time.now().to_sec()
        text = self.client.get_goal_status_text()
        self.assertEqual(self.client.get_state(), RESULTS[rospy.get_param("~expect")], text)
        mine = [s for s in self.status if s.goal_id == self.client.gh.comm_state_machine.action_goal.goal_id.id]
        self.assertTrue(mine, "no /navigator/status for the goal")
        last = mine[-1]
        rospy.loginfo("result %s: %s; %d replans, %d recoveries, last replan %.1f ms", rospy.get_param("~expect"),
                      text, last.replans, last.recoveries, last.replan_ms)
        self.assertGreaterEqual(last.replans, int(rospy.get_param("~min_replans", 0)))
        if rospy.get_param("~expect_wait", False):
            self.assertTrue(any("waiting for a moving obstacle" in s.message for s in mine), "never waited")
        if rospy.get_param("~expect") == "ABORTED":
            self.assertTrue(text.startswith(rospy.get_param("~reason")), text)
            sign = self.first_sign()
            self.assertIsNotNone(sign, "no sign of the blockage before the abort")
            self.assertLess(end - sign, float(rospy.get_param("~abort_within", 60.0)))
        touched = [c for c in self.contacts if c.kind != Contact.NONE]
        self.assertEqual(touched, [], "contacts: %s" % ["kind %d movers %s at rest %s" % (c.kind, list(c.movers),
                                                                                          c.robot_at_rest)
                                                         for c in touched])


if __name__ == "__main__":
    rospy.init_node("test_obstacle_mission")
    rostest.rosrun("tb3_system", "test_obstacle_mission", ObstacleMissionTest)
