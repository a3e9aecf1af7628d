#include "tb3_sim2d/mover.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tb3_sim2d {

namespace {

bool finite(const Point2D& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

std::string validate(const MoverConfig& c) {
  if (!std::isfinite(c.radius) || c.radius <= 0.0) return "radius must be finite and > 0";
  if (!std::isfinite(c.speed) || c.speed <= 0.0) return "speed must be finite and > 0";
  if (!std::isfinite(c.start_delay) || c.start_delay < 0.0) return "start_delay must be finite and >= 0";
  if (c.route.size() < 2) return "route needs at least 2 points";
  for (std::size_t i = 0; i < c.route.size(); ++i) {
    if (!finite(c.route[i])) return "route point " + std::to_string(i) + " is not finite";
    if (i > 0 && tb3_fsr::distance(c.route[i - 1], c.route[i]) < 1e-9)
      return "route points " + std::to_string(i - 1) + " and " + std::to_string(i) + " coincide";
  }
  if (c.loop && tb3_fsr::distance(c.route.front(), c.route.back()) < 1e-9)
    return "a loop route must not repeat its first point at the end (it goes back to it by itself)";
  return {};
}

Mover::Mover(const MoverConfig& config, double phase) : config_(config) {
  if (const std::string why = validate(config_); !why.empty()) throw std::invalid_argument(why);
  along_.push_back(0.0);
  for (std::size_t i = 1; i < config_.route.size(); ++i)
    along_.push_back(along_.back() + tb3_fsr::distance(config_.route[i - 1], config_.route[i]));
  length_ = along_.back();
  cycle_ = config_.loop ? length_ + tb3_fsr::distance(config_.route.back(), config_.route.front()) : 2.0 * length_;
  if (!std::isfinite(phase)) throw std::invalid_argument("mover phase must be finite");
  s_ = std::fmod(phase, cycle_);
  if (s_ < 0.0) s_ += cycle_;
  position_ = positionAt(s_);
}

Point2D Mover::positionAt(double s) const {
  s = std::fmod(s, cycle_);
  if (s < 0.0) s += cycle_;
  const std::vector<Point2D>& r = config_.route;
  if (s >= length_) {
    if (config_.loop) {  // on the closing segment, back to the first point
      const double u = (s - length_) / (cycle_ - length_);
      return {r.back().x + u * (r.front().x - r.back().x), r.back().y + u * (r.front().y - r.back().y)};
    }
    s = cycle_ - s;  // on the way back
  }
  const std::size_t i =
      std::min<std::size_t>(std::upper_bound(along_.begin(), along_.end(), s) - along_.begin(), r.size() - 1);
  const double u = (s - along_[i - 1]) / (along_[i] - along_[i - 1]);
  return {r[i - 1].x + u * (r[i].x - r[i - 1].x), r[i - 1].y + u * (r[i].y - r[i - 1].y)};
}

bool Mover::advance(double time, double dt, const Point2D& keep_out, double keep_out_radius, double tolerance) {
  if (time < config_.start_delay) return false;
  const double reach = config_.radius + keep_out_radius;
  const auto clear = [&](double s) { return tb3_fsr::distance(positionAt(s), keep_out) >= reach; };
  const double step = config_.speed * dt;
  if (clear(s_ + step)) {
    s_ = std::fmod(s_ + step, cycle_);
    position_ = positionAt(s_);
    return false;
  }
  // Stop at contact: the farthest clear point of this step (a step is millimetres, far shorter than any
  // disc, so the clear part is an interval from the start).
  if (clear(s_)) {
    double lo = 0.0, hi = step;
    while (hi - lo > tolerance) {
      const double mid = 0.5 * (lo + hi);
      (clear(s_ + mid) ? lo : hi) = mid;
    }
    s_ = std::fmod(s_ + lo, cycle_);
    position_ = positionAt(s_);
  }
  return true;
}

}  // namespace tb3_sim2d
