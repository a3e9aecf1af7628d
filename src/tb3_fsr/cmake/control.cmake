# Controllers: posture regulation (waypoint mode) and I/O feedback linearization tracking.

# --- ROS-free core of the controllers.
add_library(tb3_fsr_control
  src/core/control/posture_regulation.cpp
  src/core/control/io_linearization.cpp
  src/core/control/trapezoidal_profile.cpp
  src/core/control/trajectory.cpp
  src/core/control/clothoid_path.cpp
  src/core/control/blended_route.cpp
  src/core/control/speed_profile.cpp
  src/core/control/continuous_trajectory.cpp
  src/core/control/polyline_trajectory.cpp
  src/core/control/time_bound.cpp
  src/core/control/progress_monitor.cpp
  src/core/control/path_controller.cpp
  src/core/control/waypoint_controller.cpp
  src/core/control/tracking_controller.cpp
  src/core/control/controller_params.cpp
)
target_link_libraries(tb3_fsr_control tb3_fsr_common)

# --- Nodes: one shared ROS front end, two thin mains.
add_library(tb3_fsr_controller_node src/nodes/controller_node.cpp)
target_link_libraries(tb3_fsr_controller_node tb3_fsr_control tb3_fsr_ros)
add_dependencies(tb3_fsr_controller_node ${PROJECT_NAME}_generate_messages_cpp)

add_executable(posture_regulation src/nodes/posture_regulation_node.cpp)
target_link_libraries(posture_regulation tb3_fsr_controller_node)
add_executable(io_linearization src/nodes/io_linearization_node.cpp)
target_link_libraries(io_linearization tb3_fsr_controller_node tb3_fsr_planning)

# --- Benchmark (run by `./run bench`, never by the tests): the closed loop on routes the seed's planner makes.
add_executable(bench_controllers src/tools/bench_controllers.cpp src/tools/bench_routes.cpp)
target_link_libraries(bench_controllers tb3_fsr_tools ${YAML_CPP_LIBRARIES})
target_include_directories(bench_controllers PRIVATE ${YAML_CPP_INCLUDE_DIR})
target_compile_definitions(bench_controllers PRIVATE TB3_FSR_SCRIPTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scripts"
  TB3_FSR_REPO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
catkin_install_python(PROGRAMS scripts/plot_bench_controllers.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS tb3_fsr_control tb3_fsr_controller_node posture_regulation io_linearization bench_controllers
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_control
    test/test_posture_regulation.cpp
    test/test_io_linearization.cpp
    test/test_trajectory.cpp
    test/test_time_bound.cpp
    test/test_controllers_closed_loop.cpp
  )
  target_link_libraries(test_control tb3_fsr_tools GTest::gtest_main)

  # The nodes' ROS contract against a scripted robot (no simulator; with it: tb3_system).
  find_package(rostest REQUIRED)
  add_rostest(test/controller_node.test ARGS controller:=posture_regulation)
  add_rostest(test/controller_node.test ARGS controller:=io_linearization)
endif()
