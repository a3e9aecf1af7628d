// Velocity and acceleration limits of the Burger and the two curvature-keeping limiters shared by the
// controllers, the simulator and the closed-loop harness: |v| <= max_linear, |omega| <= max_angular,
// |v| + (d/2)|omega| <= max_wheel_rim; per step of dt, |dv| <= max_linear_accel dt, |domega| <= max_angular_accel dt.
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

// Top turn rate on the spot (v = 0): max_angular, or less where the wheel rim limit binds first.
double maxTurnRateOnTheSpot(const VelocityLimits& limits = {});

bool withinLimits(const Twist2D& twist, const VelocityLimits& limits = {}, double tolerance = 1e-9);

struct AccelerationLimits {
  double max_linear = burger::kMaxLinearAccel;    // m/s^2
  double max_angular = burger::kMaxAngularAccel;  // rad/s^2
};

// Empty when both limits are finite and > 0, else what is wrong.
std::string validate(const AccelerationLimits& limits);

// The change from `from` to `to` in dt > 0 within the acceleration limits.
bool withinAcceleration(const Twist2D& from, const Twist2D& to, double dt, const AccelerationLimits& limits = {},
                        double tolerance = 1e-9);

struct LimitedTwist {
  Twist2D twist;
  bool limited = false;  // true when the command had to be scaled
  double scale = 1.0;    // factor applied (to the command, or to its change for limitAcceleration); 1: untouched
};

// Scales v and omega by one common factor (so the curvature omega/v is kept) until every limit holds.
// A non-finite command yields zero with limited = true.
LimitedTwist limitTwist(const Twist2D& twist, const VelocityLimits& limits = {});

// The twist reached in one step of dt from `current` towards `target`: the change (dv, domega) is scaled by
// one common factor until both acceleration limits hold, as limitTwist scales the command. So the change keeps
// its direction, and a command on one arc keeps that arc's curvature while it speeds up or slows down
// (from rest, to rest, or between two speeds of the same arc). The result lies between current and target,
// so it is within any velocity limits both are within. A non-finite input yields zero with limited = true;
// dt <= 0 allows no change.
LimitedTwist limitAcceleration(const Twist2D& target, const Twist2D& current, double dt,
                               const AccelerationLimits& limits = {});

}  // namespace tb3_fsr
