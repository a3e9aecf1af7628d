#!/usr/bin/env python3
"""Plumbing of a controller node without the simulator: this test is the robot, on simulated time. A wall-clock
thread steps a unicycle every 10 ms like the simulator (exact arcs): /clock, then /odom with the step's pose
and twist (tf map -> odom is the identity). Checks the node's contract: a plan runs once per stamp,
GOAL_REACHED ends with one zero command and silence, a non-finite or wrongly framed plan fails with a reason,
losing the robot (no /clock, no /odom) gives one zero command and FAILED on the wall clock, an empty plan
stops, every /odom is answered on /sim/lockstep_ack, /cmd_vel is always finite and within the Burger's
limits. A plan with a quaternion that is no rotation, or longer than max_plan_poses, stops a driving robot
with FAILED and the reason; a near-unit quaternion is normalised."""
import math
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseStamped, TransformStamped, Twist
from nav_msgs.msg import Odometry, Path
from rosgraph_msgs.msg import Clock
from std_msgs.msg import Header

from tb3_fsr.burger import load_burger
from tb3_fsr.msg import ControllerStatus
from tb3_fsr.orientation import set_yaw

PKG = "tb3_fsr"
BURGER = load_burger()
STEP = 0.01


def arc(x, y, th, v, w, dt):
    if abs(w * dt) < 1e-9:
        return x + v * dt * math.cos(th), y + v * dt * math.sin(th), th
    r = v / w
    th1 = th + w * dt
    return x + r * (math.sin(th1) - math.sin(th)), y - r * (math.cos(th1) - math.cos(th)), th1


