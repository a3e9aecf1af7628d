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
}
