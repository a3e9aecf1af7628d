# Mission area: bag analysis and plots, the connection comparison, the mission runner and its RViz markers,
# the map->odom publisher for real robots (rospy), and their rostests.
catkin_install_python(PROGRAMS
  scripts/analyze_bag
  scripts/compare_connections
  scripts/map_odom_publisher
  scripts/mission_markers
  scripts/mission_runner
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/map_odom_publisher.test)
  # End to end: needs the simulator, the planner and the controllers (separate areas, merged one by one).
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../tb3_sim2d/package.xml AND
     EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/planning.cmake AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/control.cmake)
    add_rostest(test/mission_posture.test)
    add_rostest(test/mission_iofl.test)
  else()
    message(STATUS "tb3_fsr: end-to-end mission rostests off until tb3_sim2d, planning and control are present")
  endif()
endif()
