// The /plan rule (planPoses) and the plan helpers of common/path.h.
#include <gtest/gtest.h>

#include <cmath>

#include "tb3_fsr/common/path.h"

using namespace tb3_fsr;

TEST(Path, PlanPosesCarryTheArrivingSegmentsYaw) {
  const std::vector<Pose2D> plan = planPoses({{0.0, 0.0}, {2.0, 0.0}, {2.0, 1.5}, {-1.0, 1.5}}, 0.3, 3 * M_PI);
  ASSERT_EQ(plan.size(), 4u);
  EXPECT_EQ(plan[0].theta, 0.3);        // the start keeps the robot's yaw
  EXPECT_EQ(plan[1].theta, 0.0);        // arriving along +x
  EXPECT_EQ(plan[2].theta, M_PI / 2);   // arriving along +y
  EXPECT_NEAR(plan[3].theta, M_PI, 1e-12);  // the goal yaw, normalised
  for (std::size_t i = 0; i < plan.size(); ++i) {
    EXPECT_GT(plan[i].theta, -M_PI);
    EXPECT_LE(plan[i].theta, M_PI);
  }
  EXPECT_EQ(plan[2].x, 2.0);
  EXPECT_EQ(plan[2].y, 1.5);
}

TEST(Path, PlanPosesOfOneOrNoVertex) {
  EXPECT_TRUE(planPoses({}, 0.0, 1.0).empty());
  const std::vector<Pose2D> one = planPoses({{1.0, 2.0}}, 0.5, -1.0);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].theta, -1.0);  // a one-pose plan is its goal
  EXPECT_EQ(planTargets(one).size(), 1u);
}

TEST(Path, TargetsAndRoute) {
  const std::vector<Pose2D> plan = planPoses({{0.0, 0.0}, {3.0, 0.0}, {3.0, 4.0}}, 0.0, 0.0);
  const std::vector<Pose2D> targets = planTargets(plan);
  ASSERT_EQ(targets.size(), 2u);
  EXPECT_EQ(targets[0].x, 3.0);
  const std::vector<Point2D> route = routeFrom({0.0, 0.0, 0.0}, targets);
  EXPECT_DOUBLE_EQ(pathLength(route), 7.0);
  EXPECT_DOUBLE_EQ(distanceToPolyline({1.0, 1.0}, route), 1.0);
}
