#include "tb3_sim2d/odometry.h"

#include <cmath>
#include <stdexcept>

namespace tb3_sim2d {

std::string validate(const OdometryNoiseConfig& config) {
  for (double a : {config.alpha1, config.alpha2, config.alpha3, config.alpha4})
    if (!(a >= 0.0) || !std::isfinite(a)) return "odometry noise: alphas must be finite and >= 0";
  return {};
}

Odometry::Odometry(const OdometryNoiseConfig& config) : config_(config), rng_(config.seed) {
  if (const std::string why = validate(config); !why.empty()) throw std::invalid_argument(why);
}

void Odometry::update(const tb3_fsr::Pose2D& before, const tb3_fsr::Pose2D& after) {
  tb3_fsr::Pose2D delta = tb3_fsr::relative(before, after);  // the motion in the robot's frame
  if (config_.enabled) {
    const double trans = std::hypot(delta.x, delta.y);
    const double rot = std::abs(delta.theta);
    // Variances add along the path: one step of length trans contributes alpha^2 * trans.
    const double sigma_rot = std::sqrt(config_.alpha1 * config_.alpha1 * rot + config_.alpha2 * config_.alpha2 * trans);
    const double sigma_trans =
        std::sqrt(config_.alpha3 * config_.alpha3 * trans + config_.alpha4 * config_.alpha4 * rot);
    const double ux = trans > 1e-12 ? delta.x / trans : 1.0, uy = trans > 1e-12 ? delta.y / trans : 0.0;
    const double dt = sigma_trans * unit_(rng_);
    delta.x += dt * ux;
    delta.y += dt * uy;
    delta.theta += sigma_rot * unit_(rng_);
  }
  pose_ = tb3_fsr::compose(pose_, delta);
}

}  // namespace tb3_sim2d
