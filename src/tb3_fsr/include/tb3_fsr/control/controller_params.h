// The loaders of the control core's parameter structs, one each, for the controller nodes (their private
// namespace) and the profiles of the tools (tools/profile.h): the keys of config/controller_common.yaml,
// config/posture_regulation.yaml and config/io_linearization.yaml, the robot's limits (config/burger.yaml)
// under robot/. Throw ParamError naming the parameter.
#pragma once

#include <string>

#include "tb3_fsr/common/params.h"
#include "tb3_fsr/control/path_controller.h"
#include "tb3_fsr/control/tracking_controller.h"
#include "tb3_fsr/control/waypoint_controller.h"

namespace tb3_fsr {

// Posture gains under `ns` (k1, k2, k3), defaulting to `defaults`.
PostureGains loadPostureGains(const ParamSource& src, const std::string& ns, const PostureGains& defaults);
PathControllerParams loadPathControllerParams(const ParamSource& src);
WaypointParams loadWaypointParams(const ParamSource& src);
// `limits` and `accel` bound the trajectory (validate(TrackingParams, limits, accel)).
TrackingParams loadTrackingParams(const ParamSource& src, const VelocityLimits& limits,
                                  const AccelerationLimits& accel);

}  // namespace tb3_fsr
