<?xml version="1.0"?>
<package format="3">
  <name>tb3_fsr</name>
  <version>0.1.0</version>
  <description>
    Motion planning and control of a TurtleBot3 Burger: map server, costmap, Bidirectional RRT searched by
    A*, posture regulation and input/output feedback linearization controllers, a navigator that serves the
    move_base action, map building and bag analysis tools.
  </description>
  <maintainer email="tb3_fsr@example.org">tb3_fsr developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>map_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>move_base_msgs</depend>
  <depend>tf2_msgs</depend>
  <depend>rosbag</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <build_depend>pybind11-dev</build_depend>  <!-- tb3_fsr.core, the core for Python (cmake/python.cmake) -->
  <depend>libopencv-dev</depend>
  <depend>ompl</depend>

  <exec_depend>rospy</exec_depend>
  <depend>rosbag_storage</depend>
  <depend>topic_tools</depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>rosbash</test_depend>  <!-- rosrun, in test_map_server_cli -->
</package>
