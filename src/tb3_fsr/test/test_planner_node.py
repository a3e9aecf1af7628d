#!/usr/bin/env python3
"""rostest node for the planner's /planner/make_plan: from a free start cell taken from /costmap, asks for a
reachable free goal and an occupied goal taken from /map, and checks the plan (endpoints, yaw convention,
collision-free on /costmap), the GOAL_OCCUPIED and INVALID_REQUEST statuses with empty plans, the goal id
echoed in the response and on the latched /planner/status, and that the planner neither publishes /plan nor
takes /move_base_simple/goal (the navigator does). Also checks that the node's costmap from /map has exactly
as many free cells as the `plan` CLI's from the same YAML (both build from the resolution rounded to /map's
float32). Skips when the map file is absent."""
import collections
import math
import os
import re
import subprocess
import unittest

import rosgraph
import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid
from tb3_fsr.msg import PlannerStatus
from tb3_fsr.orientation import set_yaw, yaw_of
from tb3_fsr.planar import angle_diff
from tb3_fsr.srv import MakePlan


class Grid(object):
    def __init__(self, msg):
        self.w, self.h = msg.info.width, msg.info.height
        self.res = msg.info.resolution
        self.ox, self.oy = msg.info.origin.position.x, msg.info.origin.position.y
        self.data = msg.data

    def value(self, x, y):
        cx, cy = int(math.floor((x - self.ox) / self.res)), int(math.floor((y - self.oy) / self.res))
        if cx < 0 or cy < 0 or cx >= self.w or cy >= self.h:
            return None
        return self.data[cy * self.w + cx]

    def centre(self, i):
        return self.ox + (i % self.w + 0.5) * self.res, self.oy + (i // self.w + 0.5) * self.res

    def bfs(self, sources, passable):
        """4-connected BFS distances (in cells) from the source cells over passable cells."""
        dist = {s: 0 for s in sources}
        queue = collections.deque(sources)
        while queue:
            i = queue.popleft()
            x, y = i % self.w, i // self.w
            for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
                if 0 <= nx < self.w and 0 <= ny < self.h:
                    j = ny * self.w + nx
                    if j not in dist and passable(j):
                        dist[j] = dist[i] + 1
                        queue.append(j)
        return dist


class PlannerNodeTest(unittest.TestCase):
    def setUp(self):
        self.map_file = rospy.get_param("~map_file")
        if not os.path.exists(self.map_file):
            self.skipTest("map absent: %s" % self.map_file)
        self.map = Grid(rospy.wait_for_message("/map", OccupancyGrid, timeout=30.0))
        self.costmap = Grid(rospy.wait_for_message("/costmap", OccupancyGrid, timeout=30.0))
        rospy.wait_for_service("/planner/make_plan", timeout=10.0)
        self.make_plan = rospy.ServiceProxy("/planner/make_plan", MakePlan)

    def pick_start_and_goal(self):
        c = self.costmap
        free = lambda i: c.data[i] == 0  # noqa: E731
        blocked = [i for i in range(c.w * c.h) if not free(i)]
        clearance = c.bfs(blocked, free)  # cells to the nearest blocked cell
        start = max(clearance, key=lambda i: (clearance[i], -i))
        reach = c.bfs([start], free)
        # The farthest reachable cell a few cells clear of the inflation, free in /map as well.
        candidates = [i for i in reach if clearance.get(i, 0) >= 3 and self.map.value(*c.centre(i)) == 0]
        goal = max(candidates, key=lambda i: (reach[i], -i))
        return c.centre(start), c.centre(goal), reach

    def occupied_goal(self):
        m = self.map
        occupied = [i for i in range(m.w * m.h) if m.data[i] == 100]
        cx, cy = m.w / 2.0, m.h / 2.0
        return m.centre(min(occupied, key=lambda i: ((i % m.w - cx) ** 2 + (i // m.w - cy) ** 2, i)))

    @staticmethod
    def pose(x, y, yaw):
        p = PoseStamped()
        p.header.frame_id = "map"
        p.pose.position.x, p.pose.position.y = x, y
        set_yaw(p.pose.orientation, yaw)
        return p

    def latched_status(self):
        """What a subscriber that arrives now gets from the latched /planner/status."""
        return rospy.wait_for_message("/planner/status", PlannerStatus, timeout=5.0)

    def check_path(self, path, start, start_yaw, goal, goal_yaw):
        self.assertEqual(path.header.frame_id, "map")
        self.assertFalse(path.header.stamp.is_zero())
        poses = path.poses
        self.assertGreaterEqual(len(poses), 2)
        pts = [(p.pose.position.x, p.pose.position.y) for p in poses]
        self.assertAlmostEqual(pts[0][0], start[0], places=6)
        self.assertAlmostEqual(pts[0][1], start[1], places=6)
        self.assertAlmostEqual(pts[-1][0], goal[0], places=6)
        self.assertAlmostEqual(pts[-1][1], goal[1], places=6)
        self.assertLess(abs(angle_diff(yaw_of(poses[0].pose.orientation), start_yaw)), 1e-6)
        self.assertLess(abs(angle_diff(yaw_of(poses[-1].pose.orientation), goal_yaw)), 1e-6)
        for i in range(1, len(poses) - 1):
            arriving = math.atan2(pts[i][1] - pts[i - 1][1], pts[i][0] - pts[i - 1][0])
            self.assertLess(abs(angle_diff(yaw_of(poses[i].pose.orientation), arriving)), 1e-6)
        step = self.costmap.res / 4.0
        for (ax, ay), (bx, by) in zip(pts, pts[1:]):
            n = max(1, int(math.ceil(math.hypot(bx - ax, by - ay) / step)))
            for k in range(n + 1):
                t = float(k) / n
                x, y = ax + (bx - ax) * t, ay + (by - ay) * t
                self.assertEqual(self.costmap.value(x, y), 0, "path crosses a blocked cell at (%.3f, %.3f)" % (x, y))
        return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(pts, pts[1:]))

    def test_costmap_from_map_equals_the_clis(self):
        node_free = sum(1 for v in self.costmap.data if v == 0)
        cli = subprocess.run(["rosrun", "tb3_fsr", "plan", "--map", self.map_file, "--inflation-radius",
                              str(rospy.get_param("/planner/inflation_radius")), "--start", "0", "0", "--goal", "0", "0"],
                             capture_output=True, text=True, timeout=30)
        found = re.search(r"(\d+) free cells", cli.stderr)
        self.assertIsNotNone(found, cli.stderr)
        rospy.loginfo("free cells: planner node %d, plan CLI %s (%s)", node_free, found.group(1), self.map_file)
        self.assertEqual(node_free, int(found.group(1)))

    def test_make_plan(self):
        start, goal, _ = self.pick_start_and_goal()
        start_yaw, goal_yaw = 0.3, -2.0

        # A reachable free goal: a valid plan and an OK status, both with the request's goal id.
        res = self.make_plan(goal_id="goal-1", start=self.pose(start[0], start[1], start_yaw),
                             goal=self.pose(goal[0], goal[1], goal_yaw))
        self.assertEqual(res.status.code, PlannerStatus.OK, res.status.message)
        self.assertEqual(res.status.goal_id, "goal-1")
        length = self.check_path(res.plan, start, start_yaw, goal, goal_yaw)
        self.assertAlmostEqual(res.status.length, length, places=3)
        self.assertGreater(res.status.node_count, 0)
        latched = self.latched_status()
        self.assertEqual((latched.goal_id, latched.code), ("goal-1", PlannerStatus.OK))

        # And back: the start and goal swapped.
        res = self.make_plan(goal_id="goal-2", start=self.pose(goal[0], goal[1], 0.0),
                             goal=self.pose(start[0], start[1], 0.0))
        self.assertEqual(res.status.code, PlannerStatus.OK, res.status.message)
        self.check_path(res.plan, goal, 0.0, start, 0.0)

        # A goal in an obstacle: GOAL_OCCUPIED and no plan.
        occupied = self.occupied_goal()
        res = self.make_plan(goal_id="goal-3", start=self.pose(start[0], start[1], 0.0),
                             goal=self.pose(occupied[0], occupied[1], 0.0))
        self.assertEqual(res.status.code, PlannerStatus.GOAL_OCCUPIED, res.status.message)
        self.assertEqual(res.status.goal_id, "goal-3")
        self.assertEqual(len(res.plan.poses), 0)
        latched = self.latched_status()
        self.assertEqual((latched.goal_id, latched.code), ("goal-3", PlannerStatus.GOAL_OCCUPIED))

        # A NaN goal: INVALID_REQUEST and no plan.
        bad = self.pose(start[0], start[1], 0.0)
        bad.pose.position.x = float("nan")
        res = self.make_plan(goal_id="goal-4", start=self.pose(start[0], start[1], 0.0), goal=bad)
        self.assertEqual(res.status.code, PlannerStatus.INVALID_REQUEST, res.status.message)
        self.assertEqual(len(res.plan.poses), 0)
        self.assertEqual(self.latched_status().goal_id, "goal-4")

    def test_goal_topics_belong_to_the_navigator(self):
        publishers, subscribers, _ = rosgraph.Master(rospy.get_name()).getSystemState()
        self.assertNotIn("/planner", dict(publishers).get("/plan", []))
        self.assertNotIn("/planner", dict(subscribers).get("/move_base_simple/goal", []))


if __name__ == "__main__":
    rospy.init_node("test_planner_node")
    rostest.rosrun("tb3_fsr", "test_planner_node", PlannerNodeTest)
