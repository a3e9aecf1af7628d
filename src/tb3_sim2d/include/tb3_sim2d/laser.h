// The LDS-01 laser: 360 beams over a full turn, 0.12-3.5 m, +inf where nothing is hit within range and
// -inf where the return is closer than range_min (REP 117), optional seeded Gaussian range noise.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "tb3_fsr/common/pose.h"
#include "tb3_sim2d/world.h"

namespace tb3_sim2d {

struct LaserConfig {
  int beams = 360;
  double angle_min = 0.0;              // rad, first beam in the laser frame
  double range_min = 0.12;             // m
  double range_max = 3.5;              // m
  double rate = 5.0;                   // Hz
  double noise_stddev = 0.0;           // m, 0: exact ranges
  uint32_t seed = 1;
  tb3_fsr::Pose2D mount{-0.032, 0.0, 0.0};  // base_scan in base_footprint (TurtleBot3 Burger URDF)

  double angleIncrement() const;  // a full turn / beams
};

// Empty when valid, else what is wrong.
std::string validate(const LaserConfig& config);

class Laser {
 public:
  // Throws std::invalid_argument for a non-positive beam count, rate or range, or range_min >= range_max.
  explicit Laser(const LaserConfig& config);

  const LaserConfig& config() const { return config_; }

  // Ranges of one scan taken with the robot at `robot_pose` (map frame).
  std::vector<float> scan(const World& world, const tb3_fsr::Pose2D& robot_pose);

 private:
  LaserConfig config_;
  std::mt19937 rng_;
  std::normal_distribution<double> noise_;
};

}  // namespace tb3_sim2d
