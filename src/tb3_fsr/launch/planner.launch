<launch>
  <!-- The planner node with config/planner.yaml; override any parameter with the `args` of an include. -->
  <arg name="config" default="$(find tb3_fsr)/config/planner.yaml"/>
  <arg name="planner" default="birrt"/>
  <arg name="seed" default="1"/>
  <node pkg="tb3_fsr" type="planner" name="planner" output="screen">
    <rosparam file="$(arg config)" command="load"/>
    <rosparam file="$(find tb3_fsr)/config/caps.yaml" command="load"/>
    <param name="planner" value="$(arg planner)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>
