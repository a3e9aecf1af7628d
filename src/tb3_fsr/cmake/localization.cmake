# Localization area: the ROS-free localizer (distance field of the static map, correlative search, scan
# matcher, the tracking state machine; amcl's particle filter as the measured baseline), the localizer node
# and their tests. The runs in the simulator and the benchmarks are in tb3_system.
add_library(tb3_fsr_localization
  src/core/localization/distance_field.cpp
  src/core/localization/range_scan.cpp
  src/core/localization/scan_matcher.cpp
  src/core/localization/correlative_search.cpp
  src/core/localization/localizer.cpp
  src/core/localization/particle_filter.cpp
)
target_include_directories(tb3_fsr_localization PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(tb3_fsr_localization tb3_fsr_common opencv_core opencv_imgproc)

# --- The node: scans, odometry from tf, the map, initial poses in; map -> odom, pose and status out.
add_executable(localizer src/nodes/localizer_node.cpp src/nodes/localizer_params.cpp)
target_link_libraries(localizer tb3_fsr_localization tb3_fsr_ros)
add_dependencies(localizer ${PROJECT_NAME}_generate_messages_cpp)

# --- localize_bag: a recorded run through either method, offline (bench_localization compares them with it).
find_package(rosbag REQUIRED)
add_executable(localize_bag src/tools/localize_bag.cpp)
target_include_directories(localize_bag SYSTEM PRIVATE ${rosbag_INCLUDE_DIRS})
target_link_libraries(localize_bag tb3_fsr_localization tb3_fsr_ros ${rosbag_LIBRARIES})

install(TARGETS tb3_fsr_localization localizer localize_bag
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_localization
    test/test_distance_field.cpp
    test/test_range_scan.cpp
    test/test_scan_matcher.cpp
    test/test_localizer.cpp
    test/test_particle_filter.cpp
  )
  target_compile_definitions(test_localization PRIVATE TB3_FSR_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
  target_include_directories(test_localization PRIVATE ${YAML_CPP_INCLUDE_DIR})
  target_link_libraries(test_localization tb3_fsr_localization ${YAML_CPP_LIBRARIES} GTest::gtest_main)
endif()
