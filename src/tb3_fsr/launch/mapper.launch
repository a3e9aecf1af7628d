<launch>
  <!-- The mapper node with config/mapper.yaml. Included by launch/mapping.launch and the mapping test. -->
  <arg name="output" default=""/>               <!-- map path without extension; empty: no saving -->
  <arg name="scan_matching" default="false"/>   <!-- true: correct odometry and publish map -> odom -->
  <arg name="initial_pose_topic" default=""/>   <!-- with scan matching: the start pose's source -->
  <arg name="save_on_shutdown" default="true"/>
  <arg name="resolution" default=""/>           <!-- m per cell; empty: config/mapper.yaml's -->
  <node pkg="tb3_fsr" type="mapper" name="mapper" output="screen">
    <rosparam command="load" file="$(find tb3_fsr)/config/mapper.yaml"/>
    <rosparam command="load" file="$(find tb3_fsr)/config/caps.yaml"/>
    <param name="output" value="$(arg output)"/>
    <param name="scan_matching" value="$(arg scan_matching)"/>
    <param name="initial_pose_topic" value="$(arg initial_pose_topic)"/>
    <param name="save_on_shutdown" value="$(arg save_on_shutdown)"/>
    <param if="$(eval resolution != '')" name="resolution" type="double" value="$(arg resolution)"/>
  </node>
</launch>
