// Velocity limits of the Burger and the curvature-keeping limiter shared by the controllers and the
// simulator: |v| <= max_linear, |omega| <= max_angular, |v| + (d/2)|omega| <= max_wheel_rim.
#pragma once

#include <string>

#include "tb3_fsr/common/burger.h"
#include "tb3_fsr/common/kinematics.h"

namespace tb3_fsr {

struct VelocityLimits {
  double max_linear = burger::kMaxLinear;
  double max_angular = burger::kMaxAngular;
  double max_wheel_rim = burger::kMaxWheelRim;
  double half_wheel_separation = burger::kWheelSeparation / 2.0;
};

// Empty when every limit is finite and > 0, else what is wrong.
std::string validate(const VelocityLimits& limits);

// Largest rim speed of the two wheels for a command: |v| + (d/2)|omega|.
double wheelRimSpeed(const Twist2D& twist, const VelocityLimits& limits = {});

bool withinLimits(const Twist2D& twist, const VelocityLimits& limits = {}, double tolerance = 1e-9);

struct LimitedTwist {
  Twist2D twist;
  bool limited = false;  // true when the command had to be scaled
  double scale = 1.0;    // factor applied to both v and omega (1 when within limits)
};

// Scales v and omega by one common factor (so the curvature omega/v is kept) until every limit holds.
// A non-finite command yields zero with limited = true.
LimitedTwist limitTwist(const Twist2D& twist, const VelocityLimits& limits = {});

}  // namespace tb3_fsr
