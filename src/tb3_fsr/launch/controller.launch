<launch>
  <!-- One controller node: controller:=posture_regulation or io_linearization. It listens on /plan (with
       navigator:=true on the navigator's /navigator/plan instead), reads tf map -> base_footprint and /odom,
       drives /cmd_vel (or cmd_vel:=...), publishes /controller/reference and /controller/status. Parameters in load
       order: burger.yaml, controller_common.yaml, the controller's own file, the profile's overlay (profile:=report:
       config/profiles/report/, the seed's configuration; default: none), and the real robot's tolerances
       (tolerance:=real_robot). -->
  <arg name="controller" default="io_linearization"/>
  <arg name="profile" default="default" doc="default | report"/>
  <arg name="tolerance" default="sim" doc="sim | real_robot"/>
  <arg name="output" default="screen"/>
  <arg name="required" default="false"/>
  <arg name="navigator" default="false" doc="true: plans come from the navigator (/navigator/plan, with goal ids)"/>
  <arg name="cmd_vel" default="cmd_vel" doc="the commands' topic (controller/cmd_vel behind the collision monitor)"/>

  <node pkg="tb3_fsr" type="$(arg controller)" name="$(arg controller)" output="$(arg output)"
        required="$(arg required)">
    <rosparam command="load" file="$(find tb3_fsr)/config/burger.yaml"/>
    <rosparam command="load" file="$(find tb3_fsr)/config/controller_common.yaml"/>
    <rosparam command="load" file="$(find tb3_fsr)/config/caps.yaml"/>
    <rosparam command="load" file="$(find tb3_fsr)/config/$(arg controller).yaml"/>
    <rosparam if="$(eval profile != 'default')" command="load"
              file="$(find tb3_fsr)/config/profiles/$(arg profile)/$(arg controller).yaml"/>
    <rosparam if="$(eval tolerance == 'real_robot')" command="load"
              file="$(find tb3_fsr)/config/controller_real_robot.yaml"/>
    <param name="navigator" value="$(arg navigator)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel)"/>
  </node>
</launch>
