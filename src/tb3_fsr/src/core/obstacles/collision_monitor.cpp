#include "tb3_fsr/obstacles/collision_monitor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace tb3_fsr {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kStraight = 1e-6;  // rad/m: below this curvature the arc is a line

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

// Travel along the straight line +x until a disc of `radius` centred on it touches p (outside the disc now).
double lineTravel(const Point2D& p, double radius) {
  if (std::abs(p.y) >= radius || p.x <= 0.0) return kInf;
  return p.x - std::sqrt(radius * radius - p.y * p.y);
}

// Travel along the arc of curvature k > 0 (centre of turn (0, 1/k), counter-clockwise from the origin) until the
// disc touches p (outside the disc now).
double arcTravel(const Point2D& p, double k, double radius) {
  const double R = 1.0 / k;
  const double rho = std::hypot(p.x, p.y - R);
  if (std::abs(rho - R) >= radius) return kInf;  // the disc sweeps the annulus R +- radius only
  const double cos_half = std::clamp((R * R + rho * rho - radius * radius) / (2.0 * R * rho), -1.0, 1.0);
  const double half = std::acos(cos_half);
  // Angles about the centre of turn: the robot starts at -pi/2 and turns counter-clockwise.
  double to_point = std::atan2(p.y - R, p.x) + M_PI / 2.0;
  to_point = std::fmod(to_point + 2.0 * M_PI, 2.0 * M_PI);
  const double entry = std::max(0.0, to_point - half);
  return R * entry;
}

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char text[160];
  std::snprintf(text, sizeof text, fmt, a, b, c);
  return text;
}

}  // namespace

std::string validate(const CollisionMonitorParams& p) {
  if (!positive(p.robot_radius)) return "robot_radius must be finite and > 0";
  if (!positive(p.max_decel)) return "max_decel must be finite and > 0";
  if (!positive(p.slow_decel) || p.slow_decel > p.max_decel) return "slow_decel must be finite, > 0 and <= max_decel";
  if (!(std::isfinite(p.stop_margin) && p.stop_margin >= 0.0)) return "stop_margin must be finite and >= 0";
  if (!(std::isfinite(p.reaction_time) && p.reaction_time >= 0.0)) return "reaction_time must be finite and >= 0";
  if (!positive(p.scan_timeout)) return "scan_timeout must be finite and > 0";
  if (!positive(p.range)) return "range must be finite and > 0";
  if (!(std::isfinite(p.min_speed) && p.min_speed >= 0.0)) return "min_speed must be finite and >= 0";
  if (!(std::isfinite(p.at_rest) && p.at_rest >= 0.0)) return "at_rest must be finite and >= 0";
  return {};
}

const char* toString(SafetyState s) {
  switch (s) {
    case SafetyState::kClear: return "CLEAR";
    case SafetyState::kSlowing: return "SLOWING";
    case SafetyState::kStopped: return "STOPPED";
  }
  return "UNKNOWN";
}

CollisionMonitor::CollisionMonitor(const CollisionMonitorParams& params) : params_(params) {
  if (const std::string why = validate(params); !why.empty()) throw std::invalid_argument("collision monitor: " + why);
}

void CollisionMonitor::setScan(std::vector<Point2D> returns, double time) {
  returns_ = std::move(returns);
  scan_time_ = time;
  have_scan_ = true;
}

double CollisionMonitor::freeTravel(const std::vector<Point2D>& points, int direction, double curvature,
                                    double radius) {
  double best = kInf;
  // Backwards, the path is the forward one of the same curvature turned by half a turn about the start; a
  // right turn is the mirror image of a left one.
  const double flip = direction < 0 ? -1.0 : 1.0;
  const double mirror = curvature < 0.0 ? -1.0 : 1.0;
  const double k = std::abs(curvature);
  for (const Point2D& q : points) {
    const Point2D p{flip * q.x, flip * q.y * mirror};
    if (p.x * p.x + p.y * p.y < radius * radius) {
      // Touching: driving into it when it lies within 60 degrees of the way ahead; beside or behind, the robot
      // slides along it or drives away (stepping aside from a person who walked into it).
      if (p.x > 0.5 * std::hypot(p.x, p.y)) return 0.0;
      continue;
    }
    best = std::min(best, k < kStraight ? lineTravel(p, radius) : arcTravel(p, k, radius));
  }
  return best;
}

double CollisionMonitor::speedLimit(double distance, double decel) const {
  const double room = distance - params_.stop_margin;
  if (!(room > 0.0)) return 0.0;
  if (std::isinf(room)) return kInf;
  const double t = params_.reaction_time;
  return decel * (-t + std::sqrt(t * t + 2.0 * room / decel));
}

double CollisionMonitor::zone(double speed, double decel) const {
  return speed * params_.reaction_time + speed * speed / (2.0 * decel) + params_.stop_margin;
}

SafetyDecision CollisionMonitor::filter(const Twist2D& command, const Pose2D& pose, double speed, double time) const {
  SafetyDecision d;
  speed = std::abs(speed);
  d.stop_zone = zone(speed, params_.max_decel);
  d.slow_zone = zone(speed, params_.slow_decel);
  d.free_distance = kInf;
  d.speed_limit = kInf;
  if (!have_scan_ || time - scan_time_ > params_.scan_timeout) {
    d.state = SafetyState::kStopped;
    d.reason = have_scan_ ? format("no scan for %.2f s", time - scan_time_) : "no scan yet";
    d.speed_limit = 0.0;
    return d;
  }
  d.command = command;
  if (command.v == 0.0) return d;  // turning on the spot sweeps nothing new
  const Pose2D to_robot = inverse(pose);
  std::vector<Point2D> near;
  near.reserve(returns_.size());
  for (const Point2D& p : returns_) {
    const Pose2D q = compose(to_robot, Pose2D{p.x, p.y, 0.0});
    if (q.x * q.x + q.y * q.y <= params_.range * params_.range) near.push_back({q.x, q.y});
  }
  const int direction = command.v > 0.0 ? 1 : -1;
  d.free_distance = freeTravel(near, direction, command.omega / std::abs(command.v), params_.robot_radius);
  const char* way = direction > 0 ? "ahead" : "behind";
  d.speed_limit = speedLimit(d.free_distance, params_.slow_decel);
  if (d.free_distance <= d.stop_zone || d.speed_limit < params_.min_speed) {
    d.state = SafetyState::kStopped;
    // Braking, the turn waits too: the arc the robot brakes along stays the one checked.
    d.command = {0.0, speed <= params_.at_rest ? command.omega : 0.0};
    d.speed_limit = 0.0;
    d.reason = format("laser return %.3f m ", d.free_distance) + way +
               format(", within the stop zone (%.3f m at %.2f m/s)", std::max(d.stop_zone, zone(params_.min_speed, params_.slow_decel)), speed);
    return d;
  }
  if (std::abs(command.v) > d.speed_limit) {
    const double scale = d.speed_limit / std::abs(command.v);
    d.command = {command.v * scale, command.omega * scale};
    d.state = SafetyState::kSlowing;
    d.reason = format("laser return %.3f m ", d.free_distance) + way +
               format(", within the slow-down zone: %.3f m/s allowed", d.speed_limit);
  }
  return d;
}

}  // namespace tb3_fsr
