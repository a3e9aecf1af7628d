#!/usr/bin/env python3
"""rostest node: the planner refuses bad input with a reason and keeps working.

- goals and make_plan poses whose quaternion is no rotation (all zero, norm outside [0.9, 1.1]):
  INVALID_REQUEST naming the quaternion, no /plan; a near-unit one (norm 1.05) is normalised;
- malformed /map messages (data size, NaN resolution, infinite origin, zero origin quaternion, more cells
  than max_map_cells): INVALID_MAP with the reason, /costmap unchanged, and later goals are planned on the
  last good map."""
import math
import threading
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseStamped, TransformStamped
from nav_msgs.msg import OccupancyGrid, Path
from nav_msgs.srv import GetPlan

from tb3_fsr.msg import PlannerStatus
from tb3_fsr.orientation import yaw_of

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
        cls.statuses, cls.plans, cls.costmaps = [], [], []
        rospy.Subscriber("/planner/status", PlannerStatus, cls.collect(cls.statuses))
        rospy.Subscriber("/plan", Path, cls.collect(cls.plans))
        rospy.Subscriber("/costmap", OccupancyGrid, cls.collect(cls.costmaps))
        cls.map_pub = rospy.Publisher("/map", OccupancyGrid, queue_size=1, latch=True)
        cls.goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1)
        cls.tf = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id, t.child_frame_id = "map", "base_footprint"
        t.transform.translation.x, t.transform.translation.y = START
        t.transform.rotation.w = 1.0
        cls.tf.sendTransform(t)
        cls.map_pub.publish(room_map())
        with cls.cond:
            cls.cond.wait_for(lambda: cls.costmaps, 20.0)
        while cls.goal_pub.get_num_connections() == 0 and not rospy.is_shutdown():
            rospy.sleep(0.05)
        rospy.wait_for_service("/planner/make_plan", timeout=10.0)
        cls.make_plan = rospy.ServiceProxy("/planner/make_plan", GetPlan)
        rospy.sleep(0.3)  # the planner's tf listener has the robot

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

    def send_goal(self, q, goal=GOAL):
        count = len(self.statuses)
        self.goal_pub.publish(pose_stamped(goal[0], goal[1], q))
        return self.next_status(count)

    def assert_refused(self, status, code, *words):
        self.assertEqual(status.code, code, status.message)
        for w in words:
            self.assertIn(w, status.message)

    def test_1_goals_whose_quaternion_is_no_rotation_are_refused(self):
        for q in ((0.0, 0.0, 0.0, 0.0), yaw_quaternion(1.0, 0.5), yaw_quaternion(1.0, 1.2)):
            plans = len(self.plans)
            self.assert_refused(self.send_goal(q), PlannerStatus.INVALID_REQUEST, "goal:", "quaternion", "norm")
            rospy.sleep(0.2)
            self.assertEqual(len(self.plans), plans, "a plan for a goal with quaternion %s" % (q,))
        # Near 1 (norm 1.05): normalised, planned with its yaw.
        status = self.send_goal(yaw_quaternion(1.0, 1.05))
        self.assertEqual(status.code, PlannerStatus.OK, status.message)
        with self.cond:
            self.assertTrue(self.cond.wait_for(lambda: self.plans, 5.0))
            last = self.plans[-1].poses[-1].pose.orientation
        self.assertAlmostEqual(yaw_of(last), 1.0, places=9)
        self.assertAlmostEqual(math.sqrt(last.x ** 2 + last.y ** 2 + last.z ** 2 + last.w ** 2), 1.0, places=12)

    def test_2_make_plan_start_and_goal_quaternions_are_checked(self):
        good = yaw_quaternion(0.0)
        for start_q, goal_q, words in (((0.0, 0.0, 0.0, 0.0), good, "start:"), (good, (0.0, 0.0, 0.0, 2.0), "goal:")):
            count = len(self.statuses)
            served = self.make_plan(start=pose_stamped(START[0], START[1], start_q),
                                    goal=pose_stamped(GOAL[0], GOAL[1], goal_q), tolerance=0.0)
            self.assertEqual(len(served.plan.poses), 0)
            self.assert_refused(self.next_status(count), PlannerStatus.INVALID_REQUEST, words, "quaternion")
        served = self.make_plan(start=pose_stamped(START[0], START[1], yaw_quaternion(0.3, 0.95)),
                                goal=pose_stamped(GOAL[0], GOAL[1], good), tolerance=0.0)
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
        status = self.send_goal(yaw_quaternion(0.0))
        self.assertEqual(status.code, PlannerStatus.OK, status.message)
        self.assertEqual(PlannerStatus.INVALID_MAP, 8)


if __name__ == "__main__":
    rospy.init_node("test_planner_faults")
    rostest.rosrun("tb3_fsr", "test_planner_faults", PlannerFaultsTest)
