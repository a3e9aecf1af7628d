#!/usr/bin/env python3
"""Simulator + controller on a fixed path (no planner): publishes one latched /plan from the robot's start
pose through ~path to ~goal_yaw, waits (simulated time) for GOAL_REACHED on /controller/status, then checks
the ground truth (/base_pose_ground_truth) against the goal (~position_tolerance, ~heading_tolerance_deg),
every /cmd_vel finite and within the Burger's limits, silence after the stop, and no collision."""
import math
import threading
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry, Path
from std_msgs.msg import Bool

from tb3_fsr.burger import load_burger
from tb3_fsr.msg import ControllerStatus
from tb3_fsr.orientation import set_yaw, yaw_of

PKG = "tb3_system"
BURGER = load_burger()


class ControllerSimTest(unittest.TestCase):
    def setUp(self):
        rospy.init_node("test_controller_sim")
        self.lock = threading.Condition()
        self.truth = None
        self.status = None
        self.commands = []  # (sim time, v, omega)
        self.collided = False
        rospy.Subscriber("base_pose_ground_truth", Odometry, self.on_truth)
        rospy.Subscriber("controller/status", ControllerStatus, self.on_status)
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd)
        rospy.Subscriber("collision", Bool, self.on_collision)
        self.plan_pub = rospy.Publisher("plan", Path, queue_size=1, latch=True)

    def on_truth(self, msg):
        with self.lock:
            self.truth = msg
            self.lock.notify_all()

    def on_status(self, msg):
        with self.lock:
            self.status = msg
            self.lock.notify_all()

    def on_cmd(self, msg):
        with self.lock:
            self.commands.append((rospy.get_time(), msg.linear.x, msg.angular.z))

    def on_collision(self, msg):
        if msg.data:
            self.collided = True

    def wait_for(self, predicate, timeout, what):
        """Waits in simulated time (wall-clock bounded by the rostest time-limit)."""
        start = rospy.get_time()
        with self.lock:
            while not rospy.is_shutdown():
                if predicate():
                    return
                if rospy.get_time() - start > timeout:
                    break
                self.lock.wait(0.05)
        self.fail("%s: not within %.0f s (status: %s)" % (what, timeout, self.status))

    def test_reaches_goal(self):
        # Simulated time runs: rospy's clock is no longer zero.
        while not rospy.is_shutdown() and rospy.Time.now().is_zero():
            rospy.sleep(0.01)
        self.wait_for(lambda: self.truth is not None and self.status is not None, 30.0, "simulator and controller up")
        vertices = [tuple(p) for p in rospy.get_param("~path")]
        goal_yaw = float(rospy.get_param("~goal_yaw"))
        pos_tol = float(rospy.get_param("~position_tolerance", 0.005))
        hdg_tol = math.radians(float(rospy.get_param("~heading_tolerance_deg", 1.0)))
        timeout = float(rospy.get_param("~timeout", 120.0))

        with self.lock:
            p0 = self.truth.pose.pose
        pts = [(p0.position.x, p0.position.y)] + vertices
        plan = Path()
        plan.header.frame_id = "map"
        plan.header.stamp = rospy.Time.now()
        for i, (x, y) in enumerate(pts):
            p = PoseStamped()
            p.header = plan.header
            p.pose.position.x, p.pose.position.y = x, y
            yaw = yaw_of(p0.orientation) if i == 0 else math.atan2(y - pts[i - 1][1], x - pts[i - 1][0])
            if i == len(pts) - 1:
                yaw = goal_yaw
            set_yaw(p.pose.orientation, yaw)
            plan.poses.append(p)
        self.plan_pub.publish(plan)

        terminal = (ControllerStatus.GOAL_REACHED, ControllerStatus.FAILED)
        self.wait_for(lambda: self.status.plan_stamp == plan.header.stamp and self.status.state in terminal,
                      timeout, "GOAL_REACHED")
        self.assertEqual(self.status.state, ControllerStatus.GOAL_REACHED, self.status.message)
        self.assertGreater(self.status.lower_bound_time, 0.0)
        t_end = rospy.get_time()
        rospy.sleep(1.0)  # simulated: the robot has stopped and the controller is silent

        with self.lock:
            pose = self.truth.pose.pose
            commands = list(self.commands)
        gx, gy = vertices[-1]
        err = math.hypot(pose.position.x - gx, pose.position.y - gy)
        herr = abs(math.remainder(yaw_of(pose.orientation) - goal_yaw, 2 * math.pi))
        rospy.loginfo("goal error %.4f m, %.3f deg; %s", err, math.degrees(herr), self.status.message)
        self.assertLessEqual(err, pos_tol)
        self.assertLessEqual(herr, hdg_tol)
        self.assertFalse(self.collided)
        self.assertGreater(len(commands), 100)
        for _, v, w in commands:
            self.assertTrue(math.isfinite(v) and math.isfinite(w))
            self.assertLessEqual(abs(v), BURGER.max_linear + 1e-9)
            self.assertLessEqual(abs(w), BURGER.max_angular + 1e-9)
            self.assertLessEqual(BURGER.wheel_rim_speed(v, w), BURGER.max_wheel_rim + 1e-9)
        self.assertEqual(commands[-1][1:], (0.0, 0.0))
        self.assertEqual([c for c in commands if c[0] > t_end + 0.1], [], "silent after GOAL_REACHED")


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_controller_sim", ControllerSimTest)
