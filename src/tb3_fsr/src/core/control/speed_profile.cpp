#include "tb3_fsr/control/speed_profile.h"

#include <algorithm>
#include <cmath>

namespace tb3_fsr {

namespace {
constexpr double kMaxSpacing = 0.01;  // m between grid points
constexpr int kMinPerPiece = 4;
}  // namespace

SpeedProfile::SpeedProfile(const ClothoidPath& path, const TrajectoryLimits& l, double half_wheel_separation) {
  if (path.empty()) return;
  // The grid, and per point |kappa|, the largest |dkappa/ds| and the range of sign(kappa) dkappa/ds (how fast
  // |kappa| grows) of the pieces it touches.
  std::vector<double> k, sigma, grow_max, grow_min;
  const std::vector<double> breaks = path.breaks();
  for (std::size_t j = 0; j + 1 < breaks.size(); ++j) {
    const double a = breaks[j], b = breaks[j + 1];
    const double piece_sigma = path.sharpness(0.5 * (a + b));
    const int n = std::max(kMinPerPiece, static_cast<int>(std::ceil((b - a) / kMaxSpacing)));
    for (int i = 0; i <= n; ++i) {
      const double s = i == n ? b : a + (b - a) * i / n;
      const double kappa = path.at(s).curvature;
      const double grow = (kappa >= 0.0 ? 1.0 : -1.0) * piece_sigma;
      if (i == 0 && !s_.empty()) {  // the break with the piece before: one point, bounded by both pieces
        sigma.back() = std::max(sigma.back(), std::abs(piece_sigma));
        grow_max.back() = std::max(grow_max.back(), grow);
        grow_min.back() = std::min(grow_min.back(), grow);
        continue;
      }
      s_.push_back(s);
      k.push_back(std::abs(kappa));
      sigma.push_back(std::abs(piece_sigma));
      grow_max.push_back(grow);
      grow_min.push_back(grow);
    }
  }
  const std::size_t n = s_.size();
  const double alpha = l.max_turn_acceleration;
  std::vector<double> limit(n);
  for (std::size_t i = 0; i < n; ++i) {
    double v = std::min(l.max_speed, l.max_wheel_rim / (1.0 + half_wheel_separation * k[i]));
    if (k[i] > 0.0) v = std::min(v, l.max_turn_rate / k[i]);
    if (sigma[i] > 0.0) v = std::min(v, std::sqrt(alpha / sigma[i]));
    limit[i] = v;
  }
  // Largest speed-up from point i at speed v, and largest slow-down into point i at speed v.
  auto accel = [&](std::size_t i, double v) {
    double a = l.max_acceleration;
    if (k[i] > 0.0) a = std::min(a, (alpha - grow_max[i] * v * v) / k[i]);
    return std::max(a, 0.0);
  };
  auto decel = [&](std::size_t i, double v) {
    double d = l.max_acceleration;
    if (k[i] > 0.0) d = std::min(d, (alpha + grow_min[i] * v * v) / k[i]);
    return std::max(d, 0.0);
  };
  v_.assign(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double ds = s_[i + 1] - s_[i];
    const double a = std::min(accel(i, v_[i]), accel(i + 1, v_[i]));
    v_[i + 1] = std::min(limit[i + 1], std::sqrt(v_[i] * v_[i] + 2.0 * a * ds));
  }
  v_[n - 1] = 0.0;
  for (std::size_t i = n - 1; i-- > 0;) {
    const double ds = s_[i + 1] - s_[i];
    const double d = std::min(decel(i, v_[i + 1]), decel(i + 1, v_[i + 1]));
    v_[i] = std::min(v_[i], std::sqrt(v_[i + 1] * v_[i + 1] + 2.0 * d * ds));
  }
  v_[0] = 0.0;
  t_.assign(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double sum = v_[i] + v_[i + 1];
    t_[i + 1] = t_[i] + (sum > 0.0 ? 2.0 * (s_[i + 1] - s_[i]) / sum : 0.0);
  }
}

SpeedProfile::State SpeedProfile::at(double t) const {
  if (t_.empty()) return {};
  if (t <= 0.0) return {s_.front(), 0.0};
  if (t >= t_.back()) return {s_.back(), 0.0};
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  const double ds = s_[i + 1] - s_[i];
  const double a = ds > 0.0 ? (v_[i + 1] * v_[i + 1] - v_[i] * v_[i]) / (2.0 * ds) : 0.0;
  const double tau = t - t_[i];
  return {std::min(s_[i + 1], s_[i] + v_[i] * tau + 0.5 * a * tau * tau), v_[i] + a * tau};
}

}  // namespace tb3_fsr
