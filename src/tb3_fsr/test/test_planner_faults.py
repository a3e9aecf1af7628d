#!/usr/bin/env python3
"""rostest node: the planner refuses bad input with a reason and keeps working.

- /planner/make_plan goals and starts whose quaternion is no rotation (all zero, norm outside [0.9, 1.1]):
  INVALID_REQUEST naming the quaternion, no plan; a near-unit one (norm 1.05) is normalised;
- malformed /map messages (data size, NaN resolution, infinite origin, zero origin quaternion, more cells
  than max_map_cells): INVALID_MAP with the reason, /costmap unchanged, and later goals are planned on the
  last good map."""
import math
import threading
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid

from tb3_fsr.msg import PlannerStatus
from tb3_fsr.orientation import yaw_of
from tb3_fsr.srv import MakePlan

START = (0.5, 0.5)
GOAL = (2.5, 2.0)


def room_map():
    """A 3 m x 2.5 m room at 5 cm: walls on the border, free inside."""
    m = OccupancyGrid()
    m.header.frame_id = "map"
    m.info.width, m.info.height, m.info.resolution = 60, 50, 0.05
    m.info.origin.orientation.w = 1.0
    m.data = [100 if x in (0, 59) or y in (0, 49) else 0 for y in range(50) for x in range(60)]
    return m


def pose_stamped(x, y, q):
    p = PoseStamped()
    p.header.frame_id = "map"
    p.header.stamp = rospy.Time.now()
    p.pose.position.x, p.pose.position.y = x, y
    p.pose.orientation.x, p.pose.orientation.y, p.pose.orientation.z, p.pose.orientation.w = q
    return p


def yaw_quaternion(yaw, scale=1.0):
    return 0.0, 0.0, scale * math.sin(yaw / 2), scale * math.cos(yaw / 2)


class PlannerFaultsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.cond = threading.Condition()
        cls.statuses, cls.costmaps = [], []
        rospy.Subscriber("/planner/status", PlannerStatus, cls.collect(cls.statuses))
        rospy.Subscriber("/costmap", OccupancyGrid, cls.collect(cls.costmaps))
        cls.map_pub = rospy.Publisher("/map", OccupancyGrid, queue_size=1, latch=True)
        cls.map_pub.publish(room_map())
        with cls.cond:
            cls.cond.wait_for(lambda: cls.costmaps, 20.0)
        rospy.wait_for_service("/planner/make_plan", timeout=10.0)
        cls.make_plan = rospy.ServiceProxy("/planner/make_plan", MakePlan)

    @classmethod
    def collect(cls, into):
        def callback(msg):
            with cls.cond:
                into.append(msg)
                cls.cond.notify_all()
        return callback

    def next_status(self, count, timeout=10.0):
        with self.cond:
            self.assertTrue(self.cond.wait_for(lambda: len(self.statuses) > count, timeout), "no /planner/status")
            return self.statuses[count]

    def request(self, start_q, goal_q, goal_id):
        """The service's response; its status must also be the one /planner/status publishes."""
        count = len(self.statuses)
        served = self.make_plan(goal_id=goal_id, start=pose_stamped(START[0], START[1], start_q),
                                goal=pose_stamped(GOAL[0], GOAL[1], goal_q))
        published = self.next_status(count)
        self.assertEqual((published.goal_id, published.code), (goal_id, served.status.code))
        return served

    def assert_refused(self, status, code, *words):
        self.assertEqual(status.code, code, status.message)
        for w in words:
            self.assertIn(w, status.message)

    def test_1_goals_whose_quaternion_is_no_rotation_are_refused(self):
        for i, q in enumerate(((0.0, 0.0, 0.0, 0.0), yaw_quaternion(1.0, 0.5), yaw_quaternion(1.0, 1.2))):
            served = self.request(yaw_quaternion(0.0), q, "bad-goal-%d" % i)
            self.assert_refused(served.status, PlannerStatus.INVALID_REQUEST, "goal:", "quaternion", "norm")
            self.assertEqual(len(served.plan.poses), 0, "a plan for a goal with quaternion %s" % (q,))
        # Near 1 (norm 1.05): normalised, planned with its yaw.
        served = self.request(yaw_quaternion(0.0), yaw_quaternion(1.0, 1.05), "near-unit")
        self.assertEqual(served.status.code, PlannerStatus.OK, served.status.message)
        last = served.plan.poses[-1].pose.orientation
        self.assertAlmostEqual(yaw_of(last), 1.0, places=9)
        self.assertAlmostEqual(math.sqrt(last.x ** 2 + last.y ** 2 + last.z ** 2 + last.w ** 2), 1.0, places=12)

    def test_2_make_plan_start_and_goal_quaternions_are_checked(self):
        good = yaw_quaternion(0.0)
        for start_q, goal_q, words in (((0.0, 0.0, 0.0, 0.0), good, "start:"), (good, (0.0, 0.0, 0.0, 2.0), "goal:")):
            served = self.request(start_q, goal_q, "bad-" + words)
            self.assertEqual(len(served.plan.poses), 0)
            self.assert_refused(served.status, PlannerStatus.INVALID_REQUEST, words, "quaternion")
        served = self.request(yaw_quaternion(0.3, 0.95), good, "near-unit-start")
        self.assertGreaterEqual(len(served.plan.poses), 2)
        self.assertAlmostEqual(yaw_of(served.plan.poses[0].pose.orientation), 0.3, places=9)

    def test_3_malformed_maps_are_refused_and_the_last_good_one_kept(self):
        def short_data(m):
            m.data = m.data[:-1]

        def nan_resolution(m):
            m.info.resolution = float("nan")

        def infinite_origin(m):
            m.info.origin.position.x = float("inf")

        def zero_origin_quaternion(m):
            m.info.origin.orientation.w = 0.0

        def beyond_the_cap(m):  # 5000 x 5000 cells > max_map_cells 16,000,000 (checked before the data)
            m.info.width = m.info.height = 5000

        cases = ((short_data, "data values"), (nan_resolution, "resolution"), (infinite_origin, "origin"),
                 (zero_origin_quaternion, "origin: orientation quaternion"), (beyond_the_cap, "max_map_cells"))
        costmaps = len(self.costmaps)
        for spoil, words in cases:
            m = room_map()
            spoil(m)
            count = len(self.statuses)
            self.map_pub.publish(m)
            self.assert_refused(self.next_status(count), PlannerStatus.INVALID_MAP, words, "last good map")
        rospy.sleep(0.3)
        self.assertEqual(len(self.costmaps), costmaps, "a malformed map replaced /costmap")
        # Goals are still planned, on the last good map.
        served = self.request(yaw_quaternion(0.0), yaw_quaternion(0.0), "after-bad-maps")
        self.assertEqual(served.status.code, PlannerStatus.OK, served.status.message)
        self.assertEqual(PlannerStatus.INVALID_MAP, 8)


if __name__ == "__main__":
    rospy.init_node("test_planner_faults")
    rostest.rosrun("tb3_fsr", "test_planner_faults", PlannerFaultsTest)
