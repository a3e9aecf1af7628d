# Controllers: posture regulation (waypoint mode) and I/O feedback linearization tracking.

# --- ROS-free core of the controllers.
add_library(tb3_fsr_control
  src/core/posture_regulation.cpp
  src/core/io_linearization.cpp
  src/core/trapezoidal_profile.cpp
  src/core/trajectory.cpp
  src/core/path.cpp
  src/core/time_bound.cpp
  src/core/path_controller.cpp
  src/core/waypoint_controller.cpp
  src/core/tracking_controller.cpp
  src/core/closed_loop.cpp
)
target_link_libraries(tb3_fsr_control tb3_fsr_core)

# --- Nodes: one shared ROS front end, two thin mains.
add_library(tb3_fsr_controller_node src/nodes/controller_node.cpp)
target_link_libraries(tb3_fsr_controller_node tb3_fsr_control tb3_fsr_ros)
add_dependencies(tb3_fsr_controller_node ${PROJECT_NAME}_generate_messages_cpp)

add_executable(posture_regulation src/nodes/posture_regulation_node.cpp)
target_link_libraries(posture_regulation tb3_fsr_controller_node)
add_executable(io_linearization src/nodes/io_linearization_node.cpp)
target_link_libraries(io_linearization tb3_fsr_controller_node)

# --- Benchmark (run by `make bench`, never by the tests).
add_executable(bench_controllers src/tools/bench_controllers.cpp)
# tb3_fsr_planning (cmake/planning.cmake): the benchmark drives routes the seed's planner makes on the bookstore.
target_link_libraries(bench_controllers tb3_fsr_control tb3_fsr_planning ${YAML_CPP_LIBRARIES})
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
  target_link_libraries(test_control tb3_fsr_control GTest::gtest_main)

  # The nodes' ROS contract against a scripted robot (no simulator).
  find_package(rostest REQUIRED)
  add_rostest(test/controller_node.test ARGS controller:=posture_regulation)
  add_rostest(test/controller_node.test ARGS controller:=io_linearization)
  # With the simulator (package tb3_sim2d) in the workspace: simulator + controller on a fixed path.
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../tb3_sim2d/package.xml)
    add_rostest(test/controller_sim.test ARGS controller:=posture_regulation)
    add_rostest(test/controller_sim.test ARGS controller:=io_linearization)
  endif()
endif()
