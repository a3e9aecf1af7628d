#!/usr/bin/env python3
"""rostest node: a laser return right in front of a full-speed command. 0.22 m/s goes to controller/cmd_vel at
20 Hz for 4 s towards a box; the collision monitor must slow and stop the robot short of it (the ground truth
never touches it, /collision stays false), say STOPPED with the reason on /safety/status, and pass commands
away from the box unchanged."""
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from std_msgs.msg import Bool
from tb3_fsr.burger import load_burger
from tb3_fsr.msg import SafetyStatus


class CollisionMonitorTest(unittest.TestCase):
    def setUp(self):
        self.burger = load_burger()
        self.xs, self.status, self.out, self.contact = [], [], [], False
        rospy.Subscriber("base_pose_ground_truth", Odometry, lambda m: self.xs.append(m.pose.pose.position.x),
                         queue_size=1000)
        rospy.Subscriber("collision", Bool, self.on_collision, queue_size=1000)
        rospy.Subscriber("safety/status", SafetyStatus, self.status.append, queue_size=100)
        rospy.Subscriber("cmd_vel", Twist, lambda m: self.out.append((m.linear.x, m.angular.z)), queue_size=1000)
        self.cmd = rospy.Publisher("controller/cmd_vel", Twist, queue_size=10)
        while not rospy.is_shutdown() and (rospy.Time.now().is_zero() or self.cmd.get_num_connections() == 0):
            rospy.sleep(0.01)
        rospy.wait_for_message("scan", rospy.AnyMsg, timeout=10.0)

    def on_collision(self, m):
        self.contact = self.contact or m.data

    def drive(self, v, seconds):
        end = rospy.Time.now() + rospy.Duration(seconds)
        rate = rospy.Rate(20)
        while not rospy.is_shutdown() and rospy.Time.now() < end:
            msg = Twist()
            msg.linear.x = v
            self.cmd.publish(msg)
            rate.sleep()

    def test_full_speed_at_a_box_stops_short(self):
        self.drive(self.burger.max_linear, 4.0)
        face = rospy.get_param("~box_face")
        edge = max(self.xs) + self.burger.radius
        self.assertFalse(self.contact, "the robot touched the box")
        self.assertLess(edge, face - 0.03, "stopped %.3f m short of the box" % (face - edge))
        self.assertGreater(edge, face - 0.12, "stopped too early: %.3f m short" % (face - edge))
        states = [s.state for s in self.status]
        self.assertIn(SafetyStatus.SLOWING, states)
        self.assertEqual(states[-1], SafetyStatus.STOPPED)
        stopped = next(s for s in self.status if s.state == SafetyStatus.STOPPED)
        self.assertIn("laser return", stopped.reason)
        self.assertGreaterEqual(self.status[-1].stops, 1)
        self.assertTrue(any(v == self.burger.max_linear for v, _ in self.out), "the first commands pass unchanged")
        self.assertEqual(self.out[-1], (0.0, 0.0))
        # Backing away is not held back.
        del self.out[:]
        self.drive(-0.1, 0.5)
        self.assertTrue(self.out and all(v == -0.1 for v, _ in self.out), self.out[:5])


if __name__ == "__main__":
    rospy.init_node("test_collision_monitor")
    rostest.rosrun("tb3_system", "test_collision_monitor", CollisionMonitorTest)
