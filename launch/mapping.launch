<launch>
  <!-- Builds a map unattended: the simulator, the mapper and the route driver, headless. The run ends
       when the route does; the map is saved to `output` (.pgm and .yaml). Examples:
         roslaunch launch/mapping.launch                                 (bookstore -> results/maps/)
         roslaunch launch/mapping.launch noise:=true correct:=true rviz:=true
         roslaunch launch/mapping.launch world:=empty_room output:=/tmp/room
         roslaunch launch/mapping.launch resolution:=0.025              (as `./run maps` builds maps/)
       `world` names src/tb3_sim2d/worlds/<world>.yaml and src/tb3_fsr/config/routes/<world>.yaml. -->
  <arg name="world" default="bookstore"/>
  <arg name="world_file" default="$(find tb3_sim2d)/worlds/$(arg world).yaml"/>
  <arg name="route" default="$(find tb3_fsr)/config/routes/$(arg world).yaml"/>
  <arg name="output" default="$(dirname)/../results/maps/$(arg world)"/>
  <arg name="rate" default="10.0"/>            <!-- real-time factor of the simulation -->
  <arg name="noise" default="false"/>          <!-- laser and odometry noise (tb3_sim2d/config/noise.yaml) -->
  <arg name="seed" default="1"/>
  <arg name="correct" default="$(arg noise)"/> <!-- scan matching corrects odometry, publishes map -> odom -->
  <arg name="drive_on_truth" default="false"/> <!-- the driver follows the ground truth: same path every run -->
  <arg name="resolution" default=""/>          <!-- m per cell; empty: tb3_fsr/config/mapper.yaml's (5 cm) -->
  <arg name="rviz" default="false"/>

  <param name="/use_sim_time" value="true"/>
  <include file="$(find tb3_sim2d)/launch/sim2d.launch">
    <arg name="world" value="$(arg world_file)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="noise" value="$(arg noise)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="publish_map_odom" value="$(eval not arg('correct'))"/>
  </include>
  <include file="$(find tb3_fsr)/launch/mapper.launch">
    <arg name="output" value="$(arg output)"/>
    <arg name="resolution" value="$(arg resolution)"/>
    <arg name="scan_matching" value="$(arg correct)"/>
    <!-- The simulator's ground truth at the start anchors the map in the world's frame. -->
    <arg name="initial_pose_topic" value="/base_pose_ground_truth"/>
  </include>
  <include file="$(find tb3_fsr)/launch/route_driver.launch">
    <arg name="route" value="$(arg route)"/>
    <arg name="pose_topic" value="$(eval '/base_pose_ground_truth' if arg('drive_on_truth') else '')"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../rviz/mapping.rviz"/>
</launch>
