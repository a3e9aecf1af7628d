#!/usr/bin/env python3
"""rostest node for the planner: publishes map -> base_footprint at a free start cell taken from /costmap,
sends a reachable free goal and an occupied goal taken from /map on /move_base_simple/goal, and checks
the /plan (endpoints, yaw convention, collision-free on /costmap) and the GOAL_OCCUPIED status with no
new plan. Also checks the make_plan service. Skips when the map file is absent."""
import collections
import math
import os
import threading
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseStamped, TransformStamped
from nav_msgs.msg import OccupancyGrid, Path
from nav_msgs.srv import GetPlan
from tb3_fsr.msg import PlannerStatus
from tb3_fsr.orientation import set_yaw, yaw_of
from tb3_fsr.planar import angle_diff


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
        self.lock = threading.Lock()
        self.plans = []
        self.statuses = []
        rospy.Subscriber("/plan", Path, self.on_plan)
        rospy.Subscriber("/planner/status", PlannerStatus, self.on_status)
        self.goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1)
        self.map = Grid(rospy.wait_for_message("/map", OccupancyGrid, timeout=30.0))
        self.costmap = Grid(rospy.wait_for_message("/costmap", OccupancyGrid, timeout=30.0))

    def on_plan(self, msg):
        with self.lock:
            self.plans.append(msg)

    def on_status(self, msg):
        with self.lock:
            self.statuses.append(msg)

    def wait_for(self, predicate, timeout):
        end = rospy.Time.now() + rospy.Duration(timeout)
        while not rospy.is_shutdown() and rospy.Time.now() < end:
            with self.lock:
                if predicate():
                    return True
            rospy.sleep(0.05)
        return False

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

    def send_goal(self, x, y, yaw):
        goal = PoseStamped()
        goal.header.frame_id = "map"
        goal.header.stamp = rospy.Time.now()
        goal.pose.position.x, goal.pose.position.y = x, y
        set_yaw(goal.pose.orientation, yaw)
        self.goal_pub.publish(goal)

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

    def test_goals_and_service(self):
        start, goal, reach = self.pick_start_and_goal()
        start_yaw, goal_yaw = 0.3, -2.0
        broadcaster = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id, t.child_frame_id = "map", "base_footprint"
        t.transform.translation.x, t.transform.translation.y = start
        set_yaw(t.transform.rotation, start_yaw)
        broadcaster.sendTransform(t)
        self.assertTrue(self.wait_for(lambda: self.goal_pub.get_num_connections() > 0, 10.0), "planner not subscribed")
        rospy.sleep(0.5)  # let the planner's tf listener receive the static transform

        # A reachable free goal: a valid plan and an OK status.
        self.send_goal(goal[0], goal[1], goal_yaw)
        self.assertTrue(self.wait_for(lambda: self.plans and self.statuses, 15.0), "no /plan for a free goal")
        with self.lock:
            plan, status = self.plans[-1], self.statuses[-1]
        self.assertEqual(status.code, PlannerStatus.OK, status.message)
        length = self.check_path(plan, start, start_yaw, goal, goal_yaw)
        self.assertAlmostEqual(status.length, length, places=3)
        self.assertGreater(status.node_count, 0)

        # A goal in an obstacle: GOAL_OCCUPIED and no new plan.
        plans_before, statuses_before = len(self.plans), len(self.statuses)
        occupied = self.occupied_goal()
        self.send_goal(occupied[0], occupied[1], 0.0)
        self.assertTrue(self.wait_for(lambda: len(self.statuses) > statuses_before, 10.0), "no status for an occupied goal")
        with self.lock:
            self.assertEqual(self.statuses[-1].code, PlannerStatus.GOAL_OCCUPIED, self.statuses[-1].message)
        rospy.sleep(1.0)
        with self.lock:
            self.assertEqual(len(self.plans), plans_before, "a plan was published for an occupied goal")

        # The service plans between two given poses and returns an empty plan for a bad goal.
        rospy.wait_for_service("/planner/make_plan", timeout=5.0)
        make_plan = rospy.ServiceProxy("/planner/make_plan", GetPlan)
        request_start, request_goal = PoseStamped(), PoseStamped()
        request_start.header.frame_id = request_goal.header.frame_id = "map"
        request_start.pose.position.x, request_start.pose.position.y = goal
        request_start.pose.orientation.w = 1.0
        request_goal.pose.position.x, request_goal.pose.position.y = start
        request_goal.pose.orientation.w = 1.0
        served = make_plan(start=request_start, goal=request_goal, tolerance=0.0).plan
        self.check_path(served, goal, 0.0, start, 0.0)
        request_goal.pose.position.x = float("nan")
        statuses_before = len(self.statuses)
        self.assertEqual(len(make_plan(start=request_start, goal=request_goal, tolerance=0.0).plan.poses), 0)
        self.assertTrue(self.wait_for(lambda: len(self.statuses) > statuses_before and
                                      self.statuses[-1].code == PlannerStatus.INVALID_REQUEST, 5.0),
                        "no INVALID_REQUEST status for a NaN goal")
        self.assertEqual(len(self.plans), plans_before, "the service must not publish /plan")


if __name__ == "__main__":
    rospy.init_node("test_planner_node")
    rostest.rosrun("tb3_fsr", "test_planner_node", PlannerNodeTest)
