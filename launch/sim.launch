<launch>
  <!-- The simulated TurtleBot3 Burger alone: /scan, /odom, tf, /base_pose_ground_truth, /collision,
       /clock. Examples:
         roslaunch launch/sim.launch
         roslaunch launch/sim.launch world:=$(rospack find tb3_sim2d)/worlds/narrow_corridor.yaml rate:=10
         roslaunch launch/sim.launch world:=../shared/maps/bookstore_gmapping.yaml x:=0 y:=0 yaw:=0
       `world` is a world YAML of primitives or a map_server YAML (a bitmap world). -->
  <arg name="world" default="$(find tb3_sim2d)/worlds/bookstore.yaml"/>
  <arg name="x" default=""/>        <!-- start pose; empty: the world's `start:` hint -->
  <arg name="y" default=""/>
  <arg name="yaw" default=""/>
  <arg name="rate" default="1.0"/>  <!-- real-time factor, with use_sim_time: 10 runs ten times faster -->
  <arg name="noise" default="false"/>
  <arg name="seed" default="1"/>
  <arg name="use_sim_time" default="true"/>
  <arg name="publish_map_odom" default="true"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <include file="$(find tb3_sim2d)/launch/sim2d.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="x" value="$(arg x)"/>
    <arg name="y" value="$(arg y)"/>
    <arg name="yaw" value="$(arg yaw)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="noise" value="$(arg noise)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="publish_map_odom" value="$(arg publish_map_odom)"/>
  </include>
</launch>
