# Mission area: bag analysis, plots, the connection comparison, the mission runner and the map->odom
# publisher for real robots (rospy), and the end-to-end rostests.
catkin_install_python(PROGRAMS
  scripts/analyze_bag
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
