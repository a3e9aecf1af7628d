# Mission area: bag analysis and plots, the connection comparison, the mission runner and its RViz markers,
# the map->odom publisher for real robots (rospy), and their rostests. The missions in the simulator are in
# tb3_system.
catkin_install_python(PROGRAMS
  scripts/analyze_bag
  scripts/compare_connections
  scripts/map_odom_publisher
  scripts/mission_markers
  scripts/mission_runner
  scripts/run_info
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# The missions' recorder: rosbag record's options, without its fixed 100-message queues.
find_package(rosbag_storage REQUIRED)
find_package(topic_tools REQUIRED)
add_executable(bag_recorder src/nodes/bag_recorder.cpp)
target_include_directories(bag_recorder SYSTEM PRIVATE ${rosbag_storage_INCLUDE_DIRS} ${topic_tools_INCLUDE_DIRS})
target_link_libraries(bag_recorder ${catkin_LIBRARIES} ${rosbag_storage_LIBRARIES} ${topic_tools_LIBRARIES})
install(TARGETS bag_recorder RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Closed-loop time to goal of planned paths (compare_connections), on the controllers' core.
add_executable(drive_plan src/tools/drive_plan.cpp)
target_link_libraries(drive_plan tb3_fsr_tools)
install(TARGETS drive_plan RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/map_odom_publisher.test)
  add_rostest(test/bag_recorder.test)
  add_rostest(test/mission_markers.test)
endif()
