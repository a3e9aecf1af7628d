#include "tb3_fsr/control/trajectory.h"

#include <cmath>

#include "tb3_fsr/common/path.h"

namespace tb3_fsr {

std::string validate(const TrajectoryLimits& l) {
  for (double x : {l.max_speed, l.max_acceleration, l.max_turn_rate, l.max_turn_acceleration})
    if (!std::isfinite(x) || x <= 0.0) return "trajectory speeds and accelerations must be finite and > 0";
  return {};
}

OutputTrajectory::OutputTrajectory(const Pose2D& start, const std::vector<Pose2D>& targets, double b,
                                   const TrajectoryLimits& limits)
    : b_(b), start_(start) {
  Point2D at = position(start);
  double heading = start.theta;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Point2D to = position(targets[i]);
    if (distance(at, to) < kMinSegmentLength) continue;
    const double direction = std::atan2(to.y - at.y, to.x - at.x);
    addTurn(at, heading, direction, i, limits);
    addLine(at, to, i, limits);
    at = to;
    heading = direction;
  }
  if (!targets.empty()) addTurn(at, heading, targets.back().theta, targets.size() - 1, limits);
}

void OutputTrajectory::addLine(const Point2D& from, const Point2D& to, std::size_t target,
                               const TrajectoryLimits& limits) {
  Piece p;
  p.centre = from;
  p.heading = std::atan2(to.y - from.y, to.x - from.x);
  p.profile = TrapezoidalProfile(distance(from, to), limits.max_speed, limits.max_acceleration);
  p.start_time = duration_;
  p.target = target;
  duration_ += p.profile.duration();
  pieces_.push_back(p);
}

void OutputTrajectory::addTurn(const Point2D& centre, double from_heading, double to_heading, std::size_t target,
                               const TrajectoryLimits& limits) {
  const double sweep = angleDiff(to_heading, from_heading);
  if (std::abs(sweep) < 1e-9) return;
  Piece p;
  p.arc = true;
  p.centre = centre;
  p.heading = from_heading;
  p.sign = sweep > 0.0 ? 1.0 : -1.0;
  p.profile = TrapezoidalProfile(std::abs(sweep), limits.max_turn_rate, limits.max_turn_acceleration);
  p.start_time = duration_;
  p.target = target;
  duration_ += p.profile.duration();
  pieces_.push_back(p);
}

const OutputTrajectory::Piece& OutputTrajectory::pieceAt(double t) const {
  std::size_t i = 0;
  while (i + 1 < pieces_.size() && t >= pieces_[i + 1].start_time) ++i;
  return pieces_[i];
}

std::size_t OutputTrajectory::targetAt(double t) const { return pieces_.empty() ? 0 : pieceAt(t).target; }

TrajectorySample OutputTrajectory::sampleAt(const Piece& p, double t) const {
  const double tau = t - p.start_time;
  const double s = p.profile.position(tau), ds = p.profile.speed(tau);
  TrajectorySample out;
  if (p.arc) {
    // B on the circle of radius b around the vertex: the axle stays on the vertex and turns.
    const double angle = p.heading + p.sign * s;
    const double c = std::cos(angle), sn = std::sin(angle);
    out.axle = {p.centre.x, p.centre.y, normalizeAngle(angle)};
    out.position = {p.centre.x + b_ * c, p.centre.y + b_ * sn};
    out.velocity = {-b_ * p.sign * ds * sn, b_ * p.sign * ds * c};
  } else {
    const double c = std::cos(p.heading), sn = std::sin(p.heading);
    out.axle = {p.centre.x + s * c, p.centre.y + s * sn, p.heading};
    out.position = {out.axle.x + b_ * c, out.axle.y + b_ * sn};
    out.velocity = {ds * c, ds * sn};
  }
  return out;
}

TrajectorySample OutputTrajectory::sample(double t) const {
  if (pieces_.empty()) {
    // Nothing to drive: B stays where the start pose has it.
    TrajectorySample out;
    out.axle = start_;
    out.position = {start_.x + b_ * std::cos(start_.theta), start_.y + b_ * std::sin(start_.theta)};
    return out;
  }
  return sampleAt(pieceAt(t), t);
}

}  // namespace tb3_fsr
