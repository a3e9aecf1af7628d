#include "tb3_sim2d/laser.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tb3_sim2d {

double LaserConfig::angleIncrement() const { return 2.0 * M_PI / beams; }

std::string validate(const LaserConfig& config) {
  if (config.beams <= 0) return "laser: beams must be positive";
  if (!(config.rate > 0.0) || !std::isfinite(config.rate)) return "laser: rate must be positive";
  if (!(config.range_min >= 0.0 && config.range_min < config.range_max) || !std::isfinite(config.range_max))
    return "laser: need 0 <= range_min < range_max (finite)";
  if (!(config.noise_stddev >= 0.0) || !std::isfinite(config.noise_stddev))
    return "laser: noise_stddev must be a finite number >= 0";
  if (!tb3_fsr::isFinite(config.mount)) return "laser: the mount pose must be finite";
  return {};
}

Laser::Laser(const LaserConfig& config)
    : config_(config), rng_(config.seed), noise_(0.0, config.noise_stddev > 0.0 ? config.noise_stddev : 1.0) {
  if (const std::string why = validate(config); !why.empty()) throw std::invalid_argument(why);
}

std::vector<float> Laser::scan(const World& world, const tb3_fsr::Pose2D& robot_pose) {
  const tb3_fsr::Pose2D origin = tb3_fsr::compose(robot_pose, config_.mount);
  const std::vector<double> hits = world.castRays({origin.x, origin.y}, origin.theta + config_.angle_min,
                                                  config_.angleIncrement(), config_.beams, config_.range_max);
  std::vector<float> ranges(hits.size());
  for (std::size_t i = 0; i < hits.size(); ++i) {
    const double hit = hits[i];
    if (!std::isfinite(hit)) {
      ranges[i] = std::numeric_limits<float>::infinity();
    } else if (hit < config_.range_min) {
      ranges[i] = -std::numeric_limits<float>::infinity();
    } else {
      const double noisy = config_.noise_stddev > 0.0 ? hit + noise_(rng_) : hit;
      ranges[i] = static_cast<float>(std::clamp(noisy, config_.range_min, config_.range_max));
    }
  }
  return ranges;
}

}  // namespace tb3_sim2d
