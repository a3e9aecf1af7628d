#!/usr/bin/env python3
"""Three goals in a row through the move_base action, printing each result; near the demo's start, so run it
against `roslaunch launch/demo.launch send_goal:=false` (or any launch with the navigator)."""
import math

import actionlib
import rospy
from actionlib.action_client import get_name_of_constant
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

rospy.init_node("send_goals")
client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
client.wait_for_server()
for x, y, yaw in [(-5.0, 6.3, 0.0), (-5.0, 5.6, math.pi), (-6.5, 6.3, 0.0)]:  # map frame: m, m, rad
    goal = MoveBaseGoal()
    goal.target_pose.header.frame_id = "map"
    goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = x, y
    goal.target_pose.pose.orientation.z, goal.target_pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    client.send_goal_and_wait(goal)
    print("goal (%.2f, %.2f, %.2f): %s: %s" % (x, y, yaw, get_name_of_constant(GoalStatus, client.get_state()),
                                               client.get_goal_status_text()), flush=True)
