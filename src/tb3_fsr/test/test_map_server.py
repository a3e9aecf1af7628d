#!/usr/bin/env python3
"""rostest node: the map server publishes a latched /map and /map_metadata and serves static_map, with
the dimensions, origin and cell counts given as parameters (skips when the map file is absent)."""
import os
import unittest

import rospy
import rostest
from nav_msgs.msg import MapMetaData, OccupancyGrid
from nav_msgs.srv import GetMap


class MapServerTest(unittest.TestCase):
    def setUp(self):
        self.map_file = rospy.get_param("~map_file")
        if not os.path.exists(self.map_file):
            self.skipTest("map absent: %s" % self.map_file)

    def counts(self, grid):
        data = grid.data
        return {"occupied": sum(1 for v in data if v == 100), "free": sum(1 for v in data if v == 0),
                "unknown": sum(1 for v in data if v == -1)}

    def test_map_topics_and_service(self):
        grid = rospy.wait_for_message("/map", OccupancyGrid, timeout=20.0)
        meta = rospy.wait_for_message("/map_metadata", MapMetaData, timeout=5.0)
        self.assertEqual(grid.header.frame_id, "map")
        self.assertEqual(grid.info.width, rospy.get_param("~width"))
        self.assertEqual(grid.info.height, rospy.get_param("~height"))
        self.assertAlmostEqual(grid.info.resolution, rospy.get_param("~resolution"), places=6)
        self.assertAlmostEqual(grid.info.origin.position.x, rospy.get_param("~origin_x"), places=6)
        self.assertAlmostEqual(grid.info.origin.position.y, rospy.get_param("~origin_y"), places=6)
        self.assertEqual(len(grid.data), grid.info.width * grid.info.height)
        self.assertEqual(meta.width, grid.info.width)
        self.assertEqual(meta.height, grid.info.height)
        expected = {k: rospy.get_param("~" + k) for k in ("occupied", "free", "unknown")}
        self.assertEqual(self.counts(grid), expected)

        rospy.wait_for_service("static_map", timeout=5.0)
        served = rospy.ServiceProxy("static_map", GetMap)().map
        self.assertEqual(served.info.width, grid.info.width)
        self.assertEqual(tuple(served.data), tuple(grid.data))


if __name__ == "__main__":
    rospy.init_node("test_map_server")
    rostest.rosrun("tb3_fsr", "test_map_server", MapServerTest)
