# Planning area: costmap, the seed's BiRRT + A* + shortcutting (ROS-free), OMPL planners in their own
# library, the planner node, the `plan` CLI, the benchmark and their tests.
find_package(ompl REQUIRED)

add_library(tb3_fsr_planning
  src/core/planning/costmap.cpp
  src/core/planning/nearest_index.cpp
  src/core/planning/roadmap.cpp
  src/core/planning/astar.cpp
  src/core/planning/shortcut.cpp
  src/core/planning/birrt.cpp
  src/core/planning/planner.cpp
  src/core/planning/birrt_planner.cpp
)
target_include_directories(tb3_fsr_planning PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(tb3_fsr_planning tb3_fsr_common opencv_core opencv_imgproc)

# OMPL stays in this library: no planning header includes OMPL.
add_library(tb3_fsr_ompl src/core/planning/ompl_planner.cpp src/core/planning/planner_factory.cpp
  src/core/planning/planner_params.cpp)
target_include_directories(tb3_fsr_ompl SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(tb3_fsr_ompl tb3_fsr_planning ${OMPL_LIBRARIES})

add_executable(tb3_fsr_plan src/tools/plan.cpp)
set_target_properties(tb3_fsr_plan PROPERTIES OUTPUT_NAME plan)
target_link_libraries(tb3_fsr_plan tb3_fsr_ompl tb3_fsr_tools)

# --- Benchmark (run by `./run bench`, never by the tests); tb3_fsr_tools: the reference planner, random maps.
add_executable(bench_planner src/tools/bench_planner.cpp)
target_compile_definitions(bench_planner PRIVATE
  TB3_FSR_REPO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../.."
  TB3_FSR_TOOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/src/tools")
target_include_directories(bench_planner PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bench_planner tb3_fsr_tools tb3_fsr_ompl opencv_imgcodecs)

# The anytime OMPL planners against their budget, as the node runs them (issue 11, item 13).
add_executable(bench_anytime_budget src/tools/bench_anytime_budget.cpp)
target_compile_definitions(bench_anytime_budget PRIVATE TB3_FSR_REPO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
target_link_libraries(bench_anytime_budget tb3_fsr_ompl)

add_executable(planner src/nodes/planner_node.cpp)
target_link_libraries(planner tb3_fsr_ompl tb3_fsr_obstacles tb3_fsr_ros)
add_dependencies(planner ${PROJECT_NAME}_generate_messages_cpp)

install(TARGETS tb3_fsr_planning tb3_fsr_ompl tb3_fsr_plan bench_planner bench_anytime_budget planner
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(test_planning
    test/test_costmap.cpp
    test/test_astar.cpp
    test/test_birrt.cpp
    test/test_planner.cpp
    test/test_nearest_index.cpp
    test/test_building_maps.cpp
  )
  target_compile_definitions(test_planning PRIVATE
    TB3_SHARED_MAPS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/maps")
  target_link_libraries(test_planning tb3_fsr_tools tb3_fsr_ompl GTest::gtest_main)
  add_rostest(test/planner.test)  # the bookstore map (maps/bookstore.yaml)
  add_rostest(test/planner.test ARGS map_file:=${CMAKE_CURRENT_SOURCE_DIR}/test/data/rooms.yaml map_name:=rooms)
  add_rostest(test/planner_faults.test)  # issue 11, items 1 and 2: bad goals and maps
endif()
