#!/usr/bin/env python3
"""rostest node: a short mapping run on a small world. Waits for the route driver's save at the end of the
route, then checks the published /map (frame, resolution, lattice, growth beyond the start area), scores it
against the world rasterised by the simulator's geometry, and checks that the saved files read back through
the core's loader as the map that was published. With ~scan_matching it also checks that the mapper, not the
simulator, publishes map -> odom."""
import os
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
from nav_msgs.msg import OccupancyGrid
from tf2_msgs.msg import TFMessage

from tb3_fsr.map_file import GridMap, load_map
from tb3_fsr.map_quality import compare
from tb3_system.world_raster import truth_around, world_start


class MappingRunTest(unittest.TestCase):
    def setUp(self):
        self.output = rospy.get_param("~output")
        self.world = rospy.get_param("~world")
        self.scan_matching = rospy.get_param("~scan_matching", False)
        self.maps = []
        self.map_odom_publishers = set()
        self.lock = threading.Lock()
        rospy.Subscriber("/map", OccupancyGrid, self.on_map, queue_size=5)
        rospy.Subscriber("/tf", TFMessage, self.on_tf, queue_size=100)
        self.addCleanup(self.remove_output)

    def remove_output(self):
        for ext in (".pgm", ".yaml"):
            if os.path.exists(self.output + ext):
                os.remove(self.output + ext)

    def on_map(self, msg):
        with self.lock:
            self.maps.append((time.monotonic(), msg))

    def on_tf(self, msg):
        if any(t.header.frame_id == "map" and t.child_frame_id == "odom" for t in msg.transforms):
            self.map_odom_publishers.add(msg._connection_header["callerid"])

    def test_mapping_run(self):
        yaml_path = self.output + ".yaml"
        deadline = time.monotonic() + rospy.get_param("~timeout", 100.0)
        while not os.path.exists(yaml_path) and time.monotonic() < deadline and not rospy.is_shutdown():
            time.sleep(0.2)
        self.assertTrue(os.path.exists(yaml_path), "the route driver's save never came: %s" % yaml_path)
        saved_at = time.monotonic()
        saved = load_map(yaml_path)  # through the core's C++ loader
        # The first /map published after the save (the robot stands still at the end of the route).
        # The wait starts after the load: under load the load alone can take longer than the wait.
        later = []
        wait_until = time.monotonic() + 10.0
        while not later and time.monotonic() < wait_until:
            with self.lock:
                later = [m for t, m in self.maps if t > saved_at + 0.1]
            if not later:
                time.sleep(0.1)
        self.assertTrue(later, "no /map after the save")
        with self.lock:
            self.assertGreater(len(self.maps), 3, "the map should be published repeatedly while it grows")
            first = self.maps[0][1]
        msg = later[0]

        self.assertEqual(msg.header.frame_id, "map")
        resolution = rospy.get_param("/mapper/resolution")  # config/mapper.yaml, as mapper.launch loads it
        self.assertAlmostEqual(msg.info.resolution, resolution, places=6)
        for v in (msg.info.origin.position.x, msg.info.origin.position.y):
            self.assertAlmostEqual(v / resolution, round(v / resolution), places=3,
                                   msg="origin off the %g m lattice" % resolution)
        self.assertEqual(len(msg.data), msg.info.width * msg.info.height)
        self.assertGreaterEqual(msg.info.width * msg.info.height, first.info.width * first.info.height)
        published = GridMap(cells=np.array(msg.data, dtype=np.int8).reshape(msg.info.height, msg.info.width),
                            resolution=msg.info.resolution,
                            origin=(msg.info.origin.position.x, msg.info.origin.position.y, 0.0))

        # Saved and published maps are the same map (a few cells may still have changed after the save).
        self.assertEqual(saved.cells.shape, published.cells.shape)
        self.assertAlmostEqual(saved.origin[0], published.origin[0], places=6)
        self.assertAlmostEqual(saved.origin[1], published.origin[1], places=6)
        self.assertGreater(np.mean(saved.cells == published.cells), 0.99)

        comparison = compare(truth_around(published, self.world), published, world_start(self.world)[:2])
        q = comparison.quality
        rospy.loginfo("test_mapping_run: %s", q.summary())
        self.assertGreaterEqual(q.precision, rospy.get_param("~min_precision", 0.9), q.summary())
        self.assertGreaterEqual(q.recall, rospy.get_param("~min_recall", 0.9), q.summary())
        self.assertGreaterEqual(q.known_free, rospy.get_param("~min_known_free", 0.95), q.summary())

        if self.scan_matching:
            self.assertEqual(self.map_odom_publishers, {"/mapper"})
        else:
            self.assertEqual(self.map_odom_publishers, {"/sim2d"})


if __name__ == "__main__":
    rospy.init_node("test_mapping_run")
    rostest.rosrun("tb3_system", "test_mapping_run", MappingRunTest)
