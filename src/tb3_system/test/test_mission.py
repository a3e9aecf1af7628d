#!/usr/bin/env python3
"""rostest node, end to end on the bookstore: with the demo's launch running, it sends the goal to the
navigator's move_base action once the planner has the map, and the controller under test drives there.
Asserts the action's result (SUCCEEDED), the planner's and the controller's outcomes for that goal id, a plan
that turns, the final ground-truth error (<= ~final_position_tolerance, <= ~final_heading_tolerance_deg), no
contact, the robot at rest when the goal is declared (it does not move after), and every /cmd_vel within the
Burger's limits (burger.yaml). With ~localizer (demo.launch noise:=true) also the localizer's side: it reported
on every scan, never LOST, and its last /localization/pose lies within the same tolerances of the truth."""
import math
import time
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseWithCovarianceStamped, Twist
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from std_msgs.msg import Bool

from tb3_fsr.burger import load_burger
from tb3_fsr.msg import ControllerStatus, LocalizationStatus, PlannerStatus
from tb3_fsr.orientation import quaternion_from_yaw, yaw_of
from tb3_fsr.planar import normalize_angle


class MissionTest(unittest.TestCase):
    def setUp(self):
        self.burger = load_burger()
        self.goal = tuple(float(rospy.get_param("~goal_" + k)) for k in ("x", "y", "yaw"))
        self.commands, self.contacts, self.planner, self.final = [], 0, {}, {}
        self.pose = None
        self.truth = []  # (stamp, pose) of every ground-truth message
        rospy.Subscriber("/cmd_vel", Twist, lambda m: self.commands.append((m.linear.x, m.angular.z)),
                         queue_size=1000)
        rospy.Subscriber("/collision", Bool, self.on_collision, queue_size=100)
        rospy.Subscriber("/planner/status", PlannerStatus, self.on_planner, queue_size=10)
        rospy.Subscriber("/controller/status", ControllerStatus, self.on_controller, queue_size=100)
        rospy.Subscriber("/base_pose_ground_truth", Odometry, self.on_pose, queue_size=None)
        self.client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        self.localizer = rospy.get_param("~localizer", False)
        self.localization, self.lost, self.estimate = 0, 0, None
        if self.localizer:
            rospy.Subscriber("/localization/status", LocalizationStatus, self.on_localization, queue_size=100)
            rospy.Subscriber("/localization/pose", PoseWithCovarianceStamped, self.on_estimate, queue_size=10)

    def on_localization(self, s):
        self.localization += 1
        self.lost += 1 if s.state == LocalizationStatus.LOST else 0

    def on_estimate(self, m):
        p = m.pose.pose
        self.estimate = (p.position.x, p.position.y, yaw_of(p.orientation))

    def on_collision(self, m):
        self.contacts += 1 if m.data else 0

    def on_planner(self, s):
        self.planner[s.goal_id] = s

    def on_controller(self, s):
        if s.state in (ControllerStatus.GOAL_REACHED, ControllerStatus.FAILED) and s.goal_id not in self.final:
            self.final[s.goal_id] = s

    def on_pose(self, m):
        p = m.pose.pose
        self.pose = (p.position.x, p.position.y, yaw_of(p.orientation))
        self.truth.append((m.header.stamp, self.pose))

    def send_goal(self):
        rospy.wait_for_message("/odom", Odometry, timeout=60.0)
        rospy.wait_for_message("/costmap", OccupancyGrid, timeout=60.0)  # the planner has the map
        # 60 s of wall time: at rate 50 in lockstep, 60 simulated seconds were about a second of a loaded start-up.
        deadline = time.monotonic() + 60.0
        while not self.client.wait_for_server(rospy.Duration(0.5)):
            self.assertLess(time.monotonic(), deadline, "no move_base action server")
        # Where the robot is must be known first: a goal before map -> odom exists is refused, rightly, with
        # "no start" (a user sees that message); the mission starts from a known pose.
        tf_buffer = tf2_ros.Buffer()
        listener = tf2_ros.TransformListener(tf_buffer)  # noqa: F841 (it fills the buffer while it lives)
        self.assertTrue(tf_buffer.can_transform("map", "base_footprint", rospy.Time(0), rospy.Duration(60.0)),
                        "no map -> base_footprint")
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id, goal.target_pose.header.stamp = "map", rospy.Time.now()
        goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = self.goal[:2]
        q = goal.target_pose.pose.orientation
        q.x, q.y, q.z, q.w = quaternion_from_yaw(self.goal[2])
        self.client.send_goal(goal)
        return self.client.gh.comm_state_machine.action_goal.goal_id.id

    def test_plan_and_drive_to_goal(self):
        goal_id = self.send_goal()
        deadline = time.monotonic() + float(rospy.get_param("~wall_timeout", 150.0))
        while self.client.get_state() in (GoalStatus.PENDING, GoalStatus.ACTIVE) and not rospy.is_shutdown():
            self.assertLess(time.monotonic(), deadline, "no result before the wall-clock timeout")
            time.sleep(0.05)
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())
        # The controller's status travels on its own connection: it may come just after the action's result.
        until = time.monotonic() + 5.0
        while goal_id not in self.final and time.monotonic() < until:
            time.sleep(0.05)
        planner, final = self.planner.get(goal_id), self.final.get(goal_id)
        self.assertIsNotNone(planner, "no /planner/status for goal %s" % goal_id)
        self.assertEqual(planner.code, PlannerStatus.OK, planner.message)
        plan = rospy.wait_for_message("/plan", Path, timeout=5.0)
        self.assertGreaterEqual(len(plan.poses), 3, "the route should turn past the table legs")
        self.assertIsNotNone(final, "no GOAL_REACHED or FAILED for goal %s" % goal_id)
        self.assertEqual(final.state, ControllerStatus.GOAL_REACHED, final.message)
        self.assertEqual(final.controller, rospy.get_param("~controller"))
        self.assertEqual(self.client.get_goal_status_text(), final.message)
        time.sleep(0.5)  # let the last ground-truth samples arrive: the robot must stay put
        self.assertIsNotNone(self.pose, "no /base_pose_ground_truth")
        err = math.hypot(self.pose[0] - self.goal[0], self.pose[1] - self.goal[1])
        herr = abs(normalize_angle(self.pose[2] - self.goal[2]))
        rospy.loginfo("test_mission: final error against the truth %.4f m, %.3f deg", err, math.degrees(herr))
        self.assertLessEqual(err, rospy.get_param("~final_position_tolerance", 0.005))
        self.assertLessEqual(herr, math.radians(rospy.get_param("~final_heading_tolerance_deg", 1.0)))
        # At rest when the goal was declared (issue 11 item 7): from the step it was declared at, nothing moves.
        at_end = [p for t, p in self.truth if t >= final.header.stamp]
        self.assertTrue(at_end, "no ground truth after the GOAL_REACHED step")
        moved = math.hypot(self.pose[0] - at_end[0][0], self.pose[1] - at_end[0][1])
        turned = abs(normalize_angle(self.pose[2] - at_end[0][2]))
        self.assertLess(moved, 1e-4, "moved after GOAL_REACHED")
        self.assertLess(turned, math.radians(0.1), "turned after GOAL_REACHED")
        self.assertEqual(self.contacts, 0, "the robot touched an obstacle")
        if self.localizer:
            # 5 Hz scans over a drive of tens of seconds; none LOST; the estimate where the robot is.
            self.assertGreater(self.localization, 50)
            self.assertEqual(self.lost, 0, "the localizer reported LOST")
            self.assertIsNotNone(self.estimate, "no /localization/pose")
            self.assertLessEqual(math.hypot(self.estimate[0] - self.pose[0], self.estimate[1] - self.pose[1]),
                                 rospy.get_param("~final_position_tolerance", 0.005))
            self.assertLessEqual(abs(normalize_angle(self.estimate[2] - self.pose[2])),
                                 math.radians(rospy.get_param("~final_heading_tolerance_deg", 1.0)))
        self.assertGreater(len(self.commands), 100)
        b = self.burger
        for v, w in self.commands:
            self.assertTrue(math.isfinite(v) and math.isfinite(w))
            self.assertLessEqual(abs(v), b.max_linear + 1e-9)
            self.assertLessEqual(abs(w), b.max_angular + 1e-9)
            self.assertLessEqual(b.wheel_rim_speed(v, w), b.max_wheel_rim + 1e-9)


if __name__ == "__main__":
    rospy.init_node("test_mission")
    rostest.rosrun("tb3_system", "test_mission", MissionTest)
