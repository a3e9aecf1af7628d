// Posture regulation of a unicycle in polar coordinates (seed section 3.1; Siciliano et al., "Robotics:
// Modelling, Planning and Control", section 11.6.2).
//
// With the robot pose expressed in the frame of the desired pose:
//   rho = sqrt(x^2 + y^2), gamma = atan2(y, x) - theta + pi, delta = gamma + theta   (angles in (-pi, pi])
//   v     = k1 rho cos(gamma)
//   omega = k2 gamma + k1 (sin(gamma) cos(gamma) / gamma) (gamma + k3 delta)
// The seed's text drops the factor k1 in the omega law; the book has it, and the Lyapunov argument needs it:
// with V = (rho^2 + gamma^2 + k3 delta^2) / 2 the book law gives dV/dt = -k1 rho^2 cos^2(gamma) - k2 gamma^2 <= 0.
// This is the book's law. Scaling v and omega by one common factor (the velocity limiter) scales dV/dt by that
// factor, so V stays non-increasing under the Burger's limits too.
#pragma once

#include <string>

#include "tb3_fsr/common/kinematics.h"
#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

struct PostureGains {
  double k1 = 1.0;
  double k2 = 3.0;
  double k3 = 2.0;
};

// The seed's gains ("seed mode"): slow near the goal by design, see docs in config/posture_regulation.yaml.
constexpr PostureGains kSeedPostureGains{0.2, 1.2, 0.8};

// Empty when every gain is finite and positive (the Lyapunov argument needs k1, k2, k3 > 0), else what is wrong.
std::string validate(const PostureGains& gains);

struct PolarError {
  double rho = 0.0;
  double gamma = 0.0;
  double delta = 0.0;
};

// Polar coordinates of `pose` with respect to `desired` (both in the same frame).
PolarError polarError(const Pose2D& pose, const Pose2D& desired);

// sin(gamma) cos(gamma) / gamma evaluated as sin(2 gamma) / (2 gamma), with its limit 1 at gamma = 0.
double sinCosOverGamma(double gamma);

// The book's law (unlimited command; the caller limits it).
Twist2D postureRegulationLaw(const PolarError& error, const PostureGains& gains);

// V = (rho^2 + gamma^2 + k3 delta^2) / 2.
double postureLyapunov(const PolarError& error, double k3);

}  // namespace tb3_fsr
