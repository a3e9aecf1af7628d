# --- Map building: the rospy mapper and route driver, the map dump tool their Python side loads maps with,
# the mapping benchmark and the mapping tests.
add_executable(dump_map src/tools/dump_map.cpp)
target_link_libraries(dump_map tb3_fsr_core)
install(TARGETS dump_map RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

catkin_install_python(PROGRAMS
  scripts/mapper
  scripts/route_driver
  scripts/check_map
  scripts/bench_mapping
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/mapping_small_world.test)
  add_rostest(test/mapping_small_world_noisy.test)
endif()
