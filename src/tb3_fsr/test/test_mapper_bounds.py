#!/usr/bin/env python3
"""rostest node: the mapper's grid is bounded whatever /scan and tf claim. A scan with range_max 60 m and no
return grows /map only by the sensor model's 3.5 m (~max_range) plus the grow margin, not to 2481 x 2480 cells;
a scan taken 10 km away (beyond ~max_extent) is rejected and the grid keeps its size."""
import math
import threading
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import LaserScan

MAX_RANGE, GROW_MARGIN, MAX_EXTENT = 3.5, 2.0, 50.0  # config/mapper.yaml


class MapperBoundsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.cond = threading.Condition()
        cls.maps = []
        rospy.Subscriber("map", OccupancyGrid, cls.on_map)
        cls.scan_pub = rospy.Publisher("scan", LaserScan, queue_size=10)
        cls.tf = tf2_ros.StaticTransformBroadcaster()
        while cls.scan_pub.get_num_connections() == 0 and not rospy.is_shutdown():
            rospy.sleep(0.05)

    @classmethod
    def on_map(cls, msg):
        with cls.cond:
            cls.maps.append(msg)
            cls.cond.notify_all()

    def place_laser(self, x, y):
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id, t.child_frame_id = "map", "base_scan"
        t.transform.translation.x, t.transform.translation.y = x, y
        t.transform.rotation.w = 1.0
        self.tf.sendTransform(t)
        rospy.sleep(0.3)  # the mapper's tf listener receives it

    def scan(self, range_max=60.0):
        s = LaserScan()
        s.header.stamp = rospy.Time.now()
        s.header.frame_id = "base_scan"
        s.angle_min, s.angle_increment = 0.0, 2.0 * math.pi / 360
        s.angle_max = s.angle_min + 359 * s.angle_increment
        s.range_min, s.range_max = 0.12, range_max
        s.ranges = [math.inf] * 360
        self.scan_pub.publish(s)

    def next_map(self, count, timeout=5.0):
        deadline = rospy.get_time() + timeout
        with self.cond:
            while len(self.maps) <= count and rospy.get_time() < deadline and not rospy.is_shutdown():
                self.cond.wait(0.1)
            return self.maps[count] if len(self.maps) > count else None

    def extent(self, grid):
        return grid.info.width * grid.info.resolution, grid.info.height * grid.info.resolution

    def test_grid_stays_within_the_sensor_range_and_the_maximum_extent(self):
        limit = 2.0 * (MAX_RANGE + GROW_MARGIN) + 0.2  # the scan's box, margins, lattice rounding
        self.place_laser(0.0, 0.0)
        self.scan()
        first = self.next_map(0)
        self.assertIsNotNone(first, "no /map after a scan")
        self.assertLessEqual(max(self.extent(first)), limit, "grew beyond the sensor model's range")
        # 10 km away: beyond ~max_extent, rejected; the next map (after a good scan 1 m on) is the same size
        # but for that metre.
        self.place_laser(1.0e4, 0.0)
        self.scan()
        rospy.sleep(1.0)  # two publish periods: nothing new, the scan changed nothing
        self.assertEqual(len(self.maps), 1, "a rejected scan changed the map")
        self.place_laser(1.0, 0.0)
        self.scan()
        second = self.next_map(1)
        self.assertIsNotNone(second, "no /map after a good scan")
        self.assertLessEqual(max(self.extent(second)), limit + 1.0 + GROW_MARGIN)
        self.assertLessEqual(max(self.extent(second)), MAX_EXTENT)


if __name__ == "__main__":
    rospy.init_node("test_mapper_bounds")
    rostest.rosrun("tb3_fsr", "test_mapper_bounds", MapperBoundsTest)
