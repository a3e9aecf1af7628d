# Mission area: bag analysis and plots, the connection comparison, the mission runner and its RViz markers,
# the map->odom publisher for real robots (rospy), and their rostests.
catkin_install_python(PROGRAMS
  scripts/analyze_bag
  scripts/compare_connections
  scripts/map_odom_publisher
  scripts/mission_markers
  scripts/mission_runner
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Closed-loop time to goal of planned paths (compare_connections), on the controllers' core.
if(TARGET tb3_fsr_control)
  add_executable(drive_plan src/tools/drive_plan.cpp)
  target_link_libraries(drive_plan tb3_fsr_control)
  install(TARGETS drive_plan RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/map_odom_publisher.test)
  add_rostest(test/mission_markers.test)
  # End to end: needs the simulator, the planner and the controllers (separate areas, merged one by one).
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../tb3_sim2d/package.xml AND
     EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/planning.cmake AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/control.cmake)
    add_rostest(test/mission_posture.test)
    add_rostest(test/mission_iofl.test)
  else()
    message(STATUS "tb3_fsr: end-to-end mission rostests off until tb3_sim2d, planning and control are present")
  endif()
endif()
