<launch>
  <!-- One controller node: controller:=posture_regulation or io_linearization. It listens on /plan (with
       navigator:=true on the navigator's /navigator/plan instead), reads tf map -> base_footprint and /odom,
       drives /cmd_vel, publishes /controller/reference and /controller/status. profile:=real_robot loads the
       real robot's tolerances. -->
  <arg name="controller" default="io_linearization"/>
  <arg name="profile" default="sim"/>
  <arg name="output" default="screen"/>
  <arg name="required" default="false"/>
  <arg name="navigator" default="false" doc="true: plans come from the navigator (/navigator/plan, with goal ids)"/>

  <node pkg="tb3_fsr" type="$(arg controller)" name="$(arg controller)" output="$(arg output)"
        required="$(arg required)">
    <rosparam command="load" file="$(find tb3_fsr)/config/burger.yaml"/>
    <rosparam command="load" file="$(find tb3_fsr)/config/controller_common.yaml"/>
    <rosparam command="load" file="$(find tb3_fsr)/config/caps.yaml"/>
    <rosparam command="load" file="$(find tb3_fsr)/config/$(arg controller).yaml"/>
    <rosparam if="$(eval profile == 'real_robot')" command="load"
              file="$(find tb3_fsr)/config/controller_real_robot.yaml"/>
    <param name="navigator" value="$(arg navigator)"/>
  </node>
</launch>
