# Obstacles area: the obstacle layer the planner node hosts (marks from /scan on the static costmap) and the
# collision monitor (ROS-free), the collision monitor node and their tests.
add_library(tb3_fsr_obstacles
  src/core/obstacles/obstacle_layer.cpp
  src/core/obstacles/collision_monitor.cpp
)
target_include_directories(tb3_fsr_obstacles PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(tb3_fsr_obstacles tb3_fsr_planning opencv_core opencv_imgproc)

add_executable(collision_monitor src/nodes/collision_monitor_node.cpp)
target_link_libraries(collision_monitor tb3_fsr_obstacles tb3_fsr_ros)
add_dependencies(collision_monitor ${PROJECT_NAME}_generate_messages_cpp)

install(TARGETS tb3_fsr_obstacles collision_monitor
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_obstacles test/test_obstacle_layer.cpp test/test_collision_monitor.cpp)
  target_link_libraries(test_obstacles tb3_fsr_obstacles GTest::gtest_main)
endif()
