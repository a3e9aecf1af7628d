<launch>
  <!-- The mission, headless by default: simulator on the bookstore world, map server with the bookstore map,
       planner, navigator, one controller, the goal sent to the move_base action once the planner has the map,
       and a bag of the run.
       roslaunch launch/demo.launch controller:=iofl rviz:=true goal_x:=...
       profile:=report runs the seed's configuration (config/profiles/report) on the seed's mission, from
       (-6, 6, 0) to (0, 0, 0); on the seed's gmapping map with
         world:=$PWD/../shared/maps/bookstore_gmapping.yaml map_file:=$PWD/../shared/maps/bookstore_gmapping.yaml -->
  <arg name="controller" default="posture" doc="posture | iofl"/>
  <arg name="profile" default="default" doc="default | report (the seed's planner and controllers)"/>
  <arg name="controller_node" value="$(eval {'posture': 'posture_regulation', 'iofl': 'io_linearization'}[controller])"/>
  <arg name="rviz" default="false"/>
  <arg name="rviz_config" default="$(dirname)/../rviz/navigation.rviz"/>
  <arg name="bag" default="$(dirname)/../results/demo/mission.bag" doc="absolute path of the recorded bag"/>
  <arg name="world" default="$(find tb3_sim2d)/worlds/bookstore.yaml"/>
  <arg name="map_file" default="$(dirname)/../maps/bookstore.yaml"/>
  <arg name="rate" default="10.0"
       doc="real-time factor: simulated seconds per wall second (0: as fast as the CPU allows)"/>
  <arg name="lockstep" default="true"
       doc="every simulation step waits for the controller's answer (relayed by the collision monitor): runs repeat
            exactly at any rate (false: the controller runs free, with the machine's latency; rate 0 needs lockstep)"/>
  <!-- Across the store: from the top-left corner (by the tables) to the bottom-right one; the seed's mission in
       profile report. -->
  <arg name="report" value="$(eval profile == 'report')"/>
  <arg name="start_x" default="$(eval -6.0 if report else -6.5)"/>
  <arg name="start_y" default="$(eval 6.0 if report else 6.3)"/>
  <arg name="start_yaw" default="0.0"/>
  <arg name="goal_x" default="$(eval 0.0 if report else 6.3)"/>
  <arg name="goal_y" default="$(eval 0.0 if report else -6.3)"/>
  <arg name="goal_yaw" default="$(eval 0.0 if report else 1.5708)"/>
  <arg name="seed" default="1" doc="planner RNG seed and the simulator's noise seed"/>
  <arg name="noise" default="false" doc="the simulator's odometry and laser noise (config/noise.yaml)"/>
  <arg name="random_movers" default="false" doc="the world's movers start at seeded random points of their routes"/>
  <arg name="localizer" default="$(eval 'scan' if noise else 'none')"
       doc="map->odom from: scan (the localizer), initialpose (map_odom_publisher), none (the simulator: exact)"/>
  <!-- A bitmap world drawn from the map itself stops the rays at the occupied cells' faces: tell the localizer. -->
  <arg name="map_surface_depth" default="$(eval 0.0 if world == map_file else 0.5)"/>
  <!-- Where the robot is believed to start (the localizer's initial pose): the start unless a test says not. -->
  <arg name="initial_x" default="$(arg start_x)"/>
  <arg name="initial_y" default="$(arg start_y)"/>
  <arg name="initial_yaw" default="$(arg start_yaw)"/>
  <arg name="timeout" default="600" doc="simulated seconds from the goal to an outcome"/>
  <arg name="exit_when_done" default="true" doc="end the launch once the goal is reached or failed"/>
  <arg name="send_goal" default="true" doc="false: no mission_runner (a test, a script or RViz gives the goals)"/>
  <arg name="record" default="$(arg send_goal)"
       doc="bag of the run; without a sent mission (goals from RViz, no end) in four 1 GB splits at most"/>
  <arg name="record_limits" value="$(eval '' if arg('send_goal') else '--split --size=1024 --max-splits=4')"/>

  <param name="use_sim_time" value="true"/>

  <include file="$(dirname)/navigation.launch">
    <arg name="controller" value="$(arg controller)"/>
    <arg name="map_file" value="$(arg map_file)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="localizer" value="$(arg localizer)"/>
    <arg name="map_surface_depth" value="$(arg map_surface_depth)"/>
    <arg name="initial_x" value="$(arg initial_x)"/>
    <arg name="initial_y" value="$(arg initial_y)"/>
    <arg name="initial_yaw" value="$(arg initial_yaw)"/>
    <arg name="profile" value="$(arg profile)"/>
    <arg name="tolerance" value="sim"/>
  </include>

  <include file="$(find tb3_sim2d)/launch/sim2d.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="x" value="$(arg start_x)"/>
    <arg name="y" value="$(arg start_y)"/>
    <arg name="yaw" value="$(arg start_yaw)"/>
    <arg name="rate" value="$(arg rate)"/>
    <!-- The collision monitor (it answers for the controller once the controller's commands went out on
         /cmd_vel), and the recorder so the bag misses nothing however fast the simulation runs. -->
    <arg name="lockstep_nodes" value="$(eval (['/collision_monitor'] + (['/recorder'] if record else [])) if lockstep else [])"/>
    <arg name="noise" value="$(arg noise)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="random_movers" value="$(arg random_movers)"/>
    <arg name="publish_map_odom" value="$(eval localizer == 'none')"/>
    <arg name="teleport_on_initialpose" value="$(eval localizer != 'scan')"/>
  </include>

  <node if="$(arg send_goal)" pkg="tb3_fsr" type="mission_runner" name="mission_runner"
        required="$(arg exit_when_done)" output="screen">
    <param name="goal_x" value="$(arg goal_x)"/>
    <param name="goal_y" value="$(arg goal_y)"/>
    <param name="goal_yaw" value="$(arg goal_yaw)"/>
    <param name="timeout" value="$(arg timeout)"/>
    <param name="exit_when_done" value="$(arg exit_when_done)"/>
    <param if="$(arg record)" name="recorder" value="/recorder"/>
  </node>

  <!-- What ran, in the bag (latched /run_info): the profile, the mission and every planner and controller
       parameter in effect; analyze_bag copies it into metrics.json. -->
  <node if="$(arg record)" pkg="tb3_fsr" type="run_info" name="run_info">
    <param name="profile" value="$(arg profile)"/>
    <param name="controller" value="$(arg controller)"/>
    <param name="world" value="$(arg world)"/>
    <param name="map_file" value="$(arg map_file)"/>
    <rosparam param="start" subst_value="true">[$(arg start_x), $(arg start_y), $(arg start_yaw)]</rosparam>
    <rosparam param="goal" subst_value="true">[$(arg goal_x), $(arg goal_y), $(arg goal_yaw)]</rosparam>
    <rosparam param="nodes" subst_value="true">[/planner, /$(arg controller_node)]</rosparam>
  </node>

  <!-- tb3_fsr's recorder takes rosbag record's options and drops nothing (rosbag record's queues of 100 lose
       hundreds of steps while it stalls under a simulator in lockstep); it answers the simulator's lockstep. -->
  <node if="$(arg record)" pkg="tb3_fsr" type="bag_recorder" name="recorder"
        args="$(arg record_limits) -O $(arg bag) /odom /cmd_vel /plan /base_pose_ground_truth /scan /tf /tf_static
              /map /costmap /costmap_updates /planner/markers /planner/status /controller/reference
              /controller/status /collision /navigator/status /move_base/result /controller/cmd_vel /safety/status
              /sim/contact /sim/movers /sim/clearance /run_info
              /localization/pose /localization/status"/>

  <node if="$(arg rviz)" pkg="tb3_fsr" type="mission_markers" name="mission_markers"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
