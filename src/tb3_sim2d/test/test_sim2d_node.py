#!/usr/bin/env python3
"""rostest node for sim2d: watchdog, non-finite commands, /initialpose teleport (refused outside the world or
with a quaternion that is no rotation; normalised near 1), /sim/reset, contact with a wall and /collision, and
the frames and message fields of the published topics. Times are simulated;
tolerances allow for message delivery (a few steps)."""
import math
import threading
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseWithCovarianceStamped, Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Bool
from std_srvs.srv import Empty
from visualization_msgs.msg import MarkerArray

from tb3_fsr.burger import load_burger
from tb3_fsr.orientation import set_yaw, yaw_of


class Sim2dNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.lock = threading.Lock()
        cls.odom = []
        cls.truth = []
        cls.collision = None
        rospy.Subscriber("odom", Odometry, cls.on_odom, queue_size=1000)
        rospy.Subscriber("base_pose_ground_truth", Odometry, cls.on_truth, queue_size=1000)
        rospy.Subscriber("collision", Bool, cls.on_collision, queue_size=100)
        cls.cmd = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        cls.initial = rospy.Publisher("initialpose", PoseWithCovarianceStamped, queue_size=1, latch=False)
        cls.tf_buffer = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf_buffer)
        rospy.wait_for_service("sim/reset", timeout=20.0)
        while cls.cmd.get_num_connections() == 0:  # commands sent before the connection would be lost
            rospy.sleep(0.01)
        cls.reset = rospy.ServiceProxy("sim/reset", Empty)
        while not rospy.is_shutdown() and rospy.Time.now().is_zero():
            rospy.sleep(0.01)
        cls.wall_x = rospy.get_param("~wall_x")
        cls.radius = load_burger().radius  # what sim2d.launch loads from burger.yaml

    @classmethod
    def on_odom(cls, msg):
        with cls.lock:
            cls.odom.append(msg)

    @classmethod
    def on_truth(cls, msg):
        with cls.lock:
            cls.truth.append(msg)

    @classmethod
    def on_collision(cls, msg):
        cls.collision = msg.data

    def setUp(self):
        self.reset()
        rospy.sleep(0.2)
        with self.lock:
            del self.odom[:]
            del self.truth[:]

    def drive(self, v, w, seconds):
        """Publishes (v, w) at 20 Hz for `seconds`; returns the time of the last command."""
        end = rospy.Time.now() + rospy.Duration(seconds)
        rate = rospy.Rate(20)
        last = rospy.Time.now()
        while not rospy.is_shutdown() and rospy.Time.now() < end:
            msg = Twist()
            msg.linear.x, msg.angular.z = v, w
            self.cmd.publish(msg)
            last = rospy.Time.now()
            rate.sleep()
        return last

    def latest_truth(self):
        with self.lock:
            return self.truth[-1]

    def teleport(self, x, y, yaw, scale=1.0):
        """Sends /initialpose (x, y, yaw) with the quaternion multiplied by scale."""
        msg = PoseWithCovarianceStamped()
        msg.header.frame_id = "map"
        msg.header.stamp = rospy.Time.now()
        msg.pose.pose.position.x, msg.pose.pose.position.y = x, y
        msg.pose.pose.orientation.z = scale * math.sin(yaw / 2)
        msg.pose.pose.orientation.w = scale * math.cos(yaw / 2)
        while self.initial.get_num_connections() == 0:
            rospy.sleep(0.01)
        self.initial.publish(msg)
        rospy.sleep(0.3)

    def test_topics_frames_and_fields(self):
        scan = rospy.wait_for_message("scan", LaserScan, timeout=10.0)
        self.assertEqual(scan.header.frame_id, "base_scan")
        self.assertEqual(len(scan.ranges), 360)
        self.assertAlmostEqual(scan.range_min, 0.12, places=5)
        self.assertAlmostEqual(scan.range_max, 3.5, places=5)
        # From the room's centre the walls are 3 m away at least: ahead (beam 0) 3.032 from the laser.
        self.assertAlmostEqual(scan.ranges[0], 3.032, delta=0.01)
        self.assertTrue(all(math.isinf(r) and r > 0 for r in scan.ranges[40:50]))  # corners beyond 3.5 m
        odom = rospy.wait_for_message("odom", Odometry, timeout=5.0)
        self.assertEqual((odom.header.frame_id, odom.child_frame_id), ("odom", "base_footprint"))
        truth = rospy.wait_for_message("base_pose_ground_truth", Odometry, timeout=5.0)
        self.assertEqual(truth.header.frame_id, "map")
        for parent, child in (("map", "odom"), ("odom", "base_footprint"), ("base_footprint", "base_link"),
                              ("base_link", "base_scan")):
            self.tf_buffer.lookup_transform(parent, child, rospy.Time(0), rospy.Duration(5.0))
        world = rospy.wait_for_message("sim/world", MarkerArray, timeout=5.0)
        self.assertEqual(world.markers[0].header.frame_id, "map")
        self.assertEqual(len(world.markers[0].points), 4 * 4 * 2)  # four walls, four edges each
        laser = self.tf_buffer.lookup_transform("base_footprint", "base_scan", rospy.Time(0), rospy.Duration(1.0))
        self.assertAlmostEqual(laser.transform.translation.x, -0.032, places=6)
        self.assertAlmostEqual(laser.transform.translation.z, 0.182, places=6)

    def test_watchdog_stops_within_half_a_second(self):
        last = self.drive(0.2, 0.0, 1.0)
        rospy.sleep(1.0)
        with self.lock:
            after = [m for m in self.odom if m.header.stamp > last]
        stopped = [m for m in after if m.twist.twist.linear.x == 0.0]
        self.assertTrue(stopped, "the robot never stopped")
        delay = (stopped[0].header.stamp - last).to_sec()
        # Stops 0.5 s after the command arrived: never before, and late only by the delivery time.
        self.assertGreaterEqual(delay, 0.45)
        self.assertLessEqual(delay, 0.6)
        self.assertTrue(all(m.twist.twist.linear.x == 0.0 for m in after if m.header.stamp >= stopped[0].header.stamp))

    def test_non_finite_command_stops_the_robot(self):
        self.drive(0.2, 0.3, 0.5)
        sent = rospy.Time.now()
        self.drive(float("nan"), 0.0, 0.3)
        self.drive(0.1, float("inf"), 0.3)
        with self.lock:
            after = [m for m in self.odom if m.header.stamp > sent + rospy.Duration(0.15)]
        self.assertGreater(len(after), 30)
        self.assertTrue(all(m.twist.twist.linear.x == 0.0 and m.twist.twist.angular.z == 0.0 for m in after))
        xs = [m.pose.pose.position.x for m in after]
        self.assertLess(max(xs) - min(xs), 1e-9)

    def test_initialpose_teleports_with_continuous_odometry(self):
        rospy.sleep(0.1)
        with self.lock:
            odom_before = self.odom[-1].pose.pose.position
        self.teleport(1.0, -1.5, 2.0)
        truth = self.latest_truth().pose.pose
        self.assertAlmostEqual(truth.position.x, 1.0, places=6)
        self.assertAlmostEqual(truth.position.y, -1.5, places=6)
        self.assertAlmostEqual(yaw_of(truth.orientation), 2.0, places=6)
        with self.lock:
            odom_after = self.odom[-1].pose.pose.position
        self.assertAlmostEqual(odom_after.x, odom_before.x, places=9)
        self.assertAlmostEqual(odom_after.y, odom_before.y, places=9)
        t = self.tf_buffer.lookup_transform("map", "base_footprint", rospy.Time(0), rospy.Duration(1.0))
        self.assertAlmostEqual(t.transform.translation.x, 1.0, places=6)
        self.assertAlmostEqual(t.transform.translation.y, -1.5, places=6)
        self.assertAlmostEqual(yaw_of(t.transform.rotation), 2.0, places=6)
        # A pose inside the wall is refused.
        self.teleport(self.wall_x, 0.0, 0.0)
        self.assertAlmostEqual(self.latest_truth().pose.pose.position.x, 1.0, places=6)
        # Reset returns to the start pose.
        self.reset()
        rospy.sleep(0.2)
        self.assertAlmostEqual(self.latest_truth().pose.pose.position.x, 0.0, places=9)
        self.assertAlmostEqual(self.latest_truth().pose.pose.position.y, 0.0, places=9)

    def test_initialpose_outside_the_world_or_not_a_rotation_is_refused(self):
        self.teleport(1.0, 1.0, 0.5, scale=1.05)  # norm 1.05: normalised
        truth = self.latest_truth().pose.pose
        self.assertAlmostEqual(truth.position.x, 1.0, places=6)
        self.assertAlmostEqual(yaw_of(truth.orientation), 0.5, places=6)
        for x, y, scale in ((50.0, 50.0, 1.0),   # out of the building (the room spans +-3.05 m)
                            (-1.0, 2.0, 0.0),    # all-zero quaternion
                            (-1.0, 2.0, 1.2)):   # norm 1.2
            self.teleport(x, y, 0.0, scale=scale)
            truth = self.latest_truth().pose.pose
            self.assertAlmostEqual(truth.position.x, 1.0, places=6, msg="(%s, %s) scale %s" % (x, y, scale))
            self.assertAlmostEqual(truth.position.y, 1.0, places=6)
            self.assertAlmostEqual(yaw_of(truth.orientation), 0.5, places=6)

    def test_driving_into_a_wall_stops_at_contact(self):
        self.teleport(self.wall_x - 0.6, 0.0, 0.0)
        self.assertFalse(self.collision)
        self.drive(0.22, 0.0, 3.5)  # 0.77 m of commands for 0.495 m of room
        contact = self.wall_x - self.radius
        with self.lock:
            xs = [m.pose.pose.position.x for m in self.truth]
        self.assertLessEqual(max(xs), contact + 1e-9)
        self.assertAlmostEqual(xs[-1], contact, delta=1e-4)
        self.assertTrue(self.collision)
        self.drive(-0.1, 0.0, 0.5)
        rospy.sleep(0.1)
        self.assertFalse(self.collision)


if __name__ == "__main__":
    rospy.init_node("test_sim2d_node")
    rostest.rosrun("tb3_sim2d", "test_sim2d_node", Sim2dNodeTest)
