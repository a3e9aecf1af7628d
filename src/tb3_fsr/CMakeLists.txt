cmake_minimum_required(VERSION 3.16)
project(tb3_fsr)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

set(TB3_CATKIN_COMPONENTS roscpp std_msgs std_srvs geometry_msgs nav_msgs sensor_msgs visualization_msgs
    tf2 tf2_ros tf2_geometry_msgs)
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
  LIBRARIES tb3_fsr_core tb3_fsr_ros
  CATKIN_DEPENDS ${TB3_CATKIN_COMPONENTS} message_runtime
  DEPENDS EIGEN3
)

include_directories(include ${EIGEN3_INCLUDE_DIRS})

# --- Shared ROS-free core: Burger constants, poses, kinematics, limits, grids, the map_server loader.
add_library(tb3_fsr_core
  src/core/file_error.cpp
  src/core/pose.cpp
  src/core/kinematics.cpp
  src/core/limits.cpp
  src/core/occupancy_grid.cpp
  src/core/map_io.cpp
)
target_link_libraries(tb3_fsr_core ${YAML_CPP_LIBRARIES} opencv_core opencv_imgcodecs)
target_include_directories(tb3_fsr_core PRIVATE ${YAML_CPP_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})

# --- ROS glue shared by the nodes (message conversions).
add_library(tb3_fsr_ros src/nodes/conversions.cpp)
target_include_directories(tb3_fsr_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(tb3_fsr_ros tb3_fsr_core ${catkin_LIBRARIES})
add_dependencies(tb3_fsr_ros ${PROJECT_NAME}_generate_messages_cpp)

add_executable(map_server src/nodes/map_server_node.cpp)
target_link_libraries(map_server tb3_fsr_ros)

install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(TARGETS tb3_fsr_core tb3_fsr_ros map_server
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# --- Areas of the package, one file each (libraries, nodes, tools and their tests).
# CONFIGURE_DEPENDS: a fragment added later (e.g. by a merge) reconfigures the build by itself.
file(GLOB TB3_AREAS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/*.cmake)
list(SORT TB3_AREAS)
foreach(area ${TB3_AREAS})
  include(${area})
endforeach()

# --- Tests of the shared core and the map server.
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(test_core
    test/test_burger.cpp
    test/test_pose.cpp
    test/test_kinematics.cpp
    test/test_limits.cpp
    test/test_map_io.cpp
  )
  target_compile_definitions(test_core PRIVATE
    TB3_FSR_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config"
    TB3_SHARED_MAPS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/maps")
  target_include_directories(test_core PRIVATE ${YAML_CPP_INCLUDE_DIR})
  target_link_libraries(test_core tb3_fsr_core ${YAML_CPP_LIBRARIES} opencv_core opencv_imgcodecs GTest::gtest_main)

  add_rostest(test/map_server.test)
  add_rostest(test/map_server_gmapping.test)
endif()
