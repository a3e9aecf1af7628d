// The localizer node's parameter loaders (config/localizer.yaml, private namespace). Throw ParamError naming the
// parameter.
#pragma once

#include <optional>

#include <ros/node_handle.h>

#include "tb3_fsr/localization/localizer.h"

namespace tb3_fsr {

LocalizerParams loadLocalizerParams(const ros::NodeHandle& pnh);
// ~initial_pose as [x, y, yaw] (map frame), or nothing when it is not set.
std::optional<Pose2D> loadInitialPose(const ros::NodeHandle& pnh);

}  // namespace tb3_fsr
