// tb3_fsr.core: the ROS-free C++ core for Python (maps, costmap, planners, controllers, the closed loop).
// docs/python.md describes it; core.pyi next to the package's Python sources holds the type hints.
#include "bindings.h"

PYBIND11_MODULE(core, m) {
  m.doc() = "tb3_fsr's C++ core without ROS: maps, costmap, planners, controllers and the closed loop.";
  tb3_fsr::python::bindMaps(m);
  tb3_fsr::python::bindCostmap(m);
  tb3_fsr::python::bindPlanning(m);
  tb3_fsr::python::bindControl(m);
  tb3_fsr::python::bindSimulate(m);
}
