<launch>
  <!-- Map server, planner (with its obstacle layer from /scan), navigator, one controller and the collision
       monitor between the controller and /cmd_vel: everything but the robot. On a real TurtleBot3 start its own
       bringup (it publishes /scan, /odom, odom->base_footprint and listens on /cmd_vel), then
         roslaunch launch/navigation.launch map_file:=/abs/path/map.yaml controller:=iofl rviz:=true
       give the start with RViz's "2D Pose Estimate" and the goal with "2D Nav Goal" (/move_base_simple/goal), or
       send goals to the move_base action (actionlib). map->odom has exactly one publisher, chosen by
       `localizer`: scan (the localizer matches /scan against the map, seeded by initial_* and every
       /initialpose), initialpose (map_odom_publisher: /initialpose plus odometry, no correction), none (another
       node owns it, e.g. the simulator). demo.launch includes this file with the simulator in place of the
       robot. -->
  <arg name="controller" default="posture" doc="posture | iofl"/>
  <arg name="map_file" default="$(dirname)/../maps/bookstore.yaml"/>
  <arg name="seed" default="1" doc="planner RNG seed"/>
  <arg name="profile" default="default" doc="default | report (the seed's configuration, config/profiles/report)"/>
  <arg name="tolerance" default="real_robot" doc="controller goal tolerances: real_robot | sim"/>
  <arg name="localizer" default="scan" doc="who publishes map->odom: scan | initialpose | none"/>
  <!-- An unknown localizer stops the launch with a KeyError naming it. -->
  <arg name="localizer_node" value="$(eval {'scan': 'localizer', 'initialpose': 'map_odom_publisher', 'none': ''}[localizer])"/>
  <arg name="map_surface_depth" default="0.5"
       doc="where surfaces lie in the map's occupied cells, in cells: 0.5 for maps built from scans (a real robot's), 0 for a map that is the simulated world itself"/>
  <arg name="initial_x" default="0.0" doc="the robot's pose in the map before the first /initialpose"/>
  <arg name="initial_y" default="0.0"/>
  <arg name="initial_yaw" default="0.0"/>
  <arg name="rviz" default="false"/>
  <arg name="rviz_config" default="$(dirname)/../rviz/navigation.rviz"/>

  <node pkg="tb3_fsr" type="map_server" name="map_server" args="$(arg map_file)" required="true">
    <rosparam command="load" file="$(find tb3_fsr)/config/caps.yaml"/>
  </node>

  <include file="$(find tb3_fsr)/launch/planner.launch">
    <arg name="profile" value="$(arg profile)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>

  <!-- The move_base action: owns each goal, plans it with the planner, hands the plan to the controller. -->
  <include file="$(find tb3_fsr)/launch/navigator.launch"/>

  <!-- An unknown controller name stops the launch with a KeyError naming it. Its commands go through the
       collision monitor, which drives /cmd_vel. -->
  <include file="$(find tb3_fsr)/launch/controller.launch">
    <arg name="controller" value="$(eval {'posture': 'posture_regulation', 'iofl': 'io_linearization'}[controller])"/>
    <arg name="profile" value="$(arg profile)"/>
    <arg name="tolerance" value="$(arg tolerance)"/>
    <arg name="output" value="log"/>
    <arg name="navigator" value="true"/>
    <arg name="cmd_vel" value="controller/cmd_vel"/>
  </include>
  <include file="$(find tb3_fsr)/launch/collision_monitor.launch">
    <arg name="upstream" value="$(eval '/' + {'posture': 'posture_regulation', 'iofl': 'io_linearization'}[controller])"/>
  </include>

  <node if="$(eval localizer_node == 'localizer')" pkg="tb3_fsr" type="localizer" name="localizer" required="true">
    <rosparam command="load" file="$(find tb3_fsr)/config/localizer.yaml"/>
    <rosparam command="load" file="$(find tb3_fsr)/config/caps.yaml"/>
    <rosparam param="initial_pose" subst_value="true">[$(arg initial_x), $(arg initial_y), $(arg initial_yaw)]</rosparam>
    <param name="field/surface_depth" value="$(arg map_surface_depth)"/>
  </node>

  <node if="$(eval localizer_node == 'map_odom_publisher')" pkg="tb3_fsr" type="map_odom_publisher"
        name="map_odom_publisher">
    <param name="initial_x" value="$(arg initial_x)"/>
    <param name="initial_y" value="$(arg initial_y)"/>
    <param name="initial_yaw" value="$(arg initial_yaw)"/>
  </node>

  <node if="$(arg rviz)" pkg="tb3_fsr" type="mission_markers" name="mission_markers"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
