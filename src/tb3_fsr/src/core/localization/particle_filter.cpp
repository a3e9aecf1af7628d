#include "tb3_fsr/localization/particle_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tb3_fsr/common/random.h"
#include "tb3_fsr/localization/range_scan.h"

namespace tb3_fsr {

std::string validate(const ParticleFilterParams& p) {
  const auto positive = [](double x) { return x > 0.0 && std::isfinite(x); };
  if (p.particles < 1) return "particles must be >= 1";
  if (p.max_beams < 1) return "max_beams must be >= 1";
  if (!positive(p.sigma_hit)) return "sigma_hit must be positive";
  if (!(p.z_hit >= 0.0 && p.z_rand >= 0.0 && p.z_hit + p.z_rand > 0.0)) return "z_hit and z_rand must be >= 0";
  if (!positive(p.range_max)) return "range_max must be positive";
  if (!(p.resample_ratio > 0.0 && p.resample_ratio <= 1.0)) return "resample_ratio must be in (0, 1]";
  const OdometryNoise& a = p.odometry;
  for (double alpha : {a.alpha1, a.alpha2, a.alpha3, a.alpha4})
    if (!(alpha >= 0.0) || !std::isfinite(alpha)) return "odometry alphas must be finite and >= 0";
  return {};
}

ParticleFilter::ParticleFilter(const DistanceField& field, const ParticleFilterParams& params)
    : field_(field), params_(params), rng_(params.seed) {
  const std::string error = validate(params_);
  if (!error.empty()) throw std::invalid_argument("particle filter: " + error);
  if (field_.empty()) throw std::invalid_argument("particle filter: no map");
}

void ParticleFilter::seed(const Pose2D& pose, double stddev_xy, double stddev_yaw, const Pose2D& odom) {
  std::normal_distribution<double> unit(0.0, 1.0);
  particles_.resize(params_.particles);
  for (Pose2D& p : particles_)
    p = {pose.x + stddev_xy * unit(rng_), pose.y + stddev_xy * unit(rng_),
         normalizeAngle(pose.theta + stddev_yaw * unit(rng_))};
  weights_.assign(particles_.size(), 1.0 / particles_.size());
  odom_ = odom;
}

void ParticleFilter::update(const Pose2D& odom, const std::vector<Point2D>& points) {
  // Motion: each particle takes the odometry's step in its own frame, with the noise it implies.
  const Pose2D delta = relative(odom_, odom);
  odom_ = odom;
  const double trans = std::hypot(delta.x, delta.y), rot = std::abs(delta.theta);
  const OdometryNoise& a = params_.odometry;
  const double sigma_rot = std::sqrt(a.alpha1 * a.alpha1 * rot + a.alpha2 * a.alpha2 * trans);
  const double sigma_trans = std::sqrt(a.alpha3 * a.alpha3 * trans + a.alpha4 * a.alpha4 * rot);
  std::normal_distribution<double> unit(0.0, 1.0);
  for (Pose2D& p : particles_) {
    const Pose2D noisy{delta.x + sigma_trans * unit(rng_), delta.y + sigma_trans * unit(rng_),
                       delta.theta + sigma_rot * unit(rng_)};
    p = compose(p, noisy);
  }
  if (points.empty()) return;

  // Measurement: the likelihood field, in logs (a product over beams underflows).
  const std::vector<Point2D> beams = thinned(points, params_.max_beams);
  const double inv_2s2 = 1.0 / (2.0 * params_.sigma_hit * params_.sigma_hit);
  const double uniform = params_.z_rand / params_.range_max;
  std::vector<double> log_w(particles_.size());
  double best = -INFINITY;
  for (size_t i = 0; i < particles_.size(); ++i) {
    const Pose2D& p = particles_[i];
    const double c = std::cos(p.theta), s = std::sin(p.theta);
    double lw = std::log(weights_[i]);
    for (const Point2D& b : beams) {
      const double d = field_.nearest(p.x + c * b.x - s * b.y, p.y + s * b.x + c * b.y);
      lw += std::log(params_.z_hit * std::exp(-d * d * inv_2s2) + uniform);
    }
    log_w[i] = lw;
    best = std::max(best, lw);
  }
  double sum = 0.0;
  for (size_t i = 0; i < particles_.size(); ++i) sum += (weights_[i] = std::exp(log_w[i] - best));
  double sum_sq = 0.0;
  for (double& w : weights_) {
    w /= sum;
    sum_sq += w * w;
  }
  if (1.0 / sum_sq < params_.resample_ratio * particles_.size()) resample();
}

void ParticleFilter::resample() {
  // Low variance: one random offset, then evenly spaced pointers through the cumulative weights.
  const size_t n = particles_.size();
  std::vector<Pose2D> drawn;
  drawn.reserve(n);
  const double step = 1.0 / n;
  double pointer = uniform(rng_, 0.0, step);
  double cumulative = weights_[0];
  size_t i = 0;
  for (size_t k = 0; k < n; ++k, pointer += step) {
    while (pointer > cumulative && i + 1 < n) cumulative += weights_[++i];
    drawn.push_back(particles_[i]);
  }
  particles_ = std::move(drawn);
  weights_.assign(n, step);
  ++resamplings_;
}

Pose2D ParticleFilter::mean() const {
  double x = 0.0, y = 0.0, c = 0.0, s = 0.0;
  for (size_t i = 0; i < particles_.size(); ++i) {
    x += weights_[i] * particles_[i].x;
    y += weights_[i] * particles_[i].y;
    c += weights_[i] * std::cos(particles_[i].theta);
    s += weights_[i] * std::sin(particles_[i].theta);
  }
  return {x, y, std::atan2(s, c)};
}

Eigen::Matrix3d ParticleFilter::covariance() const {
  const Pose2D m = mean();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < particles_.size(); ++i) {
    const Eigen::Vector3d e(particles_[i].x - m.x, particles_[i].y - m.y, angleDiff(particles_[i].theta, m.theta));
    cov += weights_[i] * e * e.transpose();
  }
  return cov;
}

}  // namespace tb3_fsr
