// Lower bound of the time to goal, and the plan helpers it shares with the controllers.
#include <gtest/gtest.h>

#include <cmath>

#include "tb3_fsr/common/path.h"
#include "tb3_fsr/control/time_bound.h"

using namespace tb3_fsr;

TEST(TimeBound, LengthAtTopSpeedPlusTurnsAtTopRate) {
  // Aligned straight line: length only.
  EXPECT_NEAR(lowerBoundTime({0.0, 0.0, 0.0}, {{2.2, 0.0, 0.0}}), 10.0, 1e-12);
  // L path: 3.5 m, a 90 deg turn at the corner; goal yaw along the last segment.
  const std::vector<Pose2D> l{{2.0, 0.0, 0.0}, {2.0, 1.5, M_PI / 2}};
  EXPECT_NEAR(lowerBoundTime({0.0, 0.0, 0.0}, l), 3.5 / 0.22 + (M_PI / 2) / 2.84, 1e-12);
  // Start facing away (180 deg to the first segment) and a goal yaw 90 deg off the last segment.
  const std::vector<Pose2D> l2{{2.0, 0.0, 0.0}, {2.0, 1.5, M_PI}};
  EXPECT_NEAR(lowerBoundTime({0.0, 0.0, M_PI}, l2), 3.5 / 0.22 + (M_PI + M_PI / 2 + M_PI / 2) / 2.84, 1e-12);
  // Turn on the spot only.
  EXPECT_NEAR(lowerBoundTime({1.0, 1.0, 0.0}, {{1.0, 1.0, -M_PI / 2}}), (M_PI / 2) / 2.84, 1e-12);
  // Turns take the short way round.
  EXPECT_NEAR(lowerBoundTime({0.0, 0.0, 3.0}, {{0.0, 0.0, -3.0}}), (2 * M_PI - 6.0) / 2.84, 1e-12);
  // Other limits.
  VelocityLimits slow;
  slow.max_linear = 0.1;
  EXPECT_NEAR(lowerBoundTime({0.0, 0.0, 0.0}, {{1.0, 0.0, 0.0}}, slow), 10.0, 1e-12);
}

TEST(TimeBound, WithAccelerationTheEndsStartAndStopAtRest) {
  const VelocityLimits v;
  const AccelerationLimits a;  // 2.5 m/s^2, 3.2 rad/s^2
  // 2.2 m from rest to rest: 10 s at 0.22 m/s plus 0.22 / 2.5 s for the ramps.
  EXPECT_NEAR(lowerBoundTimeWithAcceleration({0.0, 0.0, 0.0}, {{2.2, 0.0, 0.0}}), 10.0 + 0.22 / 2.5, 1e-12);
  // A turn too short to reach the top rate is a triangle: 2 sqrt(angle / 3.2).
  EXPECT_NEAR(lowerBoundTimeWithAcceleration({1.0, 1.0, 0.0}, {{1.0, 1.0, -M_PI / 2}}),
              2.0 * std::sqrt((M_PI / 2) / 3.2), 1e-12);
  // Start facing away, goal yaw 90 deg off: the start turn (pi, long enough to cruise at 2.84 rad/s) and the
  // goal turn are rest to rest, the vertex turn counts at the top rate as in lowerBoundTime.
  const std::vector<Pose2D> l2{{2.0, 0.0, 0.0}, {2.0, 1.5, M_PI}};
  const double start_turn = M_PI / 2.84 + 2.84 / 3.2;
  const double goal_turn = 2.0 * std::sqrt((M_PI / 2) / 3.2);
  EXPECT_NEAR(lowerBoundTimeWithAcceleration({0.0, 0.0, M_PI}, l2, v, a),
              3.5 / 0.22 + 0.22 / 2.5 + start_turn + (M_PI / 2) / 2.84 + goal_turn, 1e-12);
  // Never below lowerBoundTime.
  EXPECT_GT(lowerBoundTimeWithAcceleration({0.0, 0.0, M_PI}, l2), lowerBoundTime({0.0, 0.0, M_PI}, l2));
}

TEST(Path, TargetsRouteAndDistance) {
  const std::vector<Pose2D> plan{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {1.0, 1.0, 1.0}};
  const std::vector<Pose2D> targets = planTargets(plan);
  ASSERT_EQ(targets.size(), 2u);
  EXPECT_EQ(targets[0].x, 1.0);
  EXPECT_EQ(planTargets({{3.0, 4.0, 0.5}}).size(), 1u);
  EXPECT_TRUE(planTargets({}).empty());
  const std::vector<Point2D> route = routeFrom({0.1, 0.0, 2.0}, targets);
  ASSERT_EQ(route.size(), 3u);
  EXPECT_NEAR(pathLength(route), 1.9, 1e-12);
  EXPECT_NEAR(distanceToPolyline({0.5, 0.2}, route), 0.2, 1e-12);
  EXPECT_NEAR(distanceToPolyline({1.3, 0.5}, route), 0.3, 1e-12);
  EXPECT_NEAR(distanceToPolyline({2.0, 2.0}, route), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(distanceToPolyline({-1.0, 0.0}, {{0.0, 0.0}}), 1.0, 1e-12);
  // What is left to drive from the nearest point: 0.9 m to (1, 0), then 1 m up.
  EXPECT_NEAR(remainingLength({0.1, 0.0}, route), 1.9, 1e-12);
  EXPECT_NEAR(remainingLength({0.5, 0.2}, route), 1.5, 1e-12);
  EXPECT_NEAR(remainingLength({1.3, 0.5}, route), 0.5, 1e-12);
  EXPECT_NEAR(remainingLength({-3.0, 0.0}, route), 1.9, 1e-12);  // before the start
  EXPECT_NEAR(remainingLength({1.0, 2.0}, route), 0.0, 1e-12);   // past the end
  EXPECT_EQ(remainingLength({5.0, 5.0}, {{0.0, 0.0}}), 0.0);
}

TEST(PlanConventions, RemainingLengthFollowsARouteThatDoublesBack) {
  // Out to (2, 0) and back just above: on the way back the nearest point of the whole route is on the way out.
  const std::vector<Point2D> route{{0.0, 0.0}, {2.0, 0.0}, {0.0, 0.1}};
  const double back = std::hypot(2.0, 0.1);
  EXPECT_NEAR(remainingLength({1.0, 0.02}, route), 1.0 + back, 1e-9);  // snapped to the way out
  std::size_t segment = 0;
  double last = 1e9;
  for (double x = 0.0; x <= 2.0 + 1e-9; x += 0.05) {  // out, on the leg
    const double left = remainingLength({x, 0.0}, route, segment);
    EXPECT_LT(left, last) << x;
    last = left;
  }
  for (double x = 2.0; x >= -1e-9; x -= 0.05) {  // back, a fifth of the way towards the way out
    const double left = remainingLength({x, 0.8 * 0.05 * (2.0 - x)}, route, segment);
    EXPECT_LE(left, last + 1e-9) << x;
    last = left;
  }
  EXPECT_EQ(segment, 1u);
  EXPECT_LT(last, 0.02);
}
