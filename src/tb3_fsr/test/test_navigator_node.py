#!/usr/bin/env python3
"""The navigator node's contract without a simulator: this test plays the robot (tf map -> base_footprint),
the planner (it serves /planner/make_plan once the first cases ran without it) and the controller (it
publishes /controller/status). In order: no robot pose, then no planner (ABORTED with the reason); a goal
planned and handed to the controller with its id on /navigator/plan and the same route on /plan; controller
statuses of other goals ignored, GOAL_REACHED of this one SUCCEEDED; controller FAILED and a planner error
ABORTED with their messages; a newer goal preempting without a stop in between; cancel stopping with an empty
plan; each plan stamp newer than the last; make_plan calls failing in the transport tried again, three times
at most."""
import threading
import time
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
from actionlib.action_client import CommState, get_name_of_constant
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped, TransformStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Path

from tb3_fsr.msg import ControllerStatus, GoalPlan, NavigatorStatus, PlannerStatus
from tb3_fsr.orientation import set_yaw
from tb3_fsr.srv import MakePlan, MakePlanResponse

ROBOT = (1.0, 2.0, 0.5)  # x, y, yaw of base_footprint in map
TIMEOUT = 10.0           # wall s


def pose(x, y, yaw=0.0, frame="map"):
    p = PoseStamped()
    p.header.frame_id = frame
    p.pose.position.x, p.pose.position.y = x, y
    set_yaw(p.pose.orientation, yaw)
    return p


class NavigatorNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.lock = threading.Lock()
        cls.requests, cls.goal_plans, cls.plans, cls.statuses = [], [], [], []
        cls.planner_code = PlannerStatus.OK
        cls.failing_calls = 0  # make_plan calls that fail in the transport before it answers again
        rospy.Subscriber("/navigator/plan", GoalPlan, cls.keep(cls.goal_plans), queue_size=20)
        rospy.Subscriber("/plan", Path, cls.keep(cls.plans), queue_size=20)
        rospy.Subscriber("/navigator/status", NavigatorStatus, cls.keep(cls.statuses), queue_size=50)
        cls.controller = rospy.Publisher("/controller/status", ControllerStatus, queue_size=10)
        cls.client = actionlib.ActionClient("move_base", MoveBaseAction)
        assert cls.client.wait_for_server(rospy.Duration(30.0)), "no move_base action server"
        cls.tf = tf2_ros.StaticTransformBroadcaster()

    @classmethod
    def keep(cls, into):
        def cb(msg):
            with cls.lock:
                into.append(msg)
        return cb

    @classmethod
    def make_plan(cls, req):
        with cls.lock:
            cls.requests.append(req)
            if cls.failing_calls > 0:
                cls.failing_calls -= 1
                raise rospy.ServiceException("the planner fails this call")
        res = MakePlanResponse()
        res.status.goal_id, res.status.code = req.goal_id, cls.planner_code
        if cls.planner_code != PlannerStatus.OK:
            res.status.message = "no path between the free regions of start and goal"
            return res
        res.status.message = "ok"
        res.plan.header.frame_id = "map"
        middle = pose(req.goal.pose.position.x, req.start.pose.position.y)
        res.plan.poses = [req.start, middle, req.goal]
        return res

    def send(self, target):
        return self.client.send_goal(MoveBaseGoal(target_pose=target))

    @staticmethod
    def goal_id(handle):
        return handle.comm_state_machine.action_goal.goal_id.id

    def wait_done(self, handle):
        deadline = time.monotonic() + TIMEOUT
        while handle.get_comm_state() != CommState.DONE:
            self.assertLess(time.monotonic(), deadline, "no result")
            time.sleep(0.01)
        return get_name_of_constant(GoalStatus, handle.get_goal_status()), handle.get_goal_status_text()

    def wait_for(self, predicate, what):
        deadline = time.monotonic() + TIMEOUT
        while True:
            with self.lock:
                if predicate():
                    return
            self.assertLess(time.monotonic(), deadline, what)
            time.sleep(0.01)

    def driving(self, target):
        """Sends a goal and waits until its plan is with the controller: (handle, GoalPlan)."""
        handle = self.send(target)
        gid = self.goal_id(handle)
        self.wait_for(lambda: any(p.goal_id == gid and p.path.poses for p in self.goal_plans), "no plan")
        with self.lock:
            return handle, [p for p in self.goal_plans if p.goal_id == gid][-1]

    def report(self, goal_id, state, message):
        s = ControllerStatus(goal_id=goal_id, state=state, message=message, controller="posture")
        s.header.stamp = rospy.Time.now()
        self.controller.publish(s)

    def test_1_no_robot_pose_then_no_planner(self):
        state, text = self.wait_done(self.send(pose(3.0, 2.0)))
        self.assertEqual(state, "ABORTED")
        self.assertTrue(text.startswith("INVALID_REQUEST: no start: no transform map -> base_footprint"), text)
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id, t.child_frame_id = "map", "base_footprint"
        t.transform.translation.x, t.transform.translation.y = ROBOT[:2]
        set_yaw(t.transform.rotation, ROBOT[2])
        self.tf.sendTransform(t)
        time.sleep(0.5)  # the navigator's tf listener receives it
        state, text = self.wait_done(self.send(pose(3.0, 2.0)))
        self.assertEqual((state, text), ("ABORTED", "planner unavailable: no service /planner/make_plan"))
        type(self).service = rospy.Service("/planner/make_plan", MakePlan, self.make_plan)

    def test_2_planned_driven_reached(self):
        handle, plan = self.driving(pose(3.0, 4.0, 1.0))
        gid = self.goal_id(handle)
        with self.lock:
            req = self.requests[-1]
            same = [p for p in self.plans if p.header.stamp == plan.path.header.stamp]
        self.assertEqual(req.goal_id, gid)
        self.assertEqual(req.goal.header.frame_id, "map")
        self.assertAlmostEqual(req.start.pose.position.x, ROBOT[0], places=9)
        self.assertAlmostEqual(req.start.pose.position.y, ROBOT[1], places=9)
        self.assertEqual(plan.path.header.frame_id, "map")
        self.assertEqual([(p.pose.position.x, p.pose.position.y) for p in plan.path.poses],
                         [(1.0, 2.0), (3.0, 2.0), (3.0, 4.0)])
        self.assertEqual(len(same), 1, "/plan carries the same route with the same stamp")
        self.assertEqual(len(same[0].poses), 3)
        self.wait_for(lambda: any(s.goal_id == gid and s.state == NavigatorStatus.DRIVING for s in self.statuses),
                      "no DRIVING status")
        with self.lock:
            status = [s for s in self.statuses if s.goal_id == gid and s.state == NavigatorStatus.DRIVING][-1]
        self.assertEqual(status.plan_stamp, plan.path.header.stamp)
        self.assertAlmostEqual(status.distance_remaining, 4.0, places=6)  # from the start along the route
        # Another goal's outcome is not this goal's.
        self.report("someone-else", ControllerStatus.GOAL_REACHED, "not yours")
        self.report("", ControllerStatus.FAILED, "a bare /plan")
        time.sleep(0.5)
        self.assertEqual(handle.get_comm_state(), CommState.ACTIVE)
        self.report(gid, ControllerStatus.GOAL_REACHED, "goal reached: position error 0.0040 m")
        self.assertEqual(self.wait_done(handle), ("SUCCEEDED", "goal reached: position error 0.0040 m"))

    def test_3_controller_failure_and_planner_error(self):
        handle, _ = self.driving(pose(0.0, 0.0))
        with self.lock:
            plans_before = len(self.goal_plans)
        self.report(self.goal_id(handle), ControllerStatus.FAILED, "no progress for 10.0 s at (1.00, 2.00)")
        self.assertEqual(self.wait_done(handle),
                         ("ABORTED", "controller FAILED: no progress for 10.0 s at (1.00, 2.00)"))
        time.sleep(0.3)
        with self.lock:
            self.assertEqual(len(self.goal_plans), plans_before, "a stopped controller needs no stop")
        type(self).planner_code = PlannerStatus.NO_PATH
        try:
            state, text = self.wait_done(self.send(pose(5.0, 5.0)))
        finally:
            type(self).planner_code = PlannerStatus.OK
        self.assertEqual((state, text), ("ABORTED", "NO_PATH: no path between the free regions of start and goal"))

    def test_4_preempt_then_cancel(self):
        first, first_plan = self.driving(pose(4.0, 4.0))
        second, second_plan = self.driving(pose(-1.0, 3.0))
        self.assertEqual(self.wait_done(first), ("PREEMPTED", "preempted by goal " + self.goal_id(second)))
        self.assertGreater(second_plan.path.header.stamp, first_plan.path.header.stamp)
        with self.lock:
            between = [p for p in self.goal_plans
                       if first_plan.path.header.stamp < p.path.header.stamp < second_plan.path.header.stamp]
        self.assertEqual(between, [], "no stop between a goal and the goal that preempts it")
        second.cancel()
        self.assertEqual(self.wait_done(second), ("PREEMPTED", "canceled"))
        gid = self.goal_id(second)
        self.wait_for(lambda: any(p.goal_id == gid and not p.path.poses for p in self.goal_plans), "no stop")
        with self.lock:
            stop = [p for p in self.goal_plans if p.goal_id == gid and not p.path.poses][-1]
            empty = [p for p in self.plans if not p.poses]
        self.assertGreater(stop.path.header.stamp, second_plan.path.header.stamp)
        self.assertTrue(empty and empty[-1].header.stamp == stop.path.header.stamp, "/plan has the stop too")
        with self.lock:
            last = self.statuses[-1]
        self.assertEqual((last.goal_id, last.state, last.message), (gid, NavigatorStatus.PREEMPTED, "canceled"))

    def test_5_failed_planner_calls_are_tried_again(self):
        type(self).failing_calls = 2
        handle, plan = self.driving(pose(2.0, 3.0))
        self.assertEqual(len(plan.path.poses), 3)
        self.report(self.goal_id(handle), ControllerStatus.GOAL_REACHED, "goal reached")
        self.assertEqual(self.wait_done(handle), ("SUCCEEDED", "goal reached"))
        type(self).failing_calls = 3
        try:
            state, text = self.wait_done(self.send(pose(2.0, 1.0)))
        finally:
            type(self).failing_calls = 0
        self.assertEqual((state, text), ("ABORTED", "planner unavailable: /planner/make_plan failed (3 calls)"))


if __name__ == "__main__":
    rospy.init_node("test_navigator_node")
    rostest.rosrun("tb3_fsr", "test_navigator_node", NavigatorNodeTest)
