// The parts of the tb3_fsr.core Python module, one concept per file (module.cpp puts them together). Only
// the binding includes pybind11: the core headers stay free of it.
#pragma once

#include <pybind11/pybind11.h>

namespace tb3_fsr::python {

void bindMaps(pybind11::module_& m);      // maps.cpp: Map, load_map, MapLoadError
void bindCostmap(pybind11::module_& m);   // costmap.cpp: Costmap
void bindPlanning(pybind11::module_& m);  // planning.cpp: plan, PlanResult, the status strings
void bindControl(pybind11::module_& m);   // control.cpp: Controller, lower_bound_time, plan_poses
void bindSimulate(pybind11::module_& m);  // simulate.cpp: simulate, Simulation (the closed loop)

}  // namespace tb3_fsr::python
