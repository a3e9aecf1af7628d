# Mission area: bag analysis and plots, the connection comparison, the mission runner and its RViz markers,
# the map->odom publisher for real robots (rospy), and their rostests.
catkin_install_python(PROGRAMS
  scripts/analyze_bag
  scripts/map_odom_publisher
  scripts/mission_markers
  scripts/mission_runner
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/map_odom_publisher.test)
endif()
