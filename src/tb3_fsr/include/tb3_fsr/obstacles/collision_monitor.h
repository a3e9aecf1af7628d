// The last guard before the wheels (as Nav2's collision_monitor): every velocity command is checked against
// the latest laser returns along the arc it would drive. The footprint's free travel along that arc decides:
//   stop zone: the braking distance at the current speed under the drive's deceleration limit, plus a
//              reaction time and a margin. A return inside it: STOPPED, zero speed; the command's turn
//              still goes through once the robot stands (a disc turning on the spot sweeps nothing new), so
//              a controller that turns while it drives (I/O linearization) can turn away from a return.
//   slow-down zone: the same with a comfortable deceleration. Inside it the speed is cut (curvature kept) to
//              what still stops within the free travel at that deceleration: SLOWING (below min_speed:
//              STOPPED).
// So the robot never drives into a return, whatever planner and controller believe. Turning on the spot
// (a disc) is always allowed; without a scan for scan_timeout everything stops.
#pragma once

#include <string>
#include <vector>

#include "tb3_fsr/common/burger.h"
#include "tb3_fsr/common/kinematics.h"
#include "tb3_fsr/common/pose.h"

namespace tb3_fsr {

struct CollisionMonitorParams {
  double robot_radius = burger::kRadius;       // m, the footprint disc
  double max_decel = burger::kMaxLinearAccel;  // m/s^2, the drive's limit: sizes the stop zone
  double slow_decel = 0.5;                     // m/s^2, comfortable braking: sizes the slow-down zone
  double stop_margin = 0.05;                   // m kept between the footprint and a return
  double reaction_time = 0.1;                  // s: command period, transport and the drive's delay
  double scan_timeout = 0.5;                   // s without a scan -> stop
  double range = 2.0;                          // m: returns farther from the robot are not considered
  double min_speed = 0.01;                     // m/s: a slower limit stops (no endless creeping up to the margin)
  double at_rest = 0.02;                       // m/s: slower, a stopped robot still turns as commanded
};

// Empty when usable, else what is wrong.
std::string validate(const CollisionMonitorParams& params);

// Same numbering as tb3_fsr/SafetyStatus.
enum class SafetyState { kClear = 0, kSlowing = 1, kStopped = 2 };
const char* toString(SafetyState state);

struct SafetyDecision {
  Twist2D command;           // what goes to the robot
  SafetyState state = SafetyState::kClear;
  std::string reason;        // why it is slowing or stopped (empty when clear)
  double free_distance = 0;  // m the footprint can travel along the command before touching a return (inf: none)
  double stop_zone = 0;      // m, at the current speed
  double slow_zone = 0;      // m, at the current speed
  double speed_limit = 0;    // m/s allowed for that free travel (inf: no limit)
};

class CollisionMonitor {
 public:
  // Throws std::invalid_argument for parameters validate() refuses.
  explicit CollisionMonitor(const CollisionMonitorParams& params);

  const CollisionMonitorParams& params() const { return params_; }

  // The returns of the latest scan in a fixed frame (odom), taken at `time`: the robot's motion since then
  // moves them in its own frame.
  void setScan(std::vector<Point2D> returns, double time);
  bool hasScan() const { return have_scan_; }

  // The command for the robot standing at `pose` (the returns' frame) and driving at `speed` (measured, m/s)
  // at `time`.
  SafetyDecision filter(const Twist2D& command, const Pose2D& pose, double speed, double time) const;

  // Travel (m, along the path) of the centre of a disc of `radius` from the origin of the robot frame along
  // the arc of a command with linear velocity sign `direction` (+1 forward, -1 backward) and curvature
  // `curvature` (rad/m, omega / |v|) until it first touches one of `points` (robot frame); +inf when none is
  // met. A point inside the disc counts at 0 when it lies within 60 degrees of the way ahead, else it is left
  // beside or behind.
  static double freeTravel(const std::vector<Point2D>& points, int direction, double curvature, double radius);
  // The largest speed from which braking at `decel` after `reaction_time` stops within `distance - margin`.
  double speedLimit(double distance, double decel) const;
  // Travel until rest from `speed`: reaction, braking at `decel`, margin.
  double zone(double speed, double decel) const;

 private:
  CollisionMonitorParams params_;
  std::vector<Point2D> returns_;
  double scan_time_ = 0.0;
  bool have_scan_ = false;
};

}  // namespace tb3_fsr
