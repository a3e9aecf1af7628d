<launch>
  <!-- The collision monitor between the controllers and the robot: controller/cmd_vel in, /cmd_vel out
       (config/collision_monitor.yaml, the footprint and deceleration limit from burger.yaml). With a simulator
       in lockstep it answers for `upstream`, the controller whose commands it passes on. -->
  <arg name="upstream" default=""/>
  <node pkg="tb3_fsr" type="collision_monitor" name="collision_monitor" output="log">
    <param name="lockstep_upstream" value="$(arg upstream)"/>
    <rosparam command="load" file="$(find tb3_fsr)/config/burger.yaml"/>
    <rosparam command="load" file="$(find tb3_fsr)/config/collision_monitor.yaml"/>
  </node>
</launch>
