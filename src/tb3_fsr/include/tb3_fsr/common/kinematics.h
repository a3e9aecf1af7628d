// Differential-drive / unicycle kinematics (seed eqs. 2.1 and 2.2).
#pragma once

#include "tb3_fsr/common/burger.h"
#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

// Unicycle input: linear velocity v (m/s) and angular velocity omega (rad/s).
struct Twist2D {
  double v = 0.0;
  double omega = 0.0;
};

// Wheel angular speeds (rad/s), right and left.
struct WheelSpeeds {
  double right = 0.0;
  double left = 0.0;
};

struct DriveGeometry {
  double wheel_radius = burger::kWheelRadius;
  double wheel_separation = burger::kWheelSeparation;
};

// Seed eq. 2.1: v = r (wR + wL) / 2, omega = r (wR - wL) / d.
Twist2D wheelsToTwist(const WheelSpeeds& wheels, const DriveGeometry& geometry = {});
// Inverse of eq. 2.1.
WheelSpeeds twistToWheels(const Twist2D& twist, const DriveGeometry& geometry = {});

// Seed eq. 2.2 integrated exactly for a constant (v, omega) over dt: an arc, or a straight line when
// omega is (numerically) zero.
Pose2D integrateArc(const Pose2D& pose, const Twist2D& twist, double dt);

bool isFinite(const Twist2D& t);

}  // namespace tb3_fsr
