cmake_minimum_required(VERSION 3.16)
project(tb3_system)

# Everything that needs both tb3_fsr and tb3_sim2d: end-to-end rostests, the map checker, the mapping
# benchmark and the Python glue that runs the simulator's tools (tb3_system.world_raster).
find_package(catkin REQUIRED COMPONENTS tb3_fsr tb3_sim2d)
catkin_python_setup()
catkin_package(CATKIN_DEPENDS tb3_fsr tb3_sim2d)

catkin_install_python(PROGRAMS scripts/check_map DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# scripts/bench_mapping is not installed: `./run bench` runs the bench_* scripts from the source tree (an
# installed copy in devel/lib would run twice).

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Simulator + controller on a fixed path.
  add_rostest(test/controller_sim.test ARGS controller:=posture_regulation)
  add_rostest(test/controller_sim.test ARGS controller:=io_linearization)
  # Faults: a plan through a wall ends in FAILED "no progress" (issue 11 item 6).
  add_rostest(test/no_progress.test ARGS controller:=posture_regulation)
  add_rostest(test/no_progress.test ARGS controller:=io_linearization)
  # The planner's obstacle layer marks a box the map does not have and clears it on request.
  add_rostest(test/obstacle_layer.test)
  # The collision monitor stops a full-speed command short of a laser return.
  add_rostest(test/collision_monitor.test)
  # Mapping runs in a small world, exact and noisy odometry.
  add_rostest(test/mapping_small_world.test)
  add_rostest(test/mapping_small_world_noisy.test)
  # Missions through the demo's launch file: simulator, map server, planner, controller; at rate 10 (free) and 50
  # (lockstep).
  add_rostest(test/mission_posture.test)
  add_rostest(test/mission_posture.test ARGS rate:=50 lockstep:=true)
  add_rostest(test/mission_iofl.test)
  add_rostest(test/mission_iofl.test ARGS rate:=50 lockstep:=true)
  # Obstacles that are not on the map (issue 14): a box on the way (replanned round), a person crossing (waited
  # for), the blocked doorway (recoveries, then ABORTED with the reason).
  add_rostest(test/obstacle_box.test)
  add_rostest(test/obstacle_mover.test)
  add_rostest(test/obstacle_doorway.test)
  # The move_base action: the README's example, refusals, cancel, preemption, localization lost, RViz goals.
  add_rostest(test/navigator.test)
  # The localizer: a mission with the simulator's noise on, convergence from wrong initial poses.
  add_rostest(test/mission_localized.test)
  add_rostest(test/localization.test)
  add_rostest(test/localization_lost.test)
endif()
