#include "tb3_fsr/tools/profile.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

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
class Params {
 public:
  // Parameters given as one map (the overrides of overridePlannerParams).
  Params(const std::string& label, const YAML::Node& root) : label_(label), root_(root) {}
  Params(const std::string& label, const std::vector<std::string>& files, const std::string& robot_file = {})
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

  template <typename T>
  T get(const std::string& key, const T& fallback) const {
    asked_.push_back(key);
    // const lookups and reset(): operator[] on a non-const node or Node assignment would modify the tree.
    YAML::Node n;
    n.reset(root_);
    std::size_t start = 0;
    for (std::size_t slash; (slash = key.find('/', start)) != std::string::npos; start = slash + 1) {
      const YAML::Node& c = n;
      const YAML::Node next = c[key.substr(start, slash - start)];
      if (!next || !next.IsMap()) return fallback;
      n.reset(next);
    }
    const YAML::Node& c = n;
    const YAML::Node leaf = c[key.substr(start)];
    if (!leaf) return fallback;
    try {
      return leaf.as<T>();
    } catch (const YAML::Exception&) {
      throw std::runtime_error(label_ + ": " + key + " has the wrong type");
    }
  }
  double positive(const std::string& key, double fallback) const {
    const double v = get(key, fallback);
    if (!std::isfinite(v) || v <= 0.0) throw std::runtime_error(label_ + ": " + key + " must be finite and > 0");
    return v;
  }
  const std::string& label() const { return label_; }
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
  std::string label_;
  YAML::Node root_;
  mutable std::vector<std::string> asked_;
};

PostureGains gains(const Params& p, const std::string& ns, const PostureGains& d) {
  return {p.positive(ns + "/k1", d.k1), p.positive(ns + "/k2", d.k2), p.positive(ns + "/k3", d.k3)};
}

// As loadPathControllerParams of the controller nodes (src/nodes/controller_params.cpp), key for key.
PathControllerParams common(const Params& p) {
  PathControllerParams c;
  c.final_gains = gains(p, "final_gains", c.final_gains);
  c.goal.position = p.positive("goal_tolerance/position", c.goal.position);
  c.goal.heading = p.positive("goal_tolerance/heading_deg", c.goal.heading * 180.0 / M_PI) * M_PI / 180.0;
  c.turn_gain = p.positive("turn_gain", c.turn_gain);
  c.turn_tolerance = p.positive("turn_tolerance_deg", c.turn_tolerance * 180.0 / M_PI) * M_PI / 180.0;
  c.turn_acceleration = p.positive("turn_acceleration", c.turn_acceleration);
  c.final_approach_timeout = p.positive("final_approach_timeout", c.final_approach_timeout);
  c.max_time_gap = p.positive("max_time_gap", c.max_time_gap);
  c.progress.timeout = p.positive("progress/timeout", c.progress.timeout);
  c.progress.distance = p.positive("progress/distance", c.progress.distance);
  c.progress.heading = p.positive("progress/heading_deg", c.progress.heading * 180.0 / M_PI) * M_PI / 180.0;
  c.rest.linear = p.positive("rest/linear", c.rest.linear);
  c.rest.angular = p.positive("rest/angular", c.rest.angular);
  c.rest.duration = p.get("rest/duration", c.rest.duration);
  if (!(c.rest.duration >= 0.0) || !std::isfinite(c.rest.duration))
    throw std::runtime_error(p.label() + ": rest/duration must be finite and >= 0");
  c.limits.max_linear = p.positive("robot/max_linear", c.limits.max_linear);
  c.limits.max_angular = p.positive("robot/max_angular", c.limits.max_angular);
  c.limits.max_wheel_rim = p.positive("robot/max_wheel_rim", c.limits.max_wheel_rim);
  c.limits.half_wheel_separation = p.positive("robot/wheel_separation", 2.0 * c.limits.half_wheel_separation) / 2.0;
  c.accel.max_linear = p.positive("robot/max_linear_accel", c.accel.max_linear);
  c.accel.max_angular = p.positive("robot/max_angular_accel", c.accel.max_angular);
  if (const std::string why = validate(c); !why.empty()) throw std::runtime_error(p.label() + ": " + why);
  return c;
}

// As loadTrackingParams of the io_linearization node.
TrackingParams tracking(const Params& p, const PathControllerParams& c) {
  TrackingParams t;
  t.gains.k1 = p.get("gains/k1", t.gains.k1);
  t.gains.k2 = p.get("gains/k2", t.gains.k2);
  t.gains.b = p.get("gains/b", t.gains.b);
  const std::string reference = p.get<std::string>("reference", toString(t.reference));
  if (!parseReferenceKind(reference, t.reference))
    throw std::runtime_error(p.label() + ": reference must be continuous or polyline (got '" + reference + "')");
  t.polyline_speed = p.get("polyline_speed", t.polyline_speed);
  TrajectoryLimits& l = t.trajectory;
  l.max_speed = p.get("trajectory/max_speed", l.max_speed);
  l.max_wheel_rim = p.get("trajectory/max_wheel_rim", l.max_wheel_rim);
  l.max_acceleration = p.get("trajectory/max_acceleration", l.max_acceleration);
  l.max_turn_rate = p.get("trajectory/max_turn_rate", l.max_turn_rate);
  l.max_turn_acceleration = p.get("trajectory/max_turn_acceleration", l.max_turn_acceleration);
  BlendParams& b = t.blend;
  b.max_deviation = p.get("blend/max_deviation", b.max_deviation);
  b.min_blend = p.get("blend/min_blend", b.min_blend);
  b.max_turn = p.get("blend/max_turn_deg", b.max_turn * 180.0 / M_PI) * M_PI / 180.0;
  b.check_spacing = p.get("blend/check_spacing", b.check_spacing);
  b.shrink = p.get("blend/shrink", b.shrink);
  t.switch_distance = p.get("switch_distance", t.switch_distance);
  t.switch_radius = p.get("switch_radius", t.switch_radius);
  t.settle_timeout = p.get("settle_timeout", t.settle_timeout);
  if (const std::string why = validate(t, c.limits, c.accel); !why.empty())
    throw std::runtime_error(p.label() + ": " + why);
  return t;
}

