# Localization area: the ROS-free localizer (distance field of the static map, correlative search, scan
# matcher, the tracking state machine), the localizer node and their tests. The runs in the simulator and the
# benchmark are in tb3_system.
add_library(tb3_fsr_localization
  src/core/localization/distance_field.cpp
  src/core/localization/range_scan.cpp
  src/core/localization/scan_matcher.cpp
  src/core/localization/correlative_search.cpp
  src/core/localization/localizer.cpp
)
target_include_directories(tb3_fsr_localization PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(tb3_fsr_localization tb3_fsr_common opencv_core opencv_imgproc)

install(TARGETS tb3_fsr_localization
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_localization
    test/test_distance_field.cpp
    test/test_range_scan.cpp
    test/test_scan_matcher.cpp
    test/test_localizer.cpp
  )
  target_link_libraries(test_localization tb3_fsr_localization GTest::gtest_main)
endif()
