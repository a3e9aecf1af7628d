// core.Controller (the controllers' step functions: control/path_controller.h with a profile's parameters),
// core.plan_poses (the /plan rule, common/path.h) and core.lower_bound_time (control/time_bound.h).
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "profiles.h"
#include "tb3_fsr/common/path.h"
#include "tb3_fsr/control/time_bound.h"

namespace tb3_fsr::python {

void bindControl(py::module_& m) {
  py::class_<ControlOutput>(m, "ControlOutput", "One control step's command and what it aimed at.")
      .def_property_readonly("command", [](const ControlOutput& o) { return py::make_tuple(o.command.v, o.command.omega); },
                             "(v m/s, omega rad/s), limited and finite; zero when not driving")
      .def_readonly("publish", &ControlOutput::publish, "False: stay silent (idle, or after the one zero command)")
      .def_readonly("limited", &ControlOutput::limited)
      .def_readonly("stepped", &ControlOutput::stepped, "a control step ran (the reference fields are filled)")
      .def_property_readonly("state", [](const ControlOutput& o) { return toString(o.state); })
      .def_property_readonly("desired", [](const ControlOutput& o) { return tuple(o.reference.desired); },
                             "(x, y, yaw) the step aimed at: waypoint, goal or the trajectory's axle pose")
      .def_property_readonly("b_point", [](const ControlOutput& o) { return tuple(o.reference.b_point); })
      .def_property_readonly("b_reference", [](const ControlOutput& o) { return tuple(o.reference.b_reference); })
      .def_property_readonly("position_error", [](const ControlOutput& o) { return o.reference.position_error; })
      .def_property_readonly("heading_error", [](const ControlOutput& o) { return o.reference.heading_error; })
      .def_property_readonly("b_error", [](const ControlOutput& o) { return o.reference.b_error; });

  py::class_<PathController>(m, "Controller",
                             "A path controller: \"posture\" (waypoint posture regulation) or \"iofl\" (I/O "
                             "feedback linearization tracking), with the final approach both share.")
      .def(py::init([](const std::string& kind, const std::string& profile, const Costmap* costmap) {
             return makeController(cachedProfile(profile), kind, costmap);
           }),
           py::arg("kind") = "iofl", py::arg("profile") = "default", py::arg("costmap") = nullptr,
           py::keep_alive<1, 4>(),
           "The controller with the profile's parameters (config/*.yaml as the nodes load them). With a costmap "
           "the tracking controller checks its corner blends against it. ValueError for an unknown kind.")
      .def("set_plan",
           [](PathController& c, const py::object& plan, const std::array<double, 3>& start, double t) {
             c.setPlan(posesFrom(plan, "plan"), pose(start), t);
           },
           py::arg("plan"), py::arg("pose"), py::arg("t"),
           "Starts a plan ((N, 3) poses, plan_poses) from the robot's pose at time t (s); an empty plan stops.")
      .def("step",
           [](PathController& c, const std::array<double, 3>& p, const std::array<double, 2>& velocity, double t) {
             return c.step(pose(p), Twist2D{velocity[0], velocity[1]}, t);
           },
           py::arg("pose"), py::arg("velocity"), py::arg("t"),
           "One control step with the robot's pose (x, y, yaw), measured velocity (v, omega) and time t (s).")
      .def("fail", &PathController::fail, py::arg("reason"))
      .def_property_readonly("name", &PathController::name)
      .def_property_readonly("state", [](const PathController& c) { return toString(c.state()); })
      .def_property_readonly("message", &PathController::message)
      .def_property_readonly("lower_bound_time", &PathController::lowerBoundTime)
      .def_property_readonly("goal_position_error", &PathController::goalPositionError)
      .def_property_readonly("goal_heading_error", &PathController::goalHeadingError);

  m.def("plan_poses",
        [](const py::object& vertices, double start_yaw, double goal_yaw) {
          return toArray(planPoses(pointsFrom(vertices, "vertices"), start_yaw, goal_yaw));
        },
        py::arg("vertices"), py::arg("start_yaw") = 0.0, py::arg("goal_yaw") = 0.0,
        "The plan through a route's (N, 2) vertices as /plan carries it: (N, 3) poses, the start with start_yaw, "
        "each vertex with the yaw of the segment arriving at it, the goal with goal_yaw.");
  m.def("lower_bound_time",
        [](const std::array<double, 3>& start, const py::object& plan) {
          return lowerBoundTime(pose(start), planTargets(posesFrom(plan, "plan")));
        },
        py::arg("start"), py::arg("plan"),
        "Lower bound (s) of the time to goal of a plan ((N, 3) poses) from the robot's start pose: the route at "
        "the top speed plus every turn on the spot at the top turn rate (the controllers' lower_bound_time).");
}

}  // namespace tb3_fsr::python