class FakeBase:
    """A unicycle that executes /cmd_vel and publishes /clock and /odom every 10 ms of wall time."""

    def __init__(self):
        self.lock = threading.Lock()
        self.x = self.y = self.th = 0.0
        self.steps = 100  # simulated time = steps * STEP, exact to the nanosecond
        self.t = 1.0
        self.cmd = (0.0, 0.0)
        self.publishing = True
        self.commands = []  # (simulated time, wall time, v, omega)
        self.odom_stamps = []
        self.last_odom_wall = None  # wall time of the latest /odom sent
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        identity = TransformStamped()
        identity.header.frame_id, identity.child_frame_id = "map", "odom"
        identity.transform.rotation.w = 1.0
        self.static_tf.sendTransform(identity)
        self.clock = rospy.Publisher("/clock", Clock, queue_size=10)
        self.odom = rospy.Publisher("odom", Odometry, queue_size=10)
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd)
        threading.Thread(target=self.run, daemon=True).start()

    def on_cmd(self, msg):
        with self.lock:
            self.cmd = (msg.linear.x, msg.angular.z)
            self.commands.append((self.t, time.monotonic(), msg.linear.x, msg.angular.z))

    def run(self):
        while not rospy.is_shutdown():
            time.sleep(STEP)
            with self.lock:
                if not self.publishing:  # the simulator is gone: no clock, no odometry
                    continue
                v, w = self.cmd
                if all(math.isfinite(c) for c in self.cmd):
                    self.x, self.y, self.th = arc(self.x, self.y, self.th, v, w, STEP)
                self.steps += 1
                stamp = rospy.Time(self.steps // 100, (self.steps % 100) * 10000000)
                self.t = stamp.to_sec()
                o = Odometry()
                o.header.stamp = stamp
                o.header.frame_id = "odom"
                o.child_frame_id = "base_footprint"
                o.pose.pose.position.x, o.pose.pose.position.y = self.x, self.y
                set_yaw(o.pose.pose.orientation, self.th)
                o.twist.twist.linear.x, o.twist.twist.angular.z = v, w
                self.odom_stamps.append(stamp)
            self.clock.publish(Clock(clock=stamp))
            self.odom.publish(o)
            self.last_odom_wall = time.monotonic()

    def pose(self):
        with self.lock:
            return self.x, self.y, self.th

    def commands_since(self, t0):
        with self.lock:
            return [(c[0], c[2], c[3]) for c in self.commands if c[0] >= t0 - 1e-6]

    def commands_since_wall(self, t0):
        with self.lock:
            return [(c[1], c[2], c[3]) for c in self.commands if c[1] >= t0]


class ControllerNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_controller_node")
        cls.controller = rospy.get_param("~controller")
        cls.base = FakeBase()
        cls.status = None
        cls.states = []
        cls.cond = threading.Condition()
        rospy.Subscriber("controller/status", ControllerStatus, cls.on_status)
        cls.plan_pub = rospy.Publisher("plan", Path, queue_size=1, latch=True)
        rospy.sleep(1.0)

    @classmethod
    def on_status(cls, msg):
        with cls.cond:
            cls.status = msg
            cls.states.append(msg.state)
            cls.cond.notify_all()

    def wait_state(self, states, timeout):
        deadline = rospy.get_time() + timeout
        with self.cond:
            while not rospy.is_shutdown() and rospy.get_time() < deadline:
                if self.status is not None and self.status.state in states:
                    return self.status
                self.cond.wait(0.1)
        self.fail("no state in %s within %.0f s (last: %s)" % (states, timeout, self.status))

    def plan(self, vertices, goal_yaw, frame="map", stamp=None):
        msg = Path()
        msg.header.frame_id = frame
        msg.header.stamp = stamp or rospy.Time.now()
        x0, y0, th0 = self.base.pose()
        pts = [(x0, y0)] + vertices
        for i, (x, y) in enumerate(pts):
            p = PoseStamped()
            p.header = msg.header
            p.pose.position.x, p.pose.position.y = x, y
            if i == 0:
                yaw = th0
            else:
                yaw = math.atan2(y - pts[i - 1][1], x - pts[i - 1][0])
            if i == len(pts) - 1:
                yaw = goal_yaw
            set_yaw(p.pose.orientation, yaw)
            msg.poses.append(p)
        self.plan_pub.publish(msg)
        return msg

    def check_commands(self, commands):
        for _, v, w in commands:
            self.assertTrue(math.isfinite(v) and math.isfinite(w))
            self.assertLessEqual(abs(v), BURGER.max_linear + 1e-9)
            self.assertLessEqual(abs(w), BURGER.max_angular + 1e-9)
            self.assertLessEqual(BURGER.wheel_rim_speed(v, w), BURGER.max_wheel_rim + 1e-9)

    def test_1_goal_reached_then_one_zero_and_silence(self):
        self.assertEqual(self.wait_state([ControllerStatus.IDLE], 5.0).state, ControllerStatus.IDLE)
        t0 = rospy.get_time()
        msg = self.plan([(0.3, 0.0)], math.pi / 2)
        st = self.wait_state([ControllerStatus.TRACKING, ControllerStatus.FINAL_APPROACH], 5.0)
        self.assertEqual(st.plan_stamp, msg.header.stamp)
        self.assertGreater(st.lower_bound_time, 0.3 / BURGER.max_linear)
        st = self.wait_state([ControllerStatus.GOAL_REACHED, ControllerStatus.FAILED], 40.0)
        self.assertEqual(st.state, ControllerStatus.GOAL_REACHED, st.message)
        self.assertGreater(st.steps, 0)
        t_end = rospy.get_time()
        rospy.sleep(1.0)
        x, y, th = self.base.pose()
        self.assertLess(math.hypot(x - 0.3, y), 0.006)
        self.assertLess(abs(math.remainder(th - math.pi / 2, 2 * math.pi)), math.radians(1.2))
        commands = self.base.commands_since(t0)
        self.check_commands(commands)
        after = [c for c in commands if c[0] > t_end + 0.05]
        self.assertEqual(after, [], "the controller must be silent after GOAL_REACHED")
        self.assertEqual(commands[-1][1:], (0.0, 0.0))
        # The same plan again (latched, same stamp): not executed twice.
        t1 = rospy.get_time()
        self.plan_pub.publish(msg)
        rospy.sleep(1.0)
        self.assertEqual(self.base.commands_since(t1), [])
        self.assertEqual(self.status.state, ControllerStatus.GOAL_REACHED)

    def test_2_bad_plans_fail_with_a_reason(self):
        msg = self.plan([(0.5, float("nan"))], 0.0)
        st = self.wait_state([ControllerStatus.FAILED], 5.0)
        self.assertIn("not finite", st.message)
        self.assertEqual(st.plan_stamp, msg.header.stamp)
        rospy.sleep(0.1)  # a new stamp: a plan with the same stamp is the same plan
        self.plan([(0.5, 0.0)], 0.0, frame="odom")
        rospy.sleep(0.5)
        st = self.wait_state([ControllerStatus.FAILED], 5.0)
        self.assertIn("frame", st.message)

    def test_3_lost_robot_gives_one_zero_command_and_fails_on_the_wall_clock(self):
        # Issue 11 item 9: the simulator dies while the robot drives; /clock stops with it, so only a wall-clock
        # watchdog can notice. Today the last non-zero command stays on the wire.
        x, y, _ = self.base.pose()
        msg = self.plan([(x + 1.0, y)], 0.0)
        self.wait_state([ControllerStatus.TRACKING], 5.0)
        time.sleep(1.0)
        self.assertTrue(any(abs(c[1]) > 0.05 or abs(c[2]) > 0.05
                            for c in self.base.commands_since(msg.header.stamp.to_sec())), "driving")
        with self.base.lock:
            self.base.publishing = False
        lost = time.monotonic()
        try:
            deadline = lost + 3.0
            while time.monotonic() < deadline and self.status.state != ControllerStatus.FAILED:
                time.sleep(0.02)
            self.assertEqual(self.status.state, ControllerStatus.FAILED, self.status.message)
            self.assertIn("no odometry for", self.status.message)
            self.assertEqual(self.status.plan_stamp, msg.header.stamp)
            time.sleep(0.5)
            # The answer to the last /odom may still arrive just after it; the watchdog cannot fire before 0.5 s.
            after = self.base.commands_since_wall(lost + 0.3)
            self.assertEqual([c[1:] for c in after], [(0.0, 0.0)], "exactly one zero command")
            # 0.5 s after the last /odom, which may have gone out just before `lost`.
            self.assertGreaterEqual(after[0][0] - self.base.last_odom_wall, 0.5)
            self.assertLess(after[0][0] - lost, 1.0, "within max(0.5 s, 5 steps) of wall time, give or take load")
        finally:
            # The robot is back (and simulated time runs again for the other tests).
            with self.base.lock:
                self.base.publishing = True
        time.sleep(0.5)
        self.assertEqual(self.base.commands_since_wall(lost + 0.6), [])
        self.assertEqual(self.status.state, ControllerStatus.FAILED)

    def test_4_plans_with_bad_quaternions_or_too_many_poses_stop_the_robot(self):
        cases = (("zero", lambda msg: setattr(msg.poses[1].pose, "orientation", type(msg.poses[1].pose.orientation)()),
                  ("plan pose 1: orientation quaternion", "norm 0,")),
                 ("too long", lambda msg: msg.poses.extend([msg.poses[-1]] * 10000),
                  ("exceeds max_plan_poses (10000)",)))
        for name, spoil, words in cases:
            x, y, _ = self.base.pose()
            self.plan([(x + 1.0, y)], 0.0)
            self.wait_state([ControllerStatus.TRACKING], 5.0)
            rospy.sleep(0.5)
            msg = self.plan([(x + 0.5, y + 0.5)], 0.0)
            spoil(msg)
            rospy.sleep(0.05)  # a new stamp (simulated time moves in steps): the same stamp is the same plan
            msg.header.stamp = rospy.Time.now()
            t_bad = rospy.get_time()
            self.plan_pub.publish(msg)
            st = self.wait_state([ControllerStatus.FAILED], 5.0)
            for w in words:
                self.assertIn(w, st.message, name)
            rospy.sleep(0.5)
            after = self.base.commands_since(t_bad)
            self.assertTrue(after, name)
            self.assertEqual(after[-1][1:], (0.0, 0.0), "%s: the robot is stopped" % name)
            self.assertGreater(rospy.get_time() - after[-1][0], 0.3, "%s: then silence" % name)
        # Norm 1.05: a rotation, normalised.
        x, y, _ = self.base.pose()
        msg = self.plan([(x + 0.2, y)], 0.5)
        q = msg.poses[-1].pose.orientation
        q.z, q.w = 1.05 * q.z, 1.05 * q.w
        rospy.sleep(0.05)
        msg.header.stamp = rospy.Time.now()
        self.plan_pub.publish(msg)
        self.wait_state([ControllerStatus.TRACKING, ControllerStatus.FINAL_APPROACH], 5.0)
        st = self.wait_state([ControllerStatus.GOAL_REACHED, ControllerStatus.FAILED], 40.0)
        self.assertEqual(st.state, ControllerStatus.GOAL_REACHED, st.message)
        self.assertLess(abs(math.remainder(self.base.pose()[2] - 0.5, 2 * math.pi)), math.radians(1.2))


    def test_5_empty_plan_stops(self):
        x, y, _ = self.base.pose()
        self.plan([(x + 1.0, y)], 0.0)
        self.wait_state([ControllerStatus.TRACKING], 5.0)
        rospy.sleep(1.0)
        moving = self.base.commands_since(rospy.get_time() - 0.3)
        self.assertTrue(any(abs(c[1]) > 0.01 or abs(c[2]) > 0.01 for c in moving), "drives")
        # An empty plan stops: IDLE, one zero command, then silence.
        t_stop = rospy.get_time()
        empty = Path()
        empty.header.frame_id = "map"
        empty.header.stamp = rospy.Time.now()
        self.plan_pub.publish(empty)
        self.wait_state([ControllerStatus.IDLE], 5.0)
        rospy.sleep(0.5)
        after = self.base.commands_since(t_stop)
        self.check_commands(after)
        self.assertTrue(after, "no command since the empty plan at %.2f: last %s" % (t_stop, self.base.commands[-3:]))
        self.assertEqual(after[-1][1:], (0.0, 0.0), after[-5:])
        self.assertLess(after[-1][0] - t_stop, 0.2, "the zero command comes at once")
        self.assertGreater(rospy.get_time() - after[-1][0], 0.3, "then silence")
        self.check_commands(self.base.commands_since(0.0))

    def test_6_every_odometry_message_is_answered_for_lockstep(self):
        # Issue 11 item 8, the controller's half: the answer carries the step's stamp and the number of /cmd_vel
        # messages sent before it, so a simulator in lockstep can wait for both.
        answers = []
        sub = rospy.Subscriber("sim/lockstep_ack", Header, answers.append, queue_size=1000)
        rospy.sleep(0.5)
        x, y, _ = self.base.pose()
        self.plan([(x + 0.5, y)], 0.0)
        self.wait_state([ControllerStatus.TRACKING], 5.0)
        rospy.sleep(1.0)
        with self.base.lock:
            self.base.publishing = False
        time.sleep(0.3)  # delivery; the odometry watchdog fires only after 0.5 s
        sub.unregister()
        with self.base.lock:
            stamps = set(self.base.odom_stamps)
            received = len(self.base.commands)
            self.base.publishing = True
        self.assertGreater(len(answers), 100)
        for m in answers:
            self.assertIn(m.stamp, stamps)
            self.assertEqual(m.frame_id, "cmd_vel")
        seqs = [m.seq for m in answers]
        self.assertEqual(seqs, sorted(seqs))
        self.assertGreater(seqs[-1], seqs[0] + 50, "one command per step while driving")
        # Every command sent before the last answer has arrived; one more is the odometry watchdog's zero command
        # when the pause outlasted its 0.5 s on a loaded machine.
        self.assertIn(received - seqs[-1], (0, 1))


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_controller_node", ControllerNodeTest)
