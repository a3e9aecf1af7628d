// The controller nodes' parameter loaders: one per parameter struct of the control core, read from the private
// namespace (config/controller_common.yaml, config/posture_regulation.yaml, config/io_linearization.yaml;
// the robot's limits from config/burger.yaml under ~robot/). Throw ParamError naming the parameter.
#pragma once

#include <string>

#include <ros/node_handle.h>

#include "tb3_fsr/control/path_controller.h"
#include "tb3_fsr/control/tracking_controller.h"
#include "tb3_fsr/control/waypoint_controller.h"

namespace tb3_fsr {

// Posture gains under `ns` (k1, k2, k3), defaulting to `defaults`.
PostureGains loadPostureGains(const ros::NodeHandle& pnh, const std::string& ns, const PostureGains& defaults);
PathControllerParams loadPathControllerParams(const ros::NodeHandle& pnh);
WaypointParams loadWaypointParams(const ros::NodeHandle& pnh);
// `limits` bound the trajectory (validate(TrackingParams, limits)).
TrackingParams loadTrackingParams(const ros::NodeHandle& pnh, const VelocityLimits& limits);

}  // namespace tb3_fsr
