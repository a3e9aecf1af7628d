# --- Map building: the rospy mapper and route driver (they load maps through tb3_fsr.core, python.cmake). The
# mapping runs in the simulator and the map checker are in tb3_system.

catkin_install_python(PROGRAMS
  scripts/mapper
  scripts/route_driver
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/mapper_bounds.test)  # issue 11, item 3: the grid stays bounded
endif()
