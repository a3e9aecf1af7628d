<launch>
  <!-- The sim2d node with its parameters: config/sim.yaml, the Burger's limits from tb3_fsr, optional
       noise. Included by the top-level launch/sim.launch and by the tests. -->
  <arg name="world" default="$(find tb3_sim2d)/worlds/bookstore.yaml"/>
  <!-- Start pose: empty uses the world's `start:` hint (or the origin). -->
  <arg name="x" default=""/>
  <arg name="y" default=""/>
  <arg name="yaw" default=""/>
  <arg name="rate" default="1.0"/>             <!-- real-time factor (simulated time only); 0: as fast as possible -->
  <!-- The nodes every step waits for (/sim/lockstep_ack), a YAML list, e.g. [/io_linearization]; with rate 0
       the simulation runs as fast as they answer. -->
  <arg name="lockstep_nodes" default="[]"/>
  <arg name="noise" default="false"/>          <!-- laser and odometry noise from config/noise.yaml -->
  <arg name="seed" default="1"/>               <!-- laser and odometry noise, movers' random phases -->
  <arg name="random_movers" default="false"/>  <!-- each mover starts at a seeded random point of its route -->
  <arg name="publish_map_odom" default="true"/>
  <arg name="teleport_on_initialpose" default="true"/>  <!-- false while a localizer owns /initialpose -->
  <arg name="required" default="true"/>

  <node pkg="tb3_sim2d" type="sim2d" name="sim2d" output="screen" required="$(arg required)">
    <rosparam command="load" file="$(find tb3_sim2d)/config/sim.yaml"/>
    <rosparam command="load" file="$(find tb3_fsr)/config/burger.yaml"/>
    <rosparam command="load" file="$(find tb3_fsr)/config/caps.yaml"/>
    <rosparam if="$(arg noise)" command="load" file="$(find tb3_sim2d)/config/noise.yaml"/>
    <param name="world" value="$(arg world)"/>
    <param name="real_time_factor" value="$(arg rate)"/>
    <rosparam param="lockstep_nodes" subst_value="true">$(arg lockstep_nodes)</rosparam>
    <param name="publish_map_odom" value="$(arg publish_map_odom)"/>
    <param name="teleport_on_initialpose" value="$(arg teleport_on_initialpose)"/>
    <param name="laser/seed" value="$(arg seed)"/>
    <param name="odom_noise/seed" value="$(arg seed)"/>
    <param name="movers/seed" value="$(arg seed)"/>
    <param name="movers/random_phase" value="$(arg random_movers)"/>
    <param if="$(eval arg('x') != '')" name="start_x" value="$(arg x)"/>
    <param if="$(eval arg('y') != '')" name="start_y" value="$(arg y)"/>
    <param if="$(eval arg('yaw') != '')" name="start_yaw" value="$(arg yaw)"/>
  </node>
</launch>
