cmake_minimum_required(VERSION 3.16)
project(tb3_sim2d)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

set(SIM_CATKIN_COMPONENTS tb3_fsr roscpp std_msgs std_srvs geometry_msgs nav_msgs sensor_msgs
    visualization_msgs rosgraph_msgs tf2 tf2_ros tf2_msgs)
find_package(catkin REQUIRED COMPONENTS ${SIM_CATKIN_COMPONENTS})
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_python_setup()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES tb3_sim2d_core
  CATKIN_DEPENDS ${SIM_CATKIN_COMPONENTS}
)

# --- ROS-free core: worlds, robot, laser, odometry, simulator stepping. Only tb3_fsr's core from catkin.
add_library(tb3_sim2d_core
  src/core/geometry.cpp
  src/core/world.cpp
  src/core/primitive_world.cpp
  src/core/bitmap_world.cpp
  src/core/union_world.cpp
  src/core/mover.cpp
  src/core/scene.cpp
  src/core/world_file.cpp
  src/core/robot.cpp
  src/core/laser.cpp
  src/core/odometry.cpp
  src/core/simulator.cpp
  src/core/step_pacer.cpp
  src/core/lockstep.cpp
)
target_include_directories(tb3_sim2d_core PUBLIC include ${tb3_fsr_INCLUDE_DIRS})
target_include_directories(tb3_sim2d_core PRIVATE ${YAML_CPP_INCLUDE_DIR})
target_link_libraries(tb3_sim2d_core tb3_fsr_common ${YAML_CPP_LIBRARIES})

# --- tb3_sim2d.core, the core for Python (pybind11; tb3_fsr.core cannot link it: tb3_sim2d depends on tb3_fsr).
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(tb3_sim2d_core_python MODULE src/python/module.cpp)
set_target_properties(tb3_sim2d_core_python PROPERTIES
  OUTPUT_NAME core
  LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_PYTHON_DESTINATION})
target_link_libraries(tb3_sim2d_core_python PRIVATE tb3_sim2d_core)
install(TARGETS tb3_sim2d_core_python LIBRARY DESTINATION ${CATKIN_PACKAGE_PYTHON_DESTINATION})
configure_file(src/tb3_sim2d/core.pyi ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_PYTHON_DESTINATION}/core.pyi COPYONLY)

# --- The node: messages, parameters, tf and pacing around the core.
add_executable(sim2d src/nodes/sim2d_node.cpp src/nodes/sim2d_ros.cpp src/nodes/sim2d_params.cpp
  src/nodes/sim2d_markers.cpp)
target_include_directories(sim2d SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(sim2d tb3_sim2d_core tb3_fsr_ros ${catkin_LIBRARIES})
add_dependencies(sim2d ${catkin_EXPORTED_TARGETS})  # tb3_fsr's messages (Contact)

# --- Benchmark (run by `make bench`, never a test).
add_executable(bench_sim src/tools/bench_sim.cpp)
target_include_directories(bench_sim SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_compile_definitions(bench_sim PRIVATE TB3_SIM2D_WORLDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/worlds")
target_link_libraries(bench_sim tb3_sim2d_core ${catkin_LIBRARIES})

install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(TARGETS tb3_sim2d_core sim2d
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config launch worlds DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(test_sim2d_core
    test/test_geometry.cpp
    test/test_worlds.cpp
    test/test_robot.cpp
    test/test_simulator.cpp
    test/test_lockstep.cpp
    test/test_movers.cpp
  )
  target_compile_definitions(test_sim2d_core PRIVATE
    TB3_SIM2D_WORLDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/worlds"
    TB3_SHARED_MAPS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/maps")
  target_link_libraries(test_sim2d_core tb3_sim2d_core GTest::gtest_main)

  add_rostest(test/hz.test)
  add_rostest(test/node.test)
  add_rostest(test/wall_clock.test)
  add_rostest(test/gmapping_world.test)
  add_rostest(test/noise.test)
  add_rostest(test/movers.test)
endif()

# --- rasterize_world: the world's obstacles on a grid (tb3_fsr's mapping benchmark and tests compare built
# maps with it).
add_executable(rasterize_world src/tools/rasterize_world.cpp)
target_link_libraries(rasterize_world tb3_sim2d_core)
install(TARGETS rasterize_world RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
