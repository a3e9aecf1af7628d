<launch>
  <!-- The unattended route driver; required by default, so the run ends when the route does. -->
  <arg name="route"/>
  <arg name="pose_topic" default=""/>           <!-- empty: tf map -> base_footprint -->
  <arg name="required" default="true"/>
  <node pkg="tb3_fsr" type="route_driver" name="route_driver" output="screen" required="$(arg required)">
    <rosparam command="load" file="$(find tb3_fsr)/config/route_driver.yaml"/>
    <rosparam command="load" file="$(find tb3_fsr)/config/burger.yaml"/>
    <param name="route" value="$(arg route)"/>
    <param name="pose_topic" value="$(arg pose_topic)"/>
  </node>
</launch>
