#!/usr/bin/env python3
"""rostest node for sim2d's movers (test/data/movers_room.yaml): /sim/movers markers where the mover walks,
the laser's return from it, /sim/contact when it runs into the standing robot and when the robot drives into
a wall. Times are simulated."""
import math
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseWithCovarianceStamped, Twist
from sensor_msgs.msg import LaserScan
from tb3_fsr.msg import Contact
from visualization_msgs.msg import MarkerArray

ROBOT_R, MOVER_R, SPEED = 0.105, 0.25, 0.5


class Sim2dMoversTest(unittest.TestCase):
    def setUp(self):
        self.contacts = []
        rospy.Subscriber("sim/contact", Contact, self.contacts.append, queue_size=100)
        self.cmd = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        self.initial = rospy.Publisher("initialpose", PoseWithCovarianceStamped, queue_size=1)
        while not rospy.is_shutdown() and rospy.Time.now().is_zero():
            rospy.sleep(0.01)

    def test_mover_walks_is_seen_and_runs_into_the_standing_robot(self):
        movers = rospy.wait_for_message("sim/movers", MarkerArray, timeout=10.0)
        m = movers.markers[0]
        self.assertEqual((m.header.frame_id, m.ns, m.id, m.type), ("map", "movers", 0, m.CYLINDER))
        self.assertAlmostEqual(m.scale.x, 2 * MOVER_R, places=6)
        t = m.header.stamp.to_sec()
        self.assertAlmostEqual(m.pose.position.x, -2.0 + SPEED * t, delta=1e-6)
        # The laser (at x = -0.032, beam 180 points backwards) sees the mover's front coming.
        scan = rospy.wait_for_message("scan", LaserScan, timeout=5.0)
        x = -2.0 + SPEED * scan.header.stamp.to_sec()
        self.assertLess(x, -0.4)
        self.assertAlmostEqual(scan.ranges[180], (-0.032 - x) - MOVER_R, delta=1e-4)
        # It stops against the robot: a contact with a mover while the robot stood still.
        deadline = rospy.Time.now() + rospy.Duration(8.0)
        while not rospy.is_shutdown() and not any(c.kind == Contact.MOVER for c in self.contacts):
            self.assertLess(rospy.Time.now(), deadline, "no mover contact")
            rospy.sleep(0.05)
        c = next(c for c in self.contacts if c.kind == Contact.MOVER)
        self.assertEqual(list(c.movers), [0])
        self.assertTrue(c.robot_at_rest)
        self.assertFalse(c.static_world)
        self.assertAlmostEqual(c.header.stamp.to_sec(), (2.0 - ROBOT_R - MOVER_R - 0.001) / SPEED, delta=0.02)
        rospy.sleep(0.5)
        m = rospy.wait_for_message("sim/movers", MarkerArray, timeout=5.0).markers[0]
        self.assertAlmostEqual(m.pose.position.x, -(ROBOT_R + MOVER_R), delta=1e-5)  # standing, touching

        # Taken away, the robot drives into the wall ahead: a static contact, the robot moving.
        pose = PoseWithCovarianceStamped()
        pose.header.frame_id = "map"
        pose.pose.pose.position.x, pose.pose.pose.position.y, pose.pose.pose.orientation.w = 2.5, 1.5, 1.0
        while self.initial.get_num_connections() == 0:
            rospy.sleep(0.01)
        self.initial.publish(pose)
        deadline = rospy.Time.now() + rospy.Duration(6.0)
        while not rospy.is_shutdown() and not any(c.kind == Contact.STATIC for c in self.contacts):
            self.assertLess(rospy.Time.now(), deadline, "no static contact")
            cmd = Twist()
            cmd.linear.x = 0.2
            self.cmd.publish(cmd)
            rospy.sleep(0.05)
        kinds = [c.kind for c in self.contacts]
        self.assertIn(Contact.NONE, kinds[kinds.index(Contact.MOVER):])  # the mover contact ended first
        c = next(c for c in self.contacts if c.kind == Contact.STATIC)
        self.assertFalse(c.robot_at_rest)
        self.assertEqual(list(c.movers), [])


if __name__ == "__main__":
    rospy.init_node("test_sim2d_movers")
    rostest.rosrun("tb3_sim2d", "test_sim2d_movers", Sim2dMoversTest)
