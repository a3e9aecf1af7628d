# python/: the tb3_fsr.core module (pybind11) over the ROS-free libraries, built into the tb3_fsr Python package
# of the devel space (`from tb3_fsr import core` after `source devel/setup.bash`). The core headers never
# include pybind11: the bindings live in src/python/ (and include/tb3_fsr/python/ for tb3_sim2d.core).
# Python3 is already found (Interpreter only) by then: pybind11 then needs its Development part too.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(tb3_fsr_core_python MODULE
  src/python/module.cpp
  src/python/profiles.cpp
  src/python/maps.cpp
  src/python/costmap.cpp
  src/python/planning.cpp
  src/python/control.cpp
  src/python/simulate.cpp
)
set_target_properties(tb3_fsr_core_python PROPERTIES
  OUTPUT_NAME core
  LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_PYTHON_DESTINATION})
target_link_libraries(tb3_fsr_core_python PRIVATE tb3_fsr_tools tb3_fsr_ompl)
install(TARGETS tb3_fsr_core_python LIBRARY DESTINATION ${CATKIN_PACKAGE_PYTHON_DESTINATION})
# The type hints beside the module in the devel space too (setup.py installs them with the package).
configure_file(src/tb3_fsr/core.pyi ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_PYTHON_DESTINATION}/core.pyi COPYONLY)
