<?xml version="1.0"?>
<package format="3">
  <name>tb3_sim2d</name>
  <version>0.1.0</version>
  <description>
    A kinematic, stage-style 2-D simulator of the TurtleBot3 Burger: worlds of primitives or map_server
    bitmaps, exact unicycle motion under the Burger's limits with contact, the LDS-01 laser, odometry with
    optional noise, simulated time with a real-time factor, and the robot's standard topics and frames.
  </description>
  <maintainer email="tb3_fsr@example.org">tb3_fsr developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>tb3_fsr</depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>

  <exec_depend>rosmaster</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