// The planner's keys of `planner` over what `prof` holds (readCostmap: the costmap's).
void readPlanner(const Params& planner, Profile& prof) {
  prof.planner_name = planner.get<std::string>("planner", prof.planner_name);
  PlannerConfig& pc = prof.planner;
  pc.common.time_budget = planner.get("time_budget", pc.common.time_budget);
  pc.common.seed = planner.get<uint64_t>("seed", pc.common.seed);
  pc.birrt.trees.tree_size = planner.get("tree_size", pc.birrt.trees.tree_size);
  pc.birrt.trees.step = planner.get("step", pc.birrt.trees.step);
  pc.birrt.trees.max_connect_edge = planner.get("max_connect_edge", pc.birrt.trees.max_connect_edge);
  pc.birrt.trees.connections = planner.get("connections", pc.birrt.trees.connections);
  pc.birrt.trees.balance = planner.get("balance", pc.birrt.trees.balance);
  pc.birrt.trees.local_share = planner.get("local_share", pc.birrt.trees.local_share);
  pc.birrt.trees.local_margin = planner.get("local_margin", pc.birrt.trees.local_margin);
  pc.birrt.roadmap_link_radius = planner.get("roadmap_link_radius", pc.birrt.roadmap_link_radius);
  pc.birrt.roadmap_link_neighbours = planner.get("roadmap_link_neighbours", pc.birrt.roadmap_link_neighbours);
  pc.birrt.improve_rounds = planner.get("improve_rounds", pc.birrt.improve_rounds);
  pc.birrt.improve_tolerance = planner.get("improve_tolerance", pc.birrt.improve_tolerance);
  pc.birrt.improve_density = planner.get("improve_density", pc.birrt.improve_density);
  pc.birrt.improve_dense_samples = planner.get("improve_dense_samples", pc.birrt.improve_dense_samples);
  pc.birrt.shortcut = planner.get("shortcut", pc.birrt.shortcut);
  pc.birrt.shortcut_spacing = planner.get("shortcut_spacing", pc.birrt.shortcut_spacing);
  pc.ompl.anytime_budget = planner.get("anytime_budget", pc.ompl.anytime_budget);
  pc.ompl.range = planner.get("ompl_range", pc.ompl.range);
  if (const std::string why = validate(pc); !why.empty()) throw std::runtime_error(planner.label() + ": " + why);
}

void readCostmap(const Params& planner, Profile& prof) {
  CostmapParams& cp = prof.costmap;
  cp.inflation_radius = planner.get("inflation_radius", cp.inflation_radius);
  cp.footprint_radius = planner.get("footprint_radius", cp.footprint_radius);
  cp.allow_unknown = planner.get("allow_unknown", cp.allow_unknown);
}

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

  // As loadPlannerConfig and loadCostmapParams of the planner node (src/nodes/planner_params.cpp).
  const Params planner("planner (" + name + ")", files("planner.yaml", {"planner.yaml"}));
  readPlanner(planner, prof);
  readCostmap(planner, prof);

  const std::string burger = dir + "/burger.yaml";
  const Params posture("posture_regulation (" + name + ")",
                       files("posture_regulation.yaml", {"controller_common.yaml", "posture_regulation.yaml"}),
                       burger);
  prof.posture_common = common(posture);
  prof.waypoint.gains = gains(posture, "gains", prof.waypoint.gains);
  prof.waypoint.switch_tolerance = posture.get("switch_tolerance", prof.waypoint.switch_tolerance);
  prof.waypoint.turn_first = posture.get("turn_first", prof.waypoint.turn_first);
  if (const std::string why = validate(prof.waypoint); !why.empty())
    throw std::runtime_error(posture.label() + ": " + why);

  const Params iofl("io_linearization (" + name + ")",
                    files("io_linearization.yaml", {"controller_common.yaml", "io_linearization.yaml"}), burger);
  prof.tracking_common = common(iofl);
  prof.tracking = tracking(iofl, prof.tracking_common);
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
  const Params over("planner (" + profile.name + " with overrides)", root);
  readPlanner(over, profile);
  if (const std::vector<std::string> unknown = over.unread(); !unknown.empty())
    throw std::invalid_argument("unknown planner parameter '" + unknown.front() + "'");
}

}  // namespace tb3_fsr
