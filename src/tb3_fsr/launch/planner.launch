<launch>
  <!-- The planner node with config/planner.yaml and the profile's overlay (profile:=report:
       config/profiles/report/planner.yaml, the seed's planner; default: none); override any parameter with the
       `args` of an include. -->
  <arg name="config" default="$(find tb3_fsr)/config/planner.yaml"/>
  <arg name="profile" default="default" doc="default | report"/>
  <arg name="planner" default="birrt"/>
  <arg name="seed" default="1"/>
  <node pkg="tb3_fsr" type="planner" name="planner" output="screen">
    <rosparam file="$(arg config)" command="load"/>
    <rosparam file="$(find tb3_fsr)/config/caps.yaml" command="load"/>
    <rosparam if="$(eval profile != 'default')" command="load"
              file="$(find tb3_fsr)/config/profiles/$(arg profile)/planner.yaml"/>
    <param name="planner" value="$(arg planner)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>
