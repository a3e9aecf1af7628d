// A configuration profile (issue 15: `default`, or `report`, the seed's own) for the tools that run without a
// ROS master: plan, drive_plan, bench_controllers (and compare_connections through them). They read the YAML
// files the launch files load into the nodes, in the same order, with the same keys:
//   planner:     config/planner.yaml, then config/profiles/<name>/planner.yaml
//   controllers: config/burger.yaml (under robot/), config/controller_common.yaml, config/<node>.yaml
//                (posture_regulation, io_linearization), then config/profiles/<name>/<node>.yaml
// Profile `default` has no overlay; any other name needs its folder config/profiles/<name>/. The values go
// through the nodes' own loaders (control/controller_params.h, planning/planner_params.h).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tb3_fsr/control/tracking_controller.h"
#include "tb3_fsr/control/waypoint_controller.h"
#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/planning/planner_factory.h"

namespace tb3_fsr {

struct Profile {
  std::string name;
  std::string planner_name = "birrt";
  PlannerConfig planner;
  CostmapParams costmap;
  PathControllerParams posture_common;   // what the posture_regulation node runs with
  WaypointParams waypoint;
  PathControllerParams tracking_common;  // what the io_linearization node runs with
  TrackingParams tracking;
};

// The source tree's config/ folder.
std::string defaultConfigDir();

// Throws std::runtime_error naming the file for a missing profile or an unreadable file, ParamError naming the
// key for an invalid value.
Profile loadProfile(const std::string& name, const std::string& config_dir = defaultConfigDir());

// The planner's parameters by their keys in config/planner.yaml (planner, seed, connections, ...; not the
// costmap's), each a YAML scalar ("8", "0.5", "true"), over the profile's, read and validated as loadProfile
// reads that file. Throws std::invalid_argument for a key that is no planner parameter, ParamError (an
// std::invalid_argument) naming the key for a value of the wrong type or an invalid configuration.
void overridePlannerParams(Profile& profile, const std::vector<std::pair<std::string, std::string>>& values);

// "posture" or "iofl" with the profile's parameters; throws std::invalid_argument for another name. With a
// costmap (which must outlive the controller) the tracking controller's corner blends are checked against it,
// as the node checks them against /costmap.
std::unique_ptr<PathController> makeController(const Profile& profile, const std::string& controller,
                                               const Costmap* clearance = nullptr);

}  // namespace tb3_fsr
