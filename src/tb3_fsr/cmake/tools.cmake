# tools/: what benchmarks, drive_plan and the gtests use, never the nodes: the closed loop (a controller
# driving the unicycle), the grid-search reference planner and random obstacle maps.
add_library(tb3_fsr_tools
  src/core/tools/bench_maps.cpp
  src/core/tools/closed_loop.cpp
  src/core/tools/grid_search.cpp
  src/core/tools/random_obstacle_map.cpp
)
target_link_libraries(tb3_fsr_tools tb3_fsr_control tb3_fsr_planning)
install(TARGETS tb3_fsr_tools
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
