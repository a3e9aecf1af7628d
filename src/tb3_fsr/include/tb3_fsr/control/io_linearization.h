// Input/output feedback linearization of the unicycle (seed section 3.2).
//
// Output: point B at distance b along the sagittal axis, y = (x + b cos(theta), y + b sin(theta)).
// dy/dt = T(theta) (v, omega) with T = [cos -b sin; sin b cos] (seed eq. 3.2). Its true inverse is
// T^-1 = [cos sin; -sin/b cos/b]: the seed's printed eq. 3.3 has -b sin(theta) in the top-right entry, a typo.
// Law: u = y_d_dot + K (y_d - y), K = diag(k1, k2) > 0; (v, omega) = T^-1 u, so |omega| <= |u| / b.
#pragma once

#include <string>

#include <Eigen/Core>

#include "tb3_fsr/common/kinematics.h"
#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

struct IoLinearizationGains {
  double k1 = 2.0;  // 1/s, along map x
  double k2 = 2.0;  // 1/s, along map y
  double b = 0.08;  // m, offset of B; inside the footprint (radius 0.105 m)
};

// Empty when valid, else what is wrong.
std::string validate(const IoLinearizationGains& gains);

// Point B of `pose`.
Point2D outputPoint(const Pose2D& pose, double b);

// T(theta) of seed eq. 3.2 and its inverse.
Eigen::Matrix2d decouplingMatrix(double theta, double b);
Eigen::Matrix2d inverseDecouplingMatrix(double theta, double b);

// The law above (unlimited command; the caller limits it). `reference_velocity` is y_d_dot.
Twist2D ioLinearizationLaw(const Pose2D& pose, const Point2D& reference, const Point2D& reference_velocity,
                           const IoLinearizationGains& gains);

}  // namespace tb3_fsr
