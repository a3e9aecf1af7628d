<launch>
  <!-- Map server, planner and one controller: everything but the robot. On a real TurtleBot3 run its own
       bringup (it publishes /scan, /odom, odom->base_footprint and listens on /cmd_vel), then
       roslaunch launch/navigation.launch map_file:=/abs/map.yaml rviz:=true
       and give the start with RViz's "2D Pose Estimate" (map->odom comes from map_odom_publisher). -->
  <arg name="controller" default="posture" doc="posture | iofl"/>
  <arg name="map_file" default="$(dirname)/../maps/bookstore.yaml"/>
  <arg name="seed" default="1" doc="planner RNG seed"/>
  <arg name="localizer" default="true" doc="publish map->odom from /initialpose (false when a simulator does)"/>
  <arg name="initial_x" default="0.0"/>
  <arg name="initial_y" default="0.0"/>
  <arg name="initial_yaw" default="0.0"/>
  <arg name="rviz" default="false"/>
  <arg name="rviz_config" default="$(dirname)/../rviz/navigation.rviz"/>

  <node pkg="tb3_fsr" type="map_server" name="map_server" args="$(arg map_file)" required="true"/>

  <node pkg="tb3_fsr" type="planner" name="planner" output="log">
    <rosparam command="load" file="$(find tb3_fsr)/config/planner.yaml"/>
    <param name="seed" value="$(arg seed)"/>
  </node>

  <!-- An unknown controller name stops the launch with a KeyError naming it. -->
  <node pkg="tb3_fsr" name="controller"
        type="$(eval {'posture': 'posture_regulation', 'iofl': 'io_linearization'}[controller])">
    <rosparam command="load" file="$(find tb3_fsr)/config/controllers.yaml"/>
  </node>

  <node if="$(arg localizer)" pkg="tb3_fsr" type="map_odom_publisher" name="map_odom_publisher">
    <param name="initial_x" value="$(arg initial_x)"/>
    <param name="initial_y" value="$(arg initial_y)"/>
    <param name="initial_yaw" value="$(arg initial_yaw)"/>
  </node>

  <node if="$(arg rviz)" pkg="tb3_fsr" type="mission_markers" name="mission_markers"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
