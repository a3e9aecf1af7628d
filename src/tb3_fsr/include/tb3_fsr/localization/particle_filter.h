// A likelihood-field particle filter as amcl runs it (Thrun, Burgard and Fox, Probabilistic Robotics, ch. 5
// and 6): particles moved by the odometry motion model with the alphas, weighted by the likelihood field of the
// static map (a Gaussian in the distance to the nearest surface mixed with uniform noise), resampled with low
// variance when the effective sample size drops. The baseline the scan matcher is measured against
// (bench_localization_methods); the node runs the Localizer.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tb3_fsr/common/pose.h"
#include "tb3_fsr/localization/distance_field.h"
#include "tb3_fsr/localization/localizer.h"

namespace tb3_fsr {

struct ParticleFilterParams {
  int particles = 500;
  int max_beams = 60;          // returns weighted per scan (amcl's default is 30)
  double sigma_hit = 0.05;     // m, amcl's laser_sigma_hit (its default 0.2 suits coarser maps)
  double z_hit = 0.95;         // amcl's laser_z_hit ...
  double z_rand = 0.05;        // ... and laser_z_rand
  double range_max = 3.5;      // m, of the uniform part
  double resample_ratio = 0.5; // resample when the effective sample size falls below this share of particles
  OdometryNoise odometry;      // per sqrt(m) and sqrt(rad) as the Localizer's (not amcl's per-metre alphas)
  uint32_t seed = 1;
};

// An empty string when the parameters are valid, else what is wrong.
std::string validate(const ParticleFilterParams& params);

class ParticleFilter {
 public:
  // Throws std::invalid_argument for invalid parameters or an empty field.
  ParticleFilter(const DistanceField& field, const ParticleFilterParams& params);

  // Particles drawn around `pose` with the standard deviations given, odometry reading `odom`.
  void seed(const Pose2D& pose, double stddev_xy, double stddev_yaw, const Pose2D& odom);
  // Moves the particles by the odometry since the last call, then weighs them with `points` (robot frame).
  void update(const Pose2D& odom, const std::vector<Point2D>& points);

  // Weighted mean (circular in heading) and covariance of the particles.
  Pose2D mean() const;
  Eigen::Matrix3d covariance() const;
  int resamplings() const { return resamplings_; }

 private:
  void resample();

  const DistanceField& field_;
  ParticleFilterParams params_;
  std::mt19937_64 rng_;
  std::vector<Pose2D> particles_;
  std::vector<double> weights_;  // normalised
  Pose2D odom_;
  int resamplings_ = 0;
};

}  // namespace tb3_fsr
