cmake_minimum_required(VERSION 3.16)
project(tb3_fsr)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

set(TB3_CATKIN_COMPONENTS roscpp std_msgs std_srvs geometry_msgs nav_msgs sensor_msgs visualization_msgs map_msgs
    tf2 tf2_ros tf2_geometry_msgs actionlib actionlib_msgs move_base_msgs)
find_package(catkin REQUIRED COMPONENTS ${TB3_CATKIN_COMPONENTS} message_generation)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

catkin_python_setup()

add_message_files(DIRECTORY msg)
file(GLOB TB3_SRV_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/srv ${CMAKE_CURRENT_SOURCE_DIR}/srv/*.srv)
if(TB3_SRV_FILES)
  add_service_files(DIRECTORY srv FILES ${TB3_SRV_FILES})
endif()
generate_messages(DEPENDENCIES std_msgs geometry_msgs nav_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES tb3_fsr_common tb3_fsr_planning tb3_fsr_ompl tb3_fsr_obstacles tb3_fsr_control tb3_fsr_navigation
    tb3_fsr_localization tb3_fsr_tools tb3_fsr_ros
  CATKIN_DEPENDS ${TB3_CATKIN_COMPONENTS} message_runtime
  DEPENDS EIGEN3
)

include_directories(include ${EIGEN3_INCLUDE_DIRS})

# --- common/: the shared ROS-free core (Burger constants, poses, kinematics, limits, grids, the map_server
# loader, plan conventions).
add_library(tb3_fsr_common
  src/core/common/decimal.cpp
  src/core/common/file_error.cpp
  src/core/common/pose.cpp
  src/core/common/kinematics.cpp
  src/core/common/limits.cpp
  src/core/common/params.cpp
  src/core/common/occupancy_grid.cpp
  src/core/common/map_io.cpp
  src/core/common/path.cpp
)
target_link_libraries(tb3_fsr_common ${YAML_CPP_LIBRARIES} opencv_core opencv_imgcodecs)
target_include_directories(tb3_fsr_common PRIVATE ${YAML_CPP_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})

# --- ROS glue shared by the nodes (message conversions, parameter readers; headers in include/tb3_fsr/ros/).
add_library(tb3_fsr_ros src/nodes/conversions.cpp src/nodes/params.cpp)
target_include_directories(tb3_fsr_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(tb3_fsr_ros tb3_fsr_common ${catkin_LIBRARIES})
add_dependencies(tb3_fsr_ros ${PROJECT_NAME}_generate_messages_cpp)

add_executable(map_server src/nodes/map_server_node.cpp)
target_link_libraries(map_server tb3_fsr_ros)

install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(TARGETS tb3_fsr_common tb3_fsr_ros map_server
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# --- Areas of the package, one file each (libraries, nodes, tools and their tests), in dependency order:
# control's benchmark drives routes that planning makes; tools/ (benchmark helpers) needs both; obstacles
# marks planning's costmap; navigation hands planning's plans to control; localization needs only common/.
include(cmake/planning.cmake)
include(cmake/obstacles.cmake)
include(cmake/control.cmake)
include(cmake/navigation.cmake)
include(cmake/tools.cmake)
include(cmake/localization.cmake)
include(cmake/mapping.cmake)
include(cmake/mission.cmake)
include(cmake/python.cmake)

# --- Tests of the shared core and the map server.
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(test_core
    test/test_burger.cpp
    test/test_pose.cpp
    test/test_path.cpp
    test/test_kinematics.cpp
    test/test_limits.cpp
    test/test_params.cpp
    test/test_map_io.cpp
    test/test_caps.cpp
    test/test_decimal.cpp
  )
  target_compile_definitions(test_core PRIVATE
    TB3_FSR_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config"
    TB3_SHARED_MAPS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/maps")
  target_include_directories(test_core PRIVATE ${YAML_CPP_INCLUDE_DIR})
  target_link_libraries(test_core tb3_fsr_common ${YAML_CPP_LIBRARIES} opencv_core opencv_imgcodecs GTest::gtest_main)

  # The ROS glue's input rules (conversions), without a master.
  catkin_add_gtest(test_ros_conversions test/test_ros_conversions.cpp)
  target_link_libraries(test_ros_conversions tb3_fsr_ros GTest::gtest_main)

  add_rostest(test/map_server.test)
  add_rostest(test/map_server_gmapping.test)
endif()
