// Wheel odometry: integrates the robot's true motion, exactly by default or with a seeded noise model in
// the spirit of amcl's differential model (alpha1..alpha4: rotation from rotation, rotation from
// translation, translation from translation, translation from rotation). The noise is a random walk whose
// variance grows with the motion, so it does not depend on the step: after 1 m straight the translation
// error has standard deviation alpha3 (m), after 1 rad of turning the heading error has alpha1 (rad).
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "tb3_fsr/common/pose.h"

namespace tb3_sim2d {

struct OdometryNoiseConfig {
  bool enabled = false;
  double alpha1 = 0.0;  // rad per sqrt(rad) turned
  double alpha2 = 0.0;  // rad per sqrt(m) travelled
  double alpha3 = 0.0;  // m per sqrt(m) travelled
  double alpha4 = 0.0;  // m per sqrt(rad) turned
  uint32_t seed = 1;
};

// Empty when valid, else what is wrong.
std::string validate(const OdometryNoiseConfig& config);

class Odometry {
 public:
  // Throws std::invalid_argument for negative or non-finite alphas.
  explicit Odometry(const OdometryNoiseConfig& config = {});

  const tb3_fsr::Pose2D& pose() const { return pose_; }

  // Adds the motion from `before` to `after` (true poses, any common frame), with noise if enabled.
  void update(const tb3_fsr::Pose2D& before, const tb3_fsr::Pose2D& after);

 private:
  OdometryNoiseConfig config_;
  tb3_fsr::Pose2D pose_;  // in the odom frame; starts at the identity
  std::mt19937 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
};

}  // namespace tb3_sim2d
