#!/usr/bin/env python3
"""Plumbing of a controller node without the simulator: this test is the robot. It integrates /cmd_vel
(exact arcs) and publishes tf map -> base_footprint and /odom, then checks the node's contract: a plan runs
once per stamp, GOAL_REACHED ends with one zero command and silence, a non-finite or wrongly framed plan
fails with a reason, a stale pose gives zero commands, an empty plan stops, /cmd_vel is always finite and
within the Burger's limits. A plan with a quaternion that is no rotation, or longer than max_plan_poses, stops a
driving robot with FAILED and the reason; a near-unit quaternion is normalised."""
import math
import threading
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseStamped, TransformStamped, Twist
from nav_msgs.msg import Odometry, Path

from tb3_fsr.burger import load_burger
from tb3_fsr.msg import ControllerStatus
from tb3_fsr.orientation import set_yaw

PKG = "tb3_fsr"
BURGER = load_burger()


def arc(x, y, th, v, w, dt):
    if abs(w * dt) < 1e-9:
        return x + v * dt * math.cos(th), y + v * dt * math.sin(th), th
    r = v / w
    th1 = th + w * dt
    return x + r * (math.sin(th1) - math.sin(th)), y - r * (math.cos(th1) - math.cos(th)), th1


class FakeBase:
    """A unicycle that executes /cmd_vel and reports its pose on tf and /odom at 100 Hz."""

    def __init__(self):
        self.lock = threading.Lock()
        self.x = self.y = self.th = 0.0
        self.cmd = (0.0, 0.0)
        self.publishing = True
        self.commands = []  # (wall time, v, omega)
        self.tf = tf2_ros.TransformBroadcaster()
        self.odom = rospy.Publisher("odom", Odometry, queue_size=10)
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd)
        self.last = rospy.Time.now()
        self.timer = rospy.Timer(rospy.Duration(0.01), self.tick)

    def on_cmd(self, msg):
        with self.lock:
            self.cmd = (msg.linear.x, msg.angular.z)
            self.commands.append((rospy.get_time(), msg.linear.x, msg.angular.z))

    def tick(self, _):
        now = rospy.Time.now()
        with self.lock:
            dt = (now - self.last).to_sec()
            self.last = now
            v, w = self.cmd
            if all(math.isfinite(c) for c in self.cmd):
                self.x, self.y, self.th = arc(self.x, self.y, self.th, v, w, dt)
            if not self.publishing:
                return
            t = TransformStamped()
            t.header.stamp = now
            t.header.frame_id = "map"
            t.child_frame_id = "base_footprint"
            t.transform.translation.x, t.transform.translation.y = self.x, self.y
            set_yaw(t.transform.rotation, self.th)
            o = Odometry()
            o.header.stamp = now
            o.header.frame_id = "odom"
            o.child_frame_id = "base_footprint"
            o.twist.twist.linear.x, o.twist.twist.angular.z = v, w
        self.tf.sendTransform(t)
        self.odom.publish(o)

    def pose(self):
        with self.lock:
            return self.x, self.y, self.th

    def commands_since(self, t0):
        with self.lock:
            return [c for c in self.commands if c[0] >= t0]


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
        self.plan([(0.5, 0.0)], 0.0, frame="odom")
        rospy.sleep(0.5)
        st = self.wait_state([ControllerStatus.FAILED], 5.0)
        self.assertIn("frame", st.message)

    def test_3_stale_pose_gives_zero_commands_and_empty_plan_stops(self):
        x, y, _ = self.base.pose()
        self.plan([(x + 1.0, y)], 0.0)
        self.wait_state([ControllerStatus.TRACKING], 5.0)
        rospy.sleep(1.5)
        with self.base.lock:
            self.base.publishing = False
        rospy.sleep(0.7)  # past the 0.5 s pose timeout
        t_stale = rospy.get_time()
        rospy.sleep(0.5)
        stale = self.base.commands_since(t_stale)
        self.assertGreater(len(stale), 10, "zero commands keep the robot stopped while the pose is stale")
        self.assertTrue(all(c[1:] == (0.0, 0.0) for c in stale))
        self.assertEqual(self.status.state, ControllerStatus.TRACKING)
        with self.base.lock:
            self.base.publishing = True
        rospy.sleep(0.5)
        moving = self.base.commands_since(rospy.get_time() - 0.3)
        self.assertTrue(any(abs(c[1]) > 0.01 or abs(c[2]) > 0.01 for c in moving), "drives again")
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
        self.assertEqual(after[-1][1:], (0.0, 0.0))
        self.assertLess(after[-1][0] - t_stop, 0.2, "the zero command comes at once")
        self.assertGreater(rospy.get_time() - after[-1][0], 0.3, "then silence")
        self.check_commands(self.base.commands_since(0.0))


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
        msg.header.stamp = rospy.Time.now()
        self.plan_pub.publish(msg)
        self.wait_state([ControllerStatus.TRACKING, ControllerStatus.FINAL_APPROACH], 5.0)
        st = self.wait_state([ControllerStatus.GOAL_REACHED, ControllerStatus.FAILED], 40.0)
        self.assertEqual(st.state, ControllerStatus.GOAL_REACHED, st.message)
        self.assertLess(abs(math.remainder(self.base.pose()[2] - 0.5, 2 * math.pi)), math.radians(1.2))


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_controller_node", ControllerNodeTest)
