// core.simulate and core.Simulation: a controller driving a plan in closed loop with the unicycle model
// (tools/closed_loop.h, as drive_plan and bench_controllers run it), every step recorded for plotting.
#include <optional>

#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "profiles.h"
#include "tb3_fsr/common/path.h"
#include "tb3_fsr/tools/closed_loop.h"

namespace tb3_fsr::python {

namespace {

struct Simulation {
  ClosedLoopResult result;
  std::vector<double> t;
  std::vector<Pose2D> pose, desired;
  std::vector<Point2D> velocity, command, b_reference;  // (v, omega) pairs as points
  std::vector<int8_t> state;
};

Simulation simulate(const py::object& path, const std::string& controller_name,
                    const std::optional<std::array<double, 3>>& start, double goal_yaw, const std::string& profile_name,
                    const Costmap* costmap, double dt, double max_time,
                    const std::optional<std::array<double, 2>>& accel) {
  if (!(dt > 0.0) || !(max_time > 0.0)) throw py::value_error("dt and max_time must be > 0");
  const DoubleArray a = DoubleArray::ensure(path);
  std::vector<Pose2D> plan;
  if (a && a.ndim() == 2 && a.shape(1) == 2)
    plan = planPoses(pointsFrom(a, "path"), start ? (*start)[2] : 0.0, goal_yaw);
  else
    plan = posesFrom(path, "path (vertices (N, 2) or poses (N, 3))");
  if (plan.empty()) throw py::value_error("path is empty");
  const Pose2D from = start ? pose(*start) : plan.front();
  std::unique_ptr<PathController> controller = makeController(cachedProfile(profile_name), controller_name, costmap);
  AccelerationLimits limits = controller->params().accel;
  if (accel) limits = {(*accel)[0], (*accel)[1]};
  if (const std::string why = validate(limits); !why.empty()) throw py::value_error("accel: " + why);

  Simulation s;
  py::gil_scoped_release release;
  s.result = runClosedLoop(*controller, plan, from, dt, max_time, [&s](const ClosedLoopStep& step) {
    s.t.push_back(step.time);
    s.pose.push_back(step.pose);
    s.velocity.push_back({step.velocity.v, step.velocity.omega});
    s.command.push_back({step.output.command.v, step.output.command.omega});
    s.desired.push_back(step.output.reference.desired);
    s.b_reference.push_back(step.output.reference.b_reference);
    s.state.push_back(static_cast<int8_t>(step.output.state));
  }, {}, limits);
  return s;
}

}  // namespace

void bindSimulate(py::module_& m) {
  py::class_<Simulation>(m, "Simulation", "A closed-loop run: one row per control step (before its command acts).")
      .def_property_readonly("t", [](const Simulation& s) { return py::array_t<double>(s.t.size(), s.t.data()); },
                             "(N,) s")
      .def_property_readonly("pose", [](const Simulation& s) { return toArray(s.pose); }, "(N, 3) x, y, yaw")
      .def_property_readonly("velocity", [](const Simulation& s) { return toArray(s.velocity); },
                             "(N, 2) the robot's v, omega")
      .def_property_readonly("command", [](const Simulation& s) { return toArray(s.command); },
                             "(N, 2) the commanded v, omega (zero while silent)")
      .def_property_readonly("reference", [](const Simulation& s) { return toArray(s.desired); },
                             "(N, 3) the desired pose of each step (waypoint, goal or trajectory pose)")
      .def_property_readonly("b_reference", [](const Simulation& s) { return toArray(s.b_reference); },
                             "(N, 2) y_d of the tracking controller (the desired position otherwise)")
      .def_property_readonly("state", [](const Simulation& s) { return py::array_t<int8_t>(s.state.size(), s.state.data()); },
                             "(N,) controller state codes (tb3_fsr/ControllerStatus)")
      .def_property_readonly("final_state", [](const Simulation& s) { return toString(s.result.state); })
      .def_property_readonly("reached", [](const Simulation& s) { return s.result.state == ControllerState::kGoalReached; })
      .def_property_readonly("message", [](const Simulation& s) { return s.result.message; })
      .def_property_readonly("time", [](const Simulation& s) { return s.result.time; }, "s to GOAL_REACHED / FAILED")
      .def_property_readonly("lower_bound_time", [](const Simulation& s) { return s.result.lower_bound_time; })
      .def_property_readonly("final_pose", [](const Simulation& s) { return tuple(s.result.final_pose); },
                             "where the robot comes to rest")
      .def_property_readonly("final_position_error", [](const Simulation& s) { return s.result.final_position_error; })
      .def_property_readonly("final_heading_error", [](const Simulation& s) { return s.result.final_heading_error; })
      .def_property_readonly("max_cross_track", [](const Simulation& s) { return s.result.max_cross_track; })
      .def_property_readonly("stops", [](const Simulation& s) { return s.result.stops; })
      .def_property_readonly("limits_held", [](const Simulation& s) { return s.result.limits_held; })
      .def_property_readonly("accel_held", [](const Simulation& s) { return s.result.accel_held; })
      .def("__repr__", [](const Simulation& s) {
        return "<tb3_fsr.core.Simulation " + std::string(toString(s.result.state)) + " after " +
               std::to_string(s.result.time) + " s, " + std::to_string(s.t.size()) + " steps>";
      });

  m.def("simulate", &simulate, py::arg("path"), py::arg("controller") = "iofl", py::arg("start") = py::none(),
        py::arg("goal_yaw") = 0.0, py::arg("profile") = "default", py::arg("costmap") = nullptr,
        py::arg("dt") = 0.01, py::arg("max_time") = 1200.0, py::arg("accel") = py::none(),
        "Drives a path in closed loop with the controller (\"posture\" or \"iofl\", the profile's parameters) and "
        "the unicycle model under the robot's acceleration limits (accel = (m/s^2, rad/s^2) overrides them), "
        "from start (x, y, yaw; default: the path's first point) at rest, every dt s until the goal is reached "
        "or failed, or max_time. path: a planner's (N, 2) vertices (made a plan with plan_poses(path, start yaw, "
        "goal_yaw)) or (N, 3) plan poses. With a costmap the tracking controller checks its corner blends "
        "against it. Releases the GIL while driving.");
}

}  // namespace tb3_fsr::python
