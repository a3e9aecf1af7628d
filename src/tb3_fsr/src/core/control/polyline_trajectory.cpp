#include "tb3_fsr/control/polyline_trajectory.h"

#include <algorithm>
#include <cmath>

#include "tb3_fsr/common/path.h"

namespace tb3_fsr {

PolylineTrajectory::PolylineTrajectory(const Pose2D& start, const std::vector<Pose2D>& targets, double speed)
    : start_(start), speed_(speed) {
  Point2D at = position(start);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Point2D to = position(targets[i]);
    const double length = distance(at, to);
    if (length < kMinSegmentLength) continue;
    segments_.push_back({at, std::atan2(to.y - at.y, to.x - at.x), length, duration_, i});
    duration_ += length / speed_;
    at = to;
  }
}

const PolylineTrajectory::Segment& PolylineTrajectory::segmentAt(double t) const {
  const auto it = std::upper_bound(segments_.begin(), segments_.end(), t,
                                   [](double value, const Segment& s) { return value < s.start_time; });
  return it == segments_.begin() ? segments_.front() : *(it - 1);
}

TrajectorySample PolylineTrajectory::sample(double t) const {
  TrajectorySample out;
  if (segments_.empty()) {
    out.position = position(start_);
    out.axle = start_;
    return out;
  }
  const Segment& g = segmentAt(t);
  const bool moving = t < duration_;
  const double s = moving ? std::clamp((t - g.start_time) * speed_, 0.0, g.length) : g.length;
  const double c = std::cos(g.heading), sn = std::sin(g.heading);
  out.position = {g.from.x + s * c, g.from.y + s * sn};
  out.velocity = moving ? Point2D{speed_ * c, speed_ * sn} : Point2D{0.0, 0.0};
  out.axle = {out.position.x, out.position.y, g.heading};
  return out;
}

std::size_t PolylineTrajectory::targetAt(double t) const { return segments_.empty() ? 0 : segmentAt(t).target; }

}  // namespace tb3_fsr
