// Trapezoidal profiles and the trajectory of point B: continuity, y_d_dot = d y_d / dt, speed limits, the
// axle on the route, start at B of the start pose and end at B of the goal pose.
#include <gtest/gtest.h>

#include <cmath>

#include "tb3_fsr/common/path.h"
#include "tb3_fsr/control/trajectory.h"

using namespace tb3_fsr;

TEST(TrapezoidalProfile, TrapezoidAndTriangle) {
  const TrapezoidalProfile p(1.0, 0.2, 0.5);  // ramps 0.4 s over 0.04 m each, cruise 0.92 m / 0.2 m/s
  EXPECT_NEAR(p.duration(), 0.4 + 4.6 + 0.4, 1e-12);
  EXPECT_NEAR(p.position(p.duration()), 1.0, 1e-12);
  EXPECT_NEAR(p.position(0.4), 0.04, 1e-12);
  EXPECT_NEAR(p.speed(2.0), 0.2, 1e-12);
  EXPECT_EQ(p.speed(0.0), 0.0);
  EXPECT_EQ(p.speed(p.duration()), 0.0);
  const TrapezoidalProfile tri(0.02, 0.2, 0.5);  // too short to cruise: peak sqrt(d a) = 0.1 m/s
  EXPECT_NEAR(tri.duration(), 2.0 * 0.1 / 0.5, 1e-12);
  EXPECT_NEAR(tri.position(tri.duration() / 2), 0.01, 1e-12);
  // Speed is the derivative of position everywhere.
  for (const TrapezoidalProfile* q : {&p, &tri}) {
    for (double t = 0.001; t < q->duration(); t += 0.0137) {
      const double h = 1e-6;
      EXPECT_NEAR((q->position(t + h) - q->position(t - h)) / (2 * h), q->speed(t), 1e-5) << t;
    }
  }
  const TrapezoidalProfile zero(0.0, 0.2, 0.5);
  EXPECT_EQ(zero.duration(), 0.0);
}

TEST(OutputTrajectory, StartsAtBAndEndsAtBOfTheGoal) {
  const double b = 0.08;
  const Pose2D start{0.0, 0.0, M_PI};  // facing away: the first piece is a turn on the spot
  const std::vector<Pose2D> targets{{2.0, 0.0, 0.0}, {2.0, 1.5, -M_PI / 2}};
  const OutputTrajectory traj(start, targets, b, TrajectoryLimits{});
  const TrajectorySample first = traj.sample(0.0);
  EXPECT_NEAR(first.position.x, -b, 1e-12);
  EXPECT_NEAR(first.position.y, 0.0, 1e-12);
  const TrajectorySample last = traj.sample(traj.duration());
  EXPECT_NEAR(last.position.x, 2.0 + b * std::cos(-M_PI / 2), 1e-9);
  EXPECT_NEAR(last.position.y, 1.5 + b * std::sin(-M_PI / 2), 1e-9);
  EXPECT_NEAR(last.axle.theta, -M_PI / 2, 1e-9);
  EXPECT_EQ(last.velocity.x, 0.0);
  EXPECT_EQ(last.velocity.y, 0.0);
  // Turn at the start (180 deg), line, turn at the corner (90 deg), line, turn to the goal yaw (180 deg).
  EXPECT_EQ(traj.pieceCount(), 5u);
  EXPECT_EQ(traj.targetAt(0.0), 0u);
  EXPECT_EQ(traj.targetAt(traj.duration()), 1u);
}

TEST(OutputTrajectory, ContinuousWithinLimitsAndAxleOnTheRoute) {
  const double b = 0.08;
  const TrajectoryLimits limits;
  const Pose2D start{0.0, 0.0, 0.3};
  const std::vector<Pose2D> targets{{1.5, 0.0, 0.0}, {2.5, 1.2, 0.876}, {4.0, 1.2, 0.0}, {4.0, 0.2, 2.0}};
  const OutputTrajectory traj(start, targets, b, limits);
  const std::vector<Point2D> route = routeFrom(start, targets);
  const double vmax = std::max(limits.max_speed, b * limits.max_turn_rate);
  const double dt = 0.001;
  TrajectorySample prev = traj.sample(0.0);
  for (double t = dt; t <= traj.duration(); t += dt) {
    const TrajectorySample s = traj.sample(t);
    // No jumps, and the velocity is the derivative of the position.
    EXPECT_LE(distance(prev.position, s.position), vmax * dt + 1e-9) << t;
    const TrajectorySample ahead = traj.sample(t + 1e-7), behind = traj.sample(t - 1e-7);
    EXPECT_NEAR((ahead.position.x - behind.position.x) / 2e-7, s.velocity.x, 2e-3) << t;
    EXPECT_NEAR((ahead.position.y - behind.position.y) / 2e-7, s.velocity.y, 2e-3) << t;
    EXPECT_LE(std::hypot(s.velocity.x, s.velocity.y), vmax + 1e-9);
    // B is b ahead of the desired axle pose, and that axle is on the route.
    EXPECT_NEAR(s.position.x, s.axle.x + b * std::cos(s.axle.theta), 1e-9);
    EXPECT_NEAR(s.position.y, s.axle.y + b * std::sin(s.axle.theta), 1e-9);
    EXPECT_LE(distanceToPolyline(position(s.axle), route), 1e-9) << t;
    prev = s;
  }
}

TEST(OutputTrajectory, DegenerateRoutes) {
  // A one-pose plan at the robot's position: only the turn to the goal yaw.
  const OutputTrajectory turn({1.0, 1.0, 0.0}, {{1.0, 1.0, M_PI / 2}}, 0.08, TrajectoryLimits{});
  EXPECT_EQ(turn.pieceCount(), 1u);
  EXPECT_NEAR(turn.sample(turn.duration()).axle.theta, M_PI / 2, 1e-9);
  // Nothing to do: B stays put.
  const OutputTrajectory none({1.0, 1.0, 0.0}, {{1.0, 1.0, 0.0}}, 0.08, TrajectoryLimits{});
  EXPECT_EQ(none.duration(), 0.0);
  EXPECT_NEAR(none.sample(3.0).position.x, 1.08, 1e-12);
  // Duplicate vertices are skipped.
  const OutputTrajectory dup({0.0, 0.0, 0.0}, {{1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {2.0, 0.0, 0.0}}, 0.08,
                             TrajectoryLimits{});
  EXPECT_EQ(dup.pieceCount(), 2u);
  EXPECT_FALSE(validate(TrajectoryLimits{0.2, 0.0, 2.5, 6.0}).empty());
  EXPECT_TRUE(validate(TrajectoryLimits{}).empty());
}
