#include "tb3_fsr/control/continuous_trajectory.h"

#include <algorithm>
#include <cmath>

#include "tb3_fsr/common/path.h"

namespace tb3_fsr {

namespace {
// Heading differences below this need no turn on the spot (B starts within b * 1e-9 m of its reference).
constexpr double kMinTurn = 1e-9;
}  // namespace

ContinuousTrajectory::ContinuousTrajectory(const Pose2D& start, const std::vector<Pose2D>& targets, double b,
                                           const TrajectoryLimits& limits, double half_wheel_separation,
                                           const BlendParams& blend, const SegmentCheck& check)
    : b_(b), start_(start), route_(blendRoute(routeFrom(start, targets), blend, check)) {
  double heading = start.theta;
  for (std::size_t i = 0; i < route_.sections.size(); ++i) {
    const ClothoidPath& path = route_.sections[i];
    profiles_.emplace_back(path, limits, half_wheel_separation);
    addTurn(path.start().position, heading, path.start().heading, path.targetAt(0.0), limits);
    Piece p;
    p.start_time = duration_;
    p.duration = profiles_.back().duration();
    p.section = static_cast<int>(i);
    pieces_.push_back(p);
    duration_ += p.duration;
    heading = path.end().heading;
  }
}

void ContinuousTrajectory::addTurn(const Point2D& at, double from, double to, std::size_t target,
                                   const TrajectoryLimits& limits) {
  const double sweep = angleDiff(to, from);
  if (std::abs(sweep) < kMinTurn) return;
  Piece p;
  p.start_time = duration_;
  p.centre = at;
  p.heading = from;
  p.sign = sweep > 0.0 ? 1.0 : -1.0;
  p.turn = TrapezoidalProfile(std::abs(sweep), limits.max_turn_rate, limits.max_turn_acceleration);
  p.duration = p.turn.duration();
  p.target = target;
  pieces_.push_back(p);
  duration_ += p.duration;
}

const ContinuousTrajectory::Piece& ContinuousTrajectory::pieceAt(double t) const {
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                                   [](double value, const Piece& p) { return value < p.start_time; });
  return it == pieces_.begin() ? pieces_.front() : *(it - 1);
}

TrajectorySample ContinuousTrajectory::sampleAt(const Piece& p, double tau) const {
  TrajectorySample out;
  if (p.section < 0) {
    // B on the circle of radius b around the axle, which turns on the spot.
    const double angle = p.heading + p.sign * p.turn.position(tau), rate = p.sign * p.turn.speed(tau);
    const double c = std::cos(angle), s = std::sin(angle);
    out.axle = {p.centre.x, p.centre.y, normalizeAngle(angle)};
    out.position = {p.centre.x + b_ * c, p.centre.y + b_ * s};
    out.velocity = {-b_ * rate * s, b_ * rate * c};
    return out;
  }
  const SpeedProfile::State state = profiles_[p.section].at(tau);
  const PathPoint q = route_.sections[p.section].at(state.s);
  const double c = std::cos(q.heading), s = std::sin(q.heading);
  out.axle = {q.position.x, q.position.y, normalizeAngle(q.heading)};
  out.position = {q.position.x + b_ * c, q.position.y + b_ * s};
  out.velocity = {state.v * (c - b_ * q.curvature * s), state.v * (s + b_ * q.curvature * c)};
  return out;
}

TrajectorySample ContinuousTrajectory::sample(double t) const {
  if (pieces_.empty()) {
    // Nothing to drive: B stays where the start pose has it.
    TrajectorySample out;
    out.axle = start_;
    out.position = {start_.x + b_ * std::cos(start_.theta), start_.y + b_ * std::sin(start_.theta)};
    return out;
  }
  const Piece& p = pieceAt(t);
  // From the end on, the last piece's own end (the sum of the durations rounds): at rest there.
  return sampleAt(p, t >= duration_ ? p.duration : t - p.start_time);
}

std::size_t ContinuousTrajectory::targetAt(double t) const {
  if (pieces_.empty()) return 0;
  const Piece& p = pieceAt(t);
  if (p.section < 0) return p.target;
  const double tau = t >= duration_ ? p.duration : t - p.start_time;
  return route_.sections[p.section].targetAt(profiles_[p.section].at(tau).s);
}

}  // namespace tb3_fsr
