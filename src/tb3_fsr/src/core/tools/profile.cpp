#include "tb3_fsr/tools/profile.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "tb3_fsr/common/params.h"
#include "tb3_fsr/control/controller_params.h"
#include "tb3_fsr/planning/planner_params.h"

namespace tb3_fsr {

namespace {

bool exists(const std::string& path) { return std::ifstream(path).good(); }

YAML::Node load(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

// `over` merged into `base`, map by map (what a second rosparam load into the same namespace does).
void merge(YAML::Node base, const YAML::Node& over) {
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>();
    if (kv.second.IsMap() && base[key] && base[key].IsMap())
      merge(base[key], kv.second);
    else
      base[key] = kv.second;
  }
}

// A node's parameters: the files in order, later ones over earlier ones; `robot_file` goes under robot/.
class YamlParams final : public ParamSource {
 public:
  // Parameters given as one map (the overrides of overridePlannerParams).
  YamlParams(const std::string& label, const YAML::Node& root) : label_(label), root_(root) {}
  YamlParams(const std::string& label, const std::vector<std::string>& files, const std::string& robot_file = {})
      : label_(label), root_(YAML::NodeType::Map) {
    if (!robot_file.empty()) {
      const YAML::Node file = load(robot_file);  // const: a missing key must not create it
      if (file.IsMap() && file["robot"]) root_["robot"] = file["robot"];
    }
    for (const std::string& f : files) {
      const YAML::Node over = load(f);
      if (!over.IsNull() && !over.IsMap()) throw std::runtime_error(f + ": not a map of parameters");
      merge(root_, over);
    }
  }

  bool get(const std::string& name, std::string& value) const override { return read(name, value, "a string"); }
  bool get(const std::string& name, bool& value) const override { return read(name, value, "true or false"); }
  bool get(const std::string& name, int& value) const override { return read(name, value, "an integer"); }
  bool get(const std::string& name, double& value) const override { return read(name, value, "a number"); }
  bool get(const std::string& name, std::vector<std::string>& value) const override {
    return read(name, value, "a list of strings");
  }
  std::string resolve(const std::string& name) const override { return label_ + ": " + name; }
  std::string scope() const override { return label_; }

  // The top-level keys that no get() has asked for.
  std::vector<std::string> unread() const {
    std::vector<std::string> out;
    for (const auto& kv : root_) {
      const std::string key = kv.first.as<std::string>();
      if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) out.push_back(key);
    }
    return out;
  }

 private:
  template <typename T>
  bool read(const std::string& name, T& value, const char* type) const {
    asked_.push_back(name.substr(0, name.find('/')));
    // const lookups and reset(): operator[] on a non-const node or Node assignment would modify the tree.
    YAML::Node n;
    n.reset(root_);
    std::size_t start = 0;
    for (std::size_t slash; (slash = name.find('/', start)) != std::string::npos; start = slash + 1) {
      const YAML::Node& c = n;
      const YAML::Node next = c[name.substr(start, slash - start)];
      if (!next || !next.IsMap()) return false;
      n.reset(next);
    }
    const YAML::Node& c = n;
    const YAML::Node leaf = c[name.substr(start)];
    if (!leaf) return false;
    try {
      value = leaf.as<T>();
    } catch (const YAML::Exception&) {
      throw ParamError(resolve(name) + " must be " + type);
    }
    return true;
  }

  std::string label_;
  YAML::Node root_;
  mutable std::vector<std::string> asked_;
};

}  // namespace

std::string defaultConfigDir() { return TB3_FSR_CONFIG_DIR; }

Profile loadProfile(const std::string& name, const std::string& dir) {
  const std::string overlay = dir + "/profiles/" + name;
  if (name != "default" && !exists(overlay + "/planner.yaml"))
    throw std::runtime_error("no profile '" + name + "' (" + overlay + "/planner.yaml does not exist)");
  auto files = [&](const std::string& base, const std::vector<std::string>& own) {
    std::vector<std::string> out;
    for (const std::string& f : own) out.push_back(dir + "/" + f);
    if (name != "default" && exists(overlay + "/" + base)) out.push_back(overlay + "/" + base);
    return out;
  };
  Profile prof;
  prof.name = name;

  // What the planner node and the controller nodes load from the same files, with the same loaders.
  const YamlParams planner("planner (" + name + ")", files("planner.yaml", {"planner.yaml"}));
  prof.planner_name = stringParam(planner, "planner", prof.planner_name);
  prof.planner = loadPlannerConfig(planner, prof.planner);
  prof.costmap = loadCostmapParams(planner, prof.costmap);

  const std::string burger = dir + "/burger.yaml";
  const YamlParams posture("posture_regulation (" + name + ")",
                           files("posture_regulation.yaml", {"controller_common.yaml", "posture_regulation.yaml"}),
                           burger);
  prof.posture_common = loadPathControllerParams(posture);
  prof.waypoint = loadWaypointParams(posture);

  const YamlParams iofl("io_linearization (" + name + ")",
                        files("io_linearization.yaml", {"controller_common.yaml", "io_linearization.yaml"}), burger);
  prof.tracking_common = loadPathControllerParams(iofl);
  prof.tracking = loadTrackingParams(iofl, prof.tracking_common.limits, prof.tracking_common.accel);
  return prof;
}

std::unique_ptr<PathController> makeController(const Profile& profile, const std::string& controller,
                                               const Costmap* clearance) {
  if (controller == "posture")
    return std::make_unique<WaypointPostureController>(profile.posture_common, profile.waypoint);
  if (controller == "iofl") {
    auto tracking = std::make_unique<IoLinearizationController>(profile.tracking_common, profile.tracking);
    if (clearance != nullptr)
      tracking->setClearanceCheck(
          [clearance](const Point2D& a, const Point2D& b) { return clearance->isSegmentFree(a, b); });
    return tracking;
  }
  throw std::invalid_argument("unknown controller '" + controller + "' (posture | iofl)");
}

}  // namespace tb3_fsr

namespace tb3_fsr {

void overridePlannerParams(Profile& profile, const std::vector<std::pair<std::string, std::string>>& values) {
  YAML::Node root(YAML::NodeType::Map);
  for (const auto& [key, text] : values) root[key] = text;
  const YamlParams over("planner (" + profile.name + " with overrides)", root);
  profile.planner_name = stringParam(over, "planner", profile.planner_name);
  profile.planner = loadPlannerConfig(over, profile.planner);
  if (const std::vector<std::string> unknown = over.unread(); !unknown.empty())
    throw std::invalid_argument("unknown planner parameter '" + unknown.front() + "'");
}

}  // namespace tb3_fsr
