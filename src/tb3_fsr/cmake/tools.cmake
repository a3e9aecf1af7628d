# tools/: what benchmarks, drive_plan and the gtests use, never the nodes: the closed loop (a controller
# driving the unicycle), the grid-search reference planner, random obstacle maps and generated buildings.
add_library(tb3_fsr_tools
  src/core/tools/bench_maps.cpp
  src/core/tools/closed_loop.cpp
  src/core/tools/grid_search.cpp
  src/core/tools/random_obstacle_map.cpp
  src/core/tools/building_maps.cpp
  src/core/tools/profile.cpp
  src/core/tools/stop_counter.cpp
)
target_link_libraries(tb3_fsr_tools tb3_fsr_control tb3_fsr_planning tb3_fsr_ompl ${YAML_CPP_LIBRARIES})
target_include_directories(tb3_fsr_tools PRIVATE ${YAML_CPP_INCLUDE_DIR})
target_compile_definitions(tb3_fsr_tools PRIVATE TB3_FSR_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
install(TARGETS tb3_fsr_tools
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_tools test/test_profile.cpp)
  target_link_libraries(test_tools tb3_fsr_tools GTest::gtest_main)
endif()
