#!/usr/bin/env python3
"""rostest node: missions through the navigator's move_base action on the demo's launch (bookstore, the robot
at the demo's start). In order: the README's example (three goals in a row, each SUCCEEDED); goals refused
before planning (all-zero quaternion: INVALID_REQUEST; unknown frame); cancel mid-way (PREEMPTED, at rest in
time); preemption by a goal further along the same aisle (the robot keeps going, > 0.1 m/s); preemption by a
goal given in `odom` (the first PREEMPTED, the second SUCCEEDED where tf puts it); a
second goal inside an obstacle (ABORTED with GOAL_OCCUPIED's message, at rest in time); localization LOST
(ABORTED, at rest in time); RViz's /move_base_simple/goal (an action goal that SUCCEEDED). Goal ids must match
across the action, /planner/status, /controller/status and /navigator/status.

At rest: |v| + |omega| < 1e-3 on /odom within the deceleration time + 0.2 s (simulated) of the navigator's
stop (its empty /plan), and from then on; the deceleration time is max(|v| / max_linear_accel,
|omega| / max_angular_accel) at the stop. The stop itself must follow the request within MAX_STOP_LATENCY
simulated seconds: the request crosses ROS in wall time, which the simulator's rate multiplies (10 ms of
wall time are 0.1 s simulated at the demo's rate 10), so that bound is generous.
Results are read from the low-level ActionClient's goal handles (SimpleActionClient drops transitions that
arrive before send_goal returns: ros/actionlib#206, and a refused goal's result arrives that fast)."""
import math
import os
import subprocess
import threading
import time
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
from actionlib.action_client import CommState, get_name_of_constant
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseActionResult, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid, Odometry, Path

from tb3_fsr.msg import ControllerStatus, LocalizationStatus, NavigatorStatus, PlannerStatus
from tb3_fsr.orientation import quaternion_from_yaw, yaw_of
from tb3_fsr.planar import relative

EXAMPLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "examples", "send_goals.py")
# The Burger's acceleration limits (burger.yaml max_linear_accel, max_angular_accel; docs/architecture.md).
MAX_LINEAR_ACCEL, MAX_ANGULAR_ACCEL = 2.5, 3.2
REST = 1e-3
MAX_STOP_LATENCY = 1.0          # simulated s from a request to the navigator's stop
FAR_EAST = (-2.0, 6.3, 0.0)     # a long straight drive from the demo's start along the top aisle
WALL_TIMEOUT = 60.0             # wall s for any one goal


class NavigatorTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.lock = threading.Lock()
        cls.odom = []           # (stamp s, v, omega)
        cls.truth = None        # (x, y, theta) in map
        cls.planner = {}        # goal id -> last PlannerStatus
        cls.controller = {}     # goal id -> [ControllerStatus]
        cls.navigator = []      # NavigatorStatus
        cls.results = []        # MoveBaseActionResult
        cls.stops = []          # stamps (s) of the empty plans: the navigator's stops
        rospy.Subscriber("/odom", Odometry, cls.on_odom, queue_size=200)
        rospy.Subscriber("/base_pose_ground_truth", Odometry, cls.on_truth, queue_size=10)
        rospy.Subscriber("/planner/status", PlannerStatus, cls.on_planner, queue_size=20)
        rospy.Subscriber("/controller/status", ControllerStatus, cls.on_controller, queue_size=100)
        rospy.Subscriber("/navigator/status", NavigatorStatus, cls.on_navigator, queue_size=100)
        rospy.Subscriber("/move_base/result", MoveBaseActionResult, cls.on_result, queue_size=20)
        rospy.Subscriber("/plan", Path, cls.on_plan, queue_size=20)
        cls.localization = rospy.Publisher("/localization/status", LocalizationStatus, queue_size=1)
        cls.simple_goal = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1)
        cls.tf = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf)
        cls.client = actionlib.ActionClient("move_base", MoveBaseAction)
        assert cls.client.wait_for_server(rospy.Duration(60.0)), "no move_base action server"
        rospy.wait_for_message("/odom", Odometry, timeout=60.0)
        rospy.wait_for_message("/costmap", OccupancyGrid, timeout=60.0)  # the planner has the map
        cls.map = rospy.wait_for_message("/map", OccupancyGrid, timeout=10.0)

    @classmethod
    def on_odom(cls, m):
        with cls.lock:
            cls.odom.append((m.header.stamp.to_sec(), m.twist.twist.linear.x, m.twist.twist.angular.z))

    @classmethod
    def on_truth(cls, m):
        p = m.pose.pose
        cls.truth = (p.position.x, p.position.y, yaw_of(p.orientation))

    @classmethod
    def on_planner(cls, s):
        with cls.lock:
            cls.planner[s.goal_id] = s

    @classmethod
    def on_controller(cls, s):
        with cls.lock:
            cls.controller.setdefault(s.goal_id, []).append(s)

    @classmethod
    def on_navigator(cls, s):
        with cls.lock:
            cls.navigator.append(s)

    @classmethod
    def on_plan(cls, p):
        if not p.poses:
            with cls.lock:
                cls.stops.append(p.header.stamp.to_sec())

    @classmethod
    def on_result(cls, r):
        with cls.lock:
            cls.results.append(r)

    # --- helpers

    @staticmethod
    def pose(x, y, yaw, frame="map"):
        p = PoseStamped()
        p.header.frame_id = frame
        p.header.stamp = rospy.Time.now()
        p.pose.position.x, p.pose.position.y = x, y
        q = p.pose.orientation
        q.x, q.y, q.z, q.w = quaternion_from_yaw(yaw)
        return p

    def send(self, target, feedback_cb=None):
        return self.client.send_goal(MoveBaseGoal(target_pose=target), feedback_cb=feedback_cb)

    @staticmethod
    def goal_id(handle):
        return handle.comm_state_machine.action_goal.goal_id.id

    def wait_done(self, handle, timeout=WALL_TIMEOUT):
        """(GoalStatus name, text) once the goal has its result."""
        deadline = time.monotonic() + timeout
        while handle.get_comm_state() != CommState.DONE:
            self.assertLess(time.monotonic(), deadline, "no result for goal %s" % self.goal_id(handle))
            time.sleep(0.02)
        return get_name_of_constant(GoalStatus, handle.get_goal_status()), handle.get_goal_status_text()

    def latest_twist(self):
        with self.lock:
            return self.odom[-1]

    def wait_moving(self, speed=0.15):
        deadline = time.monotonic() + WALL_TIMEOUT
        while abs(self.latest_twist()[1]) < speed:
            self.assertLess(time.monotonic(), deadline, "the robot never reached %.2f m/s" % speed)
            time.sleep(0.02)
        return self.latest_twist()

    def wait_sim_until(self, t):
        deadline = time.monotonic() + WALL_TIMEOUT
        while self.latest_twist()[0] < t:
            self.assertLess(time.monotonic(), deadline, "simulated time stopped")
            time.sleep(0.02)

    def assert_at_rest_in_time(self, requested):
        """At rest in time after the navigator's first stop since `requested` (simulated s)."""
        deadline = time.monotonic() + WALL_TIMEOUT
        while True:
            with self.lock:
                stop = next((t for t in self.stops if t >= requested), None)
            if stop is not None:
                break
            self.assertLess(time.monotonic(), deadline, "the navigator never stopped the robot")
            time.sleep(0.02)
        self.assertLess(stop - requested, MAX_STOP_LATENCY, "stopped %.2f s after the request" % (stop - requested))
        self.wait_sim_until(stop)
        with self.lock:
            _, v0, w0 = [o for o in self.odom if o[0] <= stop][-1]
        self.assertGreater(abs(v0), 0.1, "the robot was not driving when it was stopped")
        allowed = max(abs(v0) / MAX_LINEAR_ACCEL, abs(w0) / MAX_ANGULAR_ACCEL) + 0.2
        self.wait_sim_until(stop + allowed + 0.5)
        with self.lock:
            after = [(t, v, w) for t, v, w in self.odom if stop <= t <= stop + allowed + 0.5]
        rest = next((i for i, (t, v, w) in enumerate(after) if abs(v) + abs(w) < REST), None)
        self.assertIsNotNone(rest, "not at rest within %.2f s of the stop" % (allowed + 0.5))
        rospy.loginfo("stop %.2f s after the request; at rest %.3f s after the stop (allowed %.3f s)",
                      stop - requested, after[rest][0] - stop, allowed)
        self.assertLessEqual(after[rest][0] - stop, allowed, "at rest only %.3f s after the stop (allowed %.3f s)"
                             % (after[rest][0] - stop, allowed))
        moving = [(t, v, w) for t, v, w in after[rest:] if abs(v) + abs(w) >= REST]
        self.assertEqual(moving, [], "moved again after coming to rest")

    def assert_reached(self, x, y, position_tolerance=0.01):
        time.sleep(0.3)  # the last ground-truth samples
        self.assertLess(math.hypot(self.truth[0] - x, self.truth[1] - y), position_tolerance,
                        "ground truth %s, goal (%.3f, %.3f)" % (self.truth, x, y))

    def assert_ids_match(self, goal_id):
        """The planner and the controller worked for this goal id; the navigator reported it."""
        with self.lock:
            planner = self.planner.get(goal_id)
            controller = list(self.controller.get(goal_id, []))
            navigator = [s for s in self.navigator if s.goal_id == goal_id]
        self.assertIsNotNone(planner, "no /planner/status for goal %s" % goal_id)
        self.assertEqual(planner.code, PlannerStatus.OK, planner.message)
        self.assertTrue(controller, "no /controller/status for goal %s" % goal_id)
        self.assertTrue(navigator, "no /navigator/status for goal %s" % goal_id)
        return planner, controller, navigator

    def occupied_goal(self):
        """The occupied /map cell nearest (-6, 7.25): the wall above the demo's start."""
        m = self.map
        res, ox, oy = m.info.resolution, m.info.origin.position.x, m.info.origin.position.y
        cells = [i for i, v in enumerate(m.data) if v == 100]
        centre = lambda i: (ox + (i % m.info.width + 0.5) * res, oy + (i // m.info.width + 0.5) * res)  # noqa
        return min((centre(i) for i in cells), key=lambda c: (c[0] + 6.0) ** 2 + (c[1] - 7.25) ** 2)

    # --- the missions, in order

    def test_1_example_sends_three_goals(self):
        out = subprocess.run(["/usr/bin/python3", EXAMPLE], capture_output=True, text=True, timeout=150)
        self.assertEqual(out.returncode, 0, out.stderr)
        lines = [l for l in out.stdout.splitlines() if l.startswith("goal (")]
        self.assertEqual(len(lines), 3, out.stdout)
        for line in lines:
            self.assertIn(": SUCCEEDED: goal reached", line)
        self.assert_reached(-6.5, 6.3)  # the example's last goal

    def test_2_goals_refused_before_planning(self):
        zero = self.pose(-5.0, 6.3, 0.0)
        zero.pose.orientation.w = 0.0
        handle = self.send(zero)
        state, text = self.wait_done(handle)
        self.assertEqual(state, "ABORTED")
        # The wording of the reason is the shared quaternion rule's; its class and the norm are the contract.
        self.assertTrue(text.startswith("INVALID_REQUEST: ") and "has norm 0," in text, text)

        handle = self.send(self.pose(1.0, 0.0, 0.0, frame="nowhere"))
        state, text = self.wait_done(handle)
        self.assertEqual(state, "ABORTED")
        self.assertIn("cannot transform the goal from 'nowhere' to 'map'", text)
        with self.lock:
            recent = self.odom[-100:]
        self.assertLess(max(abs(v) + abs(w) for _, v, w in recent), REST, "a refused goal moved the robot")

    def test_3_cancel_midway(self):
        feedback = []  # (feedback pose, ground truth when it arrived)
        handle = self.send(self.pose(*FAR_EAST),
                           lambda _, f: feedback.append((f.base_position, self.truth)))
        self.wait_sim_until(self.wait_moving()[0] + 1.0)  # mid-way along the aisle, at speed
        requested = self.latest_twist()[0]
        handle.cancel()
        state, text = self.wait_done(handle)
        self.assertEqual((state, text), ("PREEMPTED", "canceled"))
        self.assert_at_rest_in_time(requested)
        with self.lock:
            mine = [s for s in self.navigator if s.goal_id == self.goal_id(handle)]
        self.assertEqual(mine[-1].state, NavigatorStatus.PREEMPTED)
        # While driving, the distance left along the plan shrinks; the feedback is the robot's pose in map.
        driving = [s.distance_remaining for s in mine if s.state == NavigatorStatus.DRIVING]
        self.assertGreaterEqual(len(driving), 2)
        self.assertLess(driving[-1], driving[0] - 0.1)
        self.assertTrue(feedback, "no action feedback")
        for pose, truth in feedback:
            self.assertEqual(pose.header.frame_id, "map")
            # 0.22 m/s at most: within a feedback period (0.2 s) plus delivery of the truth.
            self.assertLess(math.hypot(pose.pose.position.x - truth[0], pose.pose.position.y - truth[1]), 0.1)

    def test_4_preempted_straight_ahead_without_stopping(self):
        first = self.send(self.pose(-3.0, 6.3, 0.0))
        preempted_at = self.wait_moving()[0]
        second = self.send(self.pose(-2.5, 6.3, 0.0))  # further along the same aisle
        self.assertEqual(self.wait_done(first)[0], "PREEMPTED")
        self.wait_sim_until(preempted_at + 1.0)
        with self.lock:
            speeds = [abs(v) for t, v, _ in self.odom if preempted_at <= t <= preempted_at + 1.0]
        self.assertGreater(min(speeds), 0.1, "the robot slowed down to %.3f m/s for the new goal" % min(speeds))
        state, text = self.wait_done(second)
        self.assertEqual(state, "SUCCEEDED", text)
        self.assert_reached(-2.5, 6.3)

    def test_5_preempted_by_a_goal_in_odom(self):
        first = self.send(self.pose(-2.0, 4.4, 0.0))
        self.wait_moving()
        # The second goal, (-4, 5, pi/2) in map, given in odom: the navigator transforms it with tf.
        odom = self.tf.lookup_transform("map", "odom", rospy.Time(0), rospy.Duration(2.0)).transform
        in_odom = relative((odom.translation.x, odom.translation.y, yaw_of(odom.rotation)), (-4.0, 5.0, math.pi / 2))
        second = self.send(self.pose(*in_odom, frame="odom"))
        state, text = self.wait_done(first)
        self.assertEqual((state, text), ("PREEMPTED", "preempted by goal " + self.goal_id(second)))
        state, text = self.wait_done(second)
        self.assertEqual(state, "SUCCEEDED", text)
        self.assert_reached(-4.0, 5.0)
        _, controller, navigator = self.assert_ids_match(self.goal_id(second))
        self.assertEqual(controller[-1].state, ControllerStatus.GOAL_REACHED)
        self.assertEqual(navigator[-1].state, NavigatorStatus.SUCCEEDED)
        self.assertEqual(navigator[-1].goal.header.frame_id, "map")
        self.assertAlmostEqual(navigator[-1].goal.pose.position.x, -4.0, places=6)
        self.assertAlmostEqual(navigator[-1].goal.pose.position.y, 5.0, places=6)
        self.assertLess(navigator[-1].distance_remaining, 0.01)

    def test_6_refused_second_goal_stops(self):
        first = self.send(self.pose(*FAR_EAST))
        requested = self.wait_moving()[0]
        refused = self.send(self.pose(*self.occupied_goal(), 0.0))
        state, text = self.wait_done(refused)
        self.assertEqual(state, "ABORTED")
        with self.lock:
            planner = self.planner.get(self.goal_id(refused))
        self.assertIsNotNone(planner, "no /planner/status for the refused goal")
        self.assertEqual(planner.code, PlannerStatus.GOAL_OCCUPIED)
        self.assertEqual(text, "GOAL_OCCUPIED: " + planner.message)
        self.assertEqual(self.wait_done(first)[0], "PREEMPTED")
        self.assert_at_rest_in_time(requested)

    def test_7_localization_lost_aborts(self):
        handle = self.send(self.pose(-6.0, 4.4, math.pi))
        requested = self.wait_moving()[0]
        self.localization.publish(LocalizationStatus(state=LocalizationStatus.LOST, message="test: no scan match"))
        state, text = self.wait_done(handle)
        self.assertEqual((state, text), ("ABORTED", "localization lost: test: no scan match"))
        self.assert_at_rest_in_time(requested)

    def test_8_rviz_goal_goes_through_the_action(self):
        with self.lock:
            before = len(self.results)
        self.simple_goal.publish(self.pose(-6.5, 6.3, 0.0))
        deadline = time.monotonic() + WALL_TIMEOUT
        while True:
            with self.lock:
                if len(self.results) > before:
                    result = self.results[before]
                    break
            self.assertLess(time.monotonic(), deadline, "no move_base result for /move_base_simple/goal")
            time.sleep(0.05)
        self.assertEqual(result.status.status, GoalStatus.SUCCEEDED, result.status.text)
        self.assert_reached(-6.5, 6.3)
        self.assert_ids_match(result.status.goal_id.id)


if __name__ == "__main__":
    rospy.init_node("test_navigator")
    rostest.rosrun("tb3_system", "test_navigator", NavigatorTest)
