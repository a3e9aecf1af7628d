# Navigation area: the goal life cycle, the path check and the blockage handler (ROS-free) and the navigator node
# that owns the move_base action, plans each goal through /planner/make_plan, hands the plan to the controllers
# and replans or recovers round obstacles the map does not have.
add_library(tb3_fsr_navigation
  src/core/navigation/goal_lifecycle.cpp
  src/core/navigation/path_blockage.cpp
  src/core/navigation/blockage_handler.cpp
  src/core/navigation/mover_track.cpp
)
target_link_libraries(tb3_fsr_navigation tb3_fsr_common)

# The planning core gives the planner status names (GOAL_OCCUPIED, ...) of the abort reasons.
add_executable(navigator src/nodes/navigator_node.cpp)
target_link_libraries(navigator tb3_fsr_navigation tb3_fsr_planning tb3_fsr_ros)
add_dependencies(navigator ${PROJECT_NAME}_generate_messages_cpp)

install(TARGETS tb3_fsr_navigation navigator
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_navigation test/test_goal_lifecycle.cpp test/test_path_blockage.cpp test/test_blockage_handler.cpp
                  test/test_mover_track.cpp)
  target_link_libraries(test_navigation tb3_fsr_navigation GTest::gtest_main)
  # The node's contract against a scripted robot, planner and controller (with the simulator: tb3_system).
  find_package(rostest REQUIRED)
  add_rostest(test/navigator_node.test)
endif()
