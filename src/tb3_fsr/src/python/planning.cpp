// core.plan and core.PlanResult: the planner facade (planning/planner_factory.h) with a profile's
// parameters (tools/profile.h) and keyword overrides by their config/planner.yaml keys, as the plan CLI runs it.
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "profiles.h"
#include "tb3_fsr/planning/planner_factory.h"
#include "tb3_fsr/tools/profile.h"

namespace tb3_fsr::python {

namespace {

// A keyword argument as the YAML scalar a parameter file would hold.
std::string yamlScalar(const std::string& key, const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value) || py::isinstance<py::str>(value))
    return py::str(py::isinstance<py::float_>(value) ? value.attr("__repr__")() : value).cast<std::string>();
  throw py::type_error("planner parameter '" + key + "' must be a bool, int, float or str");
}

py::array_t<double> segments(const std::vector<Segment>& s) {
  py::array_t<double> a({static_cast<py::ssize_t>(s.size()), py::ssize_t{2}, py::ssize_t{2}});
  auto w = a.mutable_unchecked<3>();
  for (size_t i = 0; i < s.size(); ++i)
    w(i, 0, 0) = s[i].first.x, w(i, 0, 1) = s[i].first.y, w(i, 1, 0) = s[i].second.x, w(i, 1, 1) = s[i].second.y;
  return a;
}

PlanResult plan(const Costmap& costmap, const std::array<double, 2>& start, const std::array<double, 2>& goal,
                const std::string& planner_name, uint64_t seed, const std::string& profile_name, bool seed_growth,
                const py::kwargs& params) {
  Profile profile = cachedProfile(profile_name);  // a copy: the overrides are this call's
  if (seed_growth) profile.planner.birrt.useSeedGrowth();  // before the keywords, as plan --seed-growth
  std::vector<std::pair<std::string, std::string>> values;
  for (const auto& [key, value] : params) {
    const std::string k = py::str(key);
    values.emplace_back(k, yamlScalar(k, value));
  }
  overridePlannerParams(profile, values);  // ValueError (std::invalid_argument) for a bad key or value
  profile.planner.common.seed = seed;
  std::unique_ptr<Planner> planner = makePlanner(planner_name, profile.planner);  // ValueError for a bad name
  py::gil_scoped_release release;
  return planner->plan(costmap, point(start), point(goal));
}

}  // namespace

void bindPlanning(py::module_& m) {
  py::list statuses;
  for (int code = 0; code <= static_cast<int>(PlanStatus::kInvalidMap); ++code)
    statuses.append(statusName(static_cast<PlanStatus>(code)));
  m.attr("PLAN_STATUSES") = statuses;
  m.attr("PLANNERS") = py::cast(plannerNames());

  py::class_<PlanResult>(m, "PlanResult", "What a planner returns (planning/planner.h).")
      .def_property_readonly("status", [](const PlanResult& r) { return statusName(r.status); },
                             "\"ok\", \"start_occupied\", \"goal_occupied\", ...: the plan CLI's status strings")
      .def_property_readonly("code", [](const PlanResult& r) { return static_cast<int>(r.status); },
                             "tb3_fsr/PlannerStatus code of the status")
      .def_property_readonly("ok", &PlanResult::ok)
      .def_readonly("message", &PlanResult::message)
      .def_property_readonly("path", [](const PlanResult& r) { return toArray(r.path); },
                             "(N, 2) sparse vertices from the start to the goal (empty unless ok)")
      .def_readonly("length", &PlanResult::length, "m")
      .def_readonly("time_ms", &PlanResult::time_ms)
      .def_readonly("nodes", &PlanResult::nodes, "vertices of all trees / roadmaps")
      .def_property_readonly("start_tree", [](const PlanResult& r) { return segments(r.debug.start_tree); },
                             "(M, 2, 2) edges of the start tree")
      .def_property_readonly("goal_tree", [](const PlanResult& r) { return segments(r.debug.goal_tree); },
                             "(M, 2, 2) edges of the goal tree")
      .def_property_readonly("connections", [](const PlanResult& r) { return segments(r.debug.connections); },
                             "(M, 2, 2) edges joining the trees")
      .def_property_readonly("route", [](const PlanResult& r) { return toArray(r.debug.route); },
                             "(K, 2) the route before shortcutting")
      .def_property_readonly("lengths", [](const PlanResult& r) { return r.debug.lengths; },
                             "BiRRT: the best length after the first connections and after each improvement round")
      .def("__repr__", [](const PlanResult& r) {
        return "<tb3_fsr.core.PlanResult " + std::string(statusName(r.status)) + ", " + std::to_string(r.path.size()) +
               " vertices, " + std::to_string(r.length) + " m>";
      });

  m.def("plan", &plan, py::arg("costmap"), py::arg("start"), py::arg("goal"), py::arg("planner") = "birrt",
        py::arg("seed") = 1, py::arg("profile") = "default", py::arg("seed_growth") = false,
        "Plans from start (x, y) to goal (x, y) on the costmap with the profile's parameters (config/planner.yaml "
        "and its overlay) and the keyword parameters over them, by their planner.yaml keys (connections=8, "
        "shortcut=False, time_budget=2.0, ...), as `rosrun tb3_fsr plan` does; seed_growth: the BiRRT grown as the "
        "seed grows it, stopped after `connections` connections (plan --seed-growth). Bad requests are results (status "
        "\"start_occupied\", \"invalid_request\", ...); an unknown planner, profile or parameter, or an invalid "
        "value, raises ValueError. Releases the GIL while planning.");
}

}  // namespace tb3_fsr::python
