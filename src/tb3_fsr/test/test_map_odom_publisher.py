#!/usr/bin/env python3
"""rostest node: map_odom_publisher makes map->base_footprint equal the last /initialpose (and the initial
initial map->odom before any), whatever odometry has accumulated; a pose in another frame, outside the map
(/map, published here), or with a quaternion that is no rotation is ignored; a near-unit one is normalised."""
import math
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseWithCovarianceStamped, TransformStamped
from nav_msgs.msg import OccupancyGrid

from tb3_fsr.orientation import quaternion_from_yaw, yaw_of
from tb3_fsr.planar import compose, normalize_angle

ODOM_BASE = (0.7, 0.3, -1.2)  # where odometry says the robot is


class MapOdomPublisherTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.buffer = tf2_ros.Buffer()
        cls.listener = tf2_ros.TransformListener(cls.buffer)
        cls.odom = tf2_ros.TransformBroadcaster()
        cls.timer = rospy.Timer(rospy.Duration(0.02), cls.publish_odom)
        cls.pub = rospy.Publisher("/initialpose", PoseWithCovarianceStamped, queue_size=1)
        # A 20 m x 20 m map centred on the origin.
        cls.map_pub = rospy.Publisher("/map", OccupancyGrid, queue_size=1, latch=True)
        grid = OccupancyGrid()
        grid.header.frame_id = "map"
        grid.info.width = grid.info.height = 200
        grid.info.resolution = 0.1
        grid.info.origin.position.x = grid.info.origin.position.y = -10.0
        grid.info.origin.orientation.w = 1.0
        grid.data = [0] * (200 * 200)
        cls.map_pub.publish(grid)

    @classmethod
    def publish_odom(cls, _):
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id, t.child_frame_id = "odom", "base_footprint"
        t.transform.translation.x, t.transform.translation.y = ODOM_BASE[:2]
        (t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z,
         t.transform.rotation.w) = quaternion_from_yaw(ODOM_BASE[2])
        cls.odom.sendTransform(t)

    def robot_in_map(self):
        t = self.buffer.lookup_transform("map", "base_footprint", rospy.Time(0), rospy.Duration(5.0))
        return t.transform.translation.x, t.transform.translation.y, yaw_of(t.transform.rotation)

    def wait_for_pose(self, expected, timeout=10.0):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        pose = None
        while rospy.Time.now() < deadline:
            try:
                pose = self.robot_in_map()
            except tf2_ros.TransformException:
                pose = None
            if pose and math.hypot(pose[0] - expected[0], pose[1] - expected[1]) < 1e-6 and \
                    abs(normalize_angle(pose[2] - expected[2])) < 1e-6:
                return pose
            rospy.sleep(0.05)
        self.fail("map->base_footprint is %s, expected %s" % (pose, expected))

    def send(self, pose, frame="map", scale=1.0):
        """Sends pose (x, y, yaw) with its quaternion multiplied by scale."""
        m = PoseWithCovarianceStamped()
        m.header.frame_id, m.header.stamp = frame, rospy.Time.now()
        m.pose.pose.position.x, m.pose.pose.position.y = pose[:2]
        (m.pose.pose.orientation.x, m.pose.pose.orientation.y, m.pose.pose.orientation.z,
         m.pose.pose.orientation.w) = (scale * c for c in quaternion_from_yaw(pose[2]))
        while self.pub.get_num_connections() == 0 and not rospy.is_shutdown():
            rospy.sleep(0.05)
        self.pub.publish(m)

    def test_1_initial_pose_then_estimates(self):
        self.wait_for_pose(compose((1.0, -2.0, 0.5), ODOM_BASE))
        self.send((3.0, 1.5, 2.0))
        self.wait_for_pose((3.0, 1.5, 2.0))
        self.send((-4.0, 0.0, math.pi))
        self.wait_for_pose((-4.0, 0.0, math.pi))
        self.send((9.0, 9.0, 0.0), frame="odom")  # wrong frame: ignored
        rospy.sleep(1.0)
        self.wait_for_pose((-4.0, 0.0, math.pi), timeout=1.0)

    def test_2_bad_estimates_are_ignored_and_near_unit_quaternions_normalised(self):
        while self.map_pub.get_num_connections() == 0 and not rospy.is_shutdown():
            rospy.sleep(0.05)
        rospy.sleep(0.5)  # the latched map reaches the node on connection
        self.send((2.0, 2.0, 1.0), scale=1.08)  # norm 1.08: a rotation by 1 rad
        self.wait_for_pose((2.0, 2.0, 1.0))
        self.send((50.0, 50.0, 0.0))  # outside the 20 m map
        self.send((3.0, 3.0, 0.0), scale=0.0)  # all-zero quaternion
        self.send((3.0, 3.0, 0.0), scale=1.2)  # norm 1.2
        rospy.sleep(1.0)
        self.wait_for_pose((2.0, 2.0, 1.0), timeout=1.0)


if __name__ == "__main__":
    rospy.init_node("test_map_odom_publisher")
    rostest.rosrun("tb3_fsr", "test_map_odom_publisher", MapOdomPublisherTest)
