#include "tb3_fsr/control/trajectory.h"

#include <cmath>

namespace tb3_fsr {

std::string validate(const TrajectoryLimits& l) {
  for (double x : {l.max_speed, l.max_wheel_rim, l.max_acceleration, l.max_turn_rate, l.max_turn_acceleration})
    if (!std::isfinite(x) || x <= 0.0) return "trajectory speeds and accelerations must be finite and > 0";
  return {};
}

}  // namespace tb3_fsr
