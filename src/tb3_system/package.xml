<?xml version="1.0"?>
<package format="3">
  <name>tb3_system</name>
  <version>0.1.0</version>
  <description>
    What needs both tb3_fsr and tb3_sim2d: the end-to-end tests (controllers, mapping, missions and the
    move_base action in the simulator), the map checker and the mapping benchmark.
  </description>
  <maintainer email="tb3_fsr@example.org">tb3_fsr developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>tb3_fsr</depend>
  <depend>tb3_sim2d</depend>

  <exec_depend>rospy</exec_depend>
  <exec_depend>rospack</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>  <!-- scripts/demo, in test_demo_short -->
  <test_depend>rosbag</test_depend>
  <test_depend>std_msgs</test_depend>
  <test_depend>actionlib</test_depend>
  <test_depend>actionlib_msgs</test_depend>
  <test_depend>move_base_msgs</test_depend>
  <test_depend>tf2_ros</test_depend>
  <test_depend>nav_msgs</test_depend>
  <test_depend>map_msgs</test_depend>
  <test_depend>geometry_msgs</test_depend>
  <test_depend>std_srvs</test_depend>
  <test_depend>tf2_msgs</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
