#!/usr/bin/env python3
"""Simulator + controller on a fixed path (no planner): publishes one latched /plan from the robot's start
pose through ~path to ~goal_yaw, waits (simulated time) for GOAL_REACHED on /controller/status, then checks
the ground truth (/base_pose_ground_truth) against the goal (~position_tolerance, ~heading_tolerance_deg),
every /cmd_vel finite and within the Burger's limits, silence after the stop, and no collision. With
~max_tracking_error (I/O linearization, issue 11 item 11): point B of the ground truth at each TRACKING
step's stamp within that of the step's reference y_d. With ~expect FAILED (a path into a wall, issue 11 item
6): FAILED with ~expect_message within ~fail_within simulated seconds of the contact, one zero command, silence."""
import bisect
import math
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry, Path
from std_msgs.msg import Bool

from tb3_fsr.burger import load_burger
from tb3_fsr.msg import ControllerReference, ControllerStatus
from tb3_fsr.orientation import set_yaw, yaw_of

PKG = "tb3_system"
BURGER = load_burger()


class ControllerSimTest(unittest.TestCase):
    def setUp(self):
        rospy.init_node("test_controller_sim")
        self.lock = threading.Condition()
        self.truth = None
        self.truths = []  # (stamp in ns, x, y, theta) of every ground-truth message
        self.status = None
        self.statuses = []
        self.references = []
        self.commands = []  # (sim time, v, omega)
        self.collided = False
        rospy.Subscriber("base_pose_ground_truth", Odometry, self.on_truth, queue_size=None)
        rospy.Subscriber("controller/status", ControllerStatus, self.on_status, queue_size=None)
        rospy.Subscriber("controller/reference", ControllerReference, self.references.append, queue_size=None)
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd, queue_size=None)
        rospy.Subscriber("collision", Bool, self.on_collision, queue_size=None)
        self.plan_pub = rospy.Publisher("plan", Path, queue_size=1, latch=True)

    def on_truth(self, msg):
        p = msg.pose.pose
        with self.lock:
            self.truth = msg
            self.truths.append((msg.header.stamp.to_nsec(), p.position.x, p.position.y, yaw_of(p.orientation)))
            self.lock.notify_all()

    def on_status(self, msg):
        with self.lock:
            self.status = msg
            self.statuses.append(msg)
            self.lock.notify_all()

    def on_cmd(self, msg):
        with self.lock:
            self.commands.append((rospy.get_time(), msg.linear.x, msg.angular.z))
            self.lock.notify_all()

    def on_collision(self, msg):
        if msg.data:
            self.collided = True

    def wait_for(self, predicate, timeout, what, wall=False):
        """Waits in simulated time (wall-clock bounded by the rostest time-limit), or with `wall` in wall time:
        for this node to catch up with a simulation in lockstep, which does not wait for it."""
        clock = time.monotonic if wall else rospy.get_time
        start = clock()
        with self.lock:
            while not rospy.is_shutdown():
                if predicate():
                    return
                if clock() - start > timeout:
                    break
                self.lock.wait(0.05)
        self.fail("%s: not within %.0f s (status: %s)" % (what, timeout, self.status))

    def test_reaches_goal(self):
        # Simulated time runs: rospy's clock is no longer zero.
        while not rospy.is_shutdown() and rospy.Time.now().is_zero():
            rospy.sleep(0.01)
        self.wait_for(lambda: self.truth is not None and self.status is not None, 30.0, "simulator and controller up",
                      wall=True)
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
        # Wall time: in lockstep the simulation runs as fast as the controller, not as fast as this node reads.
        self.wait_for(lambda: any(st.plan_stamp == plan.header.stamp and st.state in terminal for st in self.statuses),
                      timeout, "GOAL_REACHED", wall=True)
        # The status of the step that ended the plan (later ones repeat it at status_rate, stamped later).
        end = next(st for st in self.statuses if st.plan_stamp == plan.header.stamp and st.state in terminal)
        # In lockstep the simulation does not wait for this node: judge by stamps, once the ground truth of a
        # simulated second after the end has arrived (the robot has stopped, the controller is silent).
        self.wait_for(lambda: self.truths[-1][0] >= end.header.stamp.to_nsec() + 10**9, 30.0, "a second after",
                      wall=True)
        self.wait_for(lambda: self.references and self.references[-1].header.stamp >= end.header.stamp, 30.0,
                      "every reference", wall=True)
        self.wait_for(lambda: len(self.commands) >= len(self.references), 30.0, "every command", wall=True)
        time.sleep(0.5)  # anything after the end would have arrived by now
        if rospy.get_param("~expect", "GOAL_REACHED") == "FAILED":
            self.check_failed(end)
            return
        self.assertEqual(end.state, ControllerStatus.GOAL_REACHED, end.message)
        self.assertGreater(end.lower_bound_time, 0.0)

        with self.lock:
            pose = self.truth.pose.pose
            commands = list(self.commands)
            references = list(self.references)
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
        # One command per control step (the last is the zero of GOAL_REACHED), then silence.
        self.assertEqual(len(commands), len(references), "silent after GOAL_REACHED")
        if rospy.has_param("~max_tracking_error"):
            self.check_tracking(float(rospy.get_param("~max_tracking_error")), float(rospy.get_param("~b")))

    def check_tracking(self, limit, b):
        """Point B of the ground truth at each TRACKING step against that step's y_d, up to the switch."""
        with self.lock:
            truths, statuses, references = list(self.truths), list(self.statuses), list(self.references)
        switch = min(s.header.stamp for s in statuses if s.state == ControllerStatus.FINAL_APPROACH)
        stamps = [t[0] for t in truths]
        worst, count = 0.0, 0
        for r in references:
            if r.header.stamp >= switch:
                continue
            i = bisect.bisect_left(stamps, r.header.stamp.to_nsec())
            self.assertTrue(i < len(stamps) and stamps[i] == r.header.stamp.to_nsec(), "no truth at a step")
            _, x, y, th = truths[i]
            error = math.hypot(x + b * math.cos(th) - r.b_reference.x, y + b * math.sin(th) - r.b_reference.y)
            worst, count = max(worst, error), count + 1
        rospy.loginfo("tracking error of B (ground truth) over %d steps: max %.3f mm", count, worst * 1000.0)
        self.assertGreater(count, 1000)
        self.assertLess(worst, limit)

    def check_failed(self, end):
        self.assertEqual(end.state, ControllerStatus.FAILED, end.message)
        self.assertIn(rospy.get_param("~expect_message"), end.message)
        with self.lock:
            commands, references, truths = list(self.commands), list(self.references), list(self.truths)
        self.assertTrue(self.collided, "the path runs into the wall")
        # From the contact (the robot stops within a micrometre of it) to FAILED: the progress timeout.
        contact_x = float(rospy.get_param("~contact_x"))
        contact = next(t for t, x, _, _ in truths if x >= contact_x - 1e-5)
        waited = (end.header.stamp.to_nsec() - contact) * 1e-9
        rospy.loginfo("FAILED %.2f s after the contact: %s", waited, end.message)
        self.assertGreaterEqual(waited, 9.9)
        self.assertLessEqual(waited, float(rospy.get_param("~fail_within")))
        self.assertEqual(commands[-1][1:], (0.0, 0.0))
        self.assertEqual(len(commands), len(references), "one zero command, then silence")


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_controller_sim", ControllerSimTest)
