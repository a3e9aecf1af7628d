# --- Map building: the rospy mapper and route driver, and the map dump tool their Python side loads maps
# with. The mapping runs in the simulator and the map checker are in tb3_system.
add_executable(dump_map src/tools/dump_map.cpp)
target_link_libraries(dump_map tb3_fsr_common)
install(TARGETS dump_map RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

catkin_install_python(PROGRAMS
  scripts/mapper
  scripts/route_driver
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/mapper_bounds.test)  # issue 11, item 3: the grid stays bounded
endif()
