#!/usr/bin/env python3
"""rostest node for the planner's obstacle layer (obstacle_layer.test): the box in the door, which the map does
not have, is in the costmap (/costmap and /costmap_updates) as lethal cells inflated like the map's; a plan through the door is then
NO_PATH; /planner/clear_obstacles forgets the marks (an update frees the door) until the next scans mark it
again."""
import threading
import unittest

import numpy as np
import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from map_msgs.msg import OccupancyGridUpdate
from nav_msgs.msg import OccupancyGrid
from tb3_fsr.msg import PlannerStatus
from tb3_fsr.srv import ClearObstacles, MakePlan

LETHAL, INFLATED = 100, 99


def cell(info, x, y):
    return (int((y - info.origin.position.y) / info.resolution), int((x - info.origin.position.x) / info.resolution))


def pose(x, y):
    p = PoseStamped()
    p.header.frame_id = "map"
    p.pose.position.x, p.pose.position.y, p.pose.orientation.w = x, y, 1.0
    return p


class ObstacleLayerTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.grid, self.info, self.updates = None, None, []
        rospy.Subscriber("costmap", OccupancyGrid, self.on_costmap, queue_size=2)
        rospy.Subscriber("costmap_updates", OccupancyGridUpdate, self.on_update, queue_size=50)
        rospy.wait_for_service("planner/make_plan", timeout=30.0)
        self.make_plan = rospy.ServiceProxy("planner/make_plan", MakePlan)
        self.clear = rospy.ServiceProxy("planner/clear_obstacles", ClearObstacles)

    def on_costmap(self, m):
        with self.lock:
            self.info = m.info
            self.grid = np.array(m.data, dtype=np.int8).reshape(m.info.height, m.info.width)

    def on_update(self, u):
        with self.lock:
            if self.grid is not None:
                self.grid[u.y:u.y + u.height, u.x:u.x + u.width] = np.array(u.data, dtype=np.int8).reshape(u.height,
                                                                                                            u.width)
            self.updates.append(u)

    def value(self, x, y):
        with self.lock:
            return int(self.grid[cell(self.info, x, y)])

    def door_marks(self):
        """x of the lethal cells on the door's centre line where the box's face is (x -0.2..0: the box is 0.2 m
        deep, only its face is seen; a return on the face may fall in the cell just before it), a sample per
        half cell."""
        step = self.info.resolution / 2.0
        return [x for x in np.arange(-0.25 + step / 2.0, 0.0, step) if self.value(x, 0.0) == LETHAL]

    def wait_for(self, what, predicate, seconds=10.0):
        deadline = rospy.Time.now() + rospy.Duration(seconds)
        while not rospy.is_shutdown() and not predicate():
            self.assertLess(rospy.Time.now(), deadline, "timed out waiting for " + what)
            rospy.sleep(0.05)

    def test_the_box_in_the_door_is_marked_planned_around_and_cleared(self):
        self.wait_for("the costmap", lambda: self.grid is not None)
        self.wait_for("the door marked", lambda: self.door_marks())
        face = self.door_marks()[0]
        self.assertEqual(self.value(face - 0.15, 0.0), INFLATED)  # within the inflation radius (0.2 m)
        self.assertEqual(self.value(-1.0, 0.0), 0)                # the free room
        r = self.make_plan(goal_id="through", start=pose(-1.5, 0.0), goal=pose(2.0, 0.0))
        self.assertEqual(r.status.code, PlannerStatus.NO_PATH, r.status.message)
        self.assertEqual(r.status.goal_id, "through")

        # Cleared, the door is free in an update; the next scans mark it again.
        n = len(self.updates)
        cleared = self.clear(x=-1.5, y=0.0, radius=0.0).cleared
        self.assertGreater(cleared, 5)
        self.wait_for("an update", lambda: len(self.updates) > n)
        with self.lock:
            u = self.updates[n]
            self.assertEqual(u.header.frame_id, "map")
            self.assertLess(u.width * u.height, 0.25 * self.info.width * self.info.height)  # a window, not the map
            freed = np.array(u.data, dtype=np.int8).reshape(u.height, u.width)
            r, c = cell(self.info, face, 0.0)
        self.assertEqual(freed[r - u.y, c - u.x], 0, "the door was not freed")
        self.wait_for("the door marked again", lambda: self.door_marks())


if __name__ == "__main__":
    rospy.init_node("test_obstacle_layer")
    rostest.rosrun("tb3_system", "test_obstacle_layer", ObstacleLayerTest)
