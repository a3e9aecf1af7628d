# --- Map building: the rospy mapper, route driver and map checker, the map dump tool their Python side
# loads maps with, and the mapping tests.
add_executable(dump_map src/tools/dump_map.cpp)
target_link_libraries(dump_map tb3_fsr_core)
install(TARGETS dump_map RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

catkin_install_python(PROGRAMS
  scripts/mapper
  scripts/route_driver
  scripts/check_map
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# scripts/bench_mapping is not installed: `make bench` runs the bench_* scripts from the source tree (an
# installed copy in devel/lib would run twice).

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/mapping_small_world.test)
  add_rostest(test/mapping_small_world_noisy.test)
endif()
