#include "tb3_fsr/control/trajectory.h"

#include <cmath>

namespace tb3_fsr {

bool isValid(const TrajectoryLimits& l) {
  const double v[] = {l.max_speed, l.max_wheel_rim, l.max_acceleration, l.max_turn_rate, l.max_turn_acceleration};
  for (double x : v)
    if (!std::isfinite(x) || x <= 0.0) return false;
  return true;
}

}  // namespace tb3_fsr
