// Trajectory generation for the tracking controller: y_d(t), y_d_dot(t) of point B.
//
// Time law (documented choice): the robot drives the plan's sparse vertices the way /plan intends (arrive
// heading along the segment, turn on the spot towards the next). Point B, b ahead of the wheel axle, therefore
// runs along each segment shifted forward by b, and at each vertex (and at the start and the goal) along an
// arc of radius b around the vertex, from the arriving to the leaving direction: tracking that arc exactly is
// a turn on the spot (v = 0, omega = speed / b). Every piece has its own rest-to-rest trapezoidal profile:
// lines with max_speed / max_acceleration, arcs with max_turn_rate / max_turn_acceleration in rad/s, so B's
// speed is at most max(max_speed, b max_turn_rate) and omega at most max_turn_rate on the arcs. B's velocity
// changes direction by 90 degrees where a line meets an arc, which is why each piece starts and ends at rest.
// The trajectory starts at the current position of B and ends at B of the goal pose, so the axle ends on the
// goal and posture regulation only removes the residual error.
#pragma once

#include <string>
#include <vector>

#include "tb3_fsr/common/pose.h"
#include "tb3_fsr/control/trapezoidal_profile.h"

namespace tb3_fsr {

struct TrajectoryLimits {
  double max_speed = 0.20;              // m/s of B on lines (leaves room for feedback under 0.22)
  double max_acceleration = 0.5;        // m/s^2
  double max_turn_rate = 2.5;           // rad/s on arcs (leaves room for feedback under 2.84)
  double max_turn_acceleration = 6.0;   // rad/s^2
};

// Empty when valid, else what is wrong.
std::string validate(const TrajectoryLimits& limits);

struct TrajectorySample {
  Point2D position;   // y_d
  Point2D velocity;   // y_d_dot, m/s
  Pose2D axle;        // the wheel-axle pose that has B at y_d: the desired pose of the robot
};

class OutputTrajectory {
 public:
  // From the robot's `start` pose through `targets` (the plan without its start pose); the last target's yaw
  // is the goal yaw. b > 0 is the offset of point B.
  OutputTrajectory(const Pose2D& start, const std::vector<Pose2D>& targets, double b,
                   const TrajectoryLimits& limits);

  double duration() const { return duration_; }
  TrajectorySample sample(double t) const;
  // Number of pieces (lines and arcs with non-zero extent).
  std::size_t pieceCount() const { return pieces_.size(); }
  // Index (in `targets`) of the target the piece running at time t leads to.
  std::size_t targetAt(double t) const;

 private:
  struct Piece {
    bool arc = false;
    Point2D centre;       // arc: the vertex the robot turns on; line: start of the axle's segment
    double heading = 0.0; // arc: start angle; line: direction of the segment
    double sign = 1.0;    // arc: direction of rotation
    TrapezoidalProfile profile;
    double start_time = 0.0;
    std::size_t target = 0;
  };
  void addLine(const Point2D& from, const Point2D& to, std::size_t target, const TrajectoryLimits& limits);
  void addTurn(const Point2D& centre, double from_heading, double to_heading, std::size_t target,
               const TrajectoryLimits& limits);
  const Piece& pieceAt(double t) const;
  TrajectorySample sampleAt(const Piece& piece, double t) const;

  double b_;
  Pose2D start_;
  std::vector<Piece> pieces_;
  double duration_ = 0.0;
};

}  // namespace tb3_fsr
