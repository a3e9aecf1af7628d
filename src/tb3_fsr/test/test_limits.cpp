#include <gtest/gtest.h>

#include "tb3_fsr/common/limits.h"

using namespace tb3_fsr;

TEST(Limits, WithinLimitsUntouched) {
  const LimitedTwist l = limitTwist({0.1, 1.0});
  EXPECT_FALSE(l.limited);
  EXPECT_DOUBLE_EQ(l.twist.v, 0.1);
  EXPECT_DOUBLE_EQ(l.twist.omega, 1.0);
  // Each published limit is reachable alone.
  EXPECT_FALSE(limitTwist({0.22, 0.0}).limited);
  EXPECT_FALSE(limitTwist({0.0, -2.84}).limited);
}

TEST(Limits, ScalingKeepsCurvatureAndSatisfiesAll) {
  const Twist2D commands[] = {{0.5, 0.0}, {0.0, 5.0}, {0.22, 2.84}, {-0.3, 1.0}, {0.2, -0.5}, {1.0, 10.0}};
  for (const Twist2D& c : commands) {
    const LimitedTwist l = limitTwist(c);
    EXPECT_TRUE(l.limited) << c.v << " " << c.omega;
    EXPECT_TRUE(withinLimits(l.twist));
    // Same curvature: v' * omega = omega' * v, and the same signs.
    EXPECT_NEAR(l.twist.v * c.omega, l.twist.omega * c.v, 1e-12);
    EXPECT_GE(l.twist.v * c.v, 0.0);
    EXPECT_GE(l.twist.omega * c.omega, 0.0);
    // Tight: at least one limit is active after scaling.
    const bool active = std::abs(std::abs(l.twist.v) - 0.22) < 1e-9 ||
                        std::abs(std::abs(l.twist.omega) - 2.84) < 1e-9 ||
                        std::abs(wheelRimSpeed(l.twist) - 0.2272) < 1e-9;
    EXPECT_TRUE(active);
  }
}

TEST(Limits, WheelCoupling) {
  // 0.2 m/s with 1 rad/s needs 0.2 + 0.08 = 0.28 m/s at the outer rim: scaled to 0.2272.
  const LimitedTwist l = limitTwist({0.2, 1.0});
  EXPECT_TRUE(l.limited);
  EXPECT_NEAR(wheelRimSpeed(l.twist), 0.2272, 1e-12);
  EXPECT_NEAR(l.scale, 0.2272 / 0.28, 1e-12);
}

TEST(Limits, NonFiniteGivesZero) {
  for (const Twist2D& c : {Twist2D{NAN, 0.0}, Twist2D{0.1, INFINITY}, Twist2D{-INFINITY, NAN}}) {
    const LimitedTwist l = limitTwist(c);
    EXPECT_TRUE(l.limited);
    EXPECT_EQ(l.twist.v, 0.0);
    EXPECT_EQ(l.twist.omega, 0.0);
  }
  EXPECT_FALSE(withinLimits({NAN, 0.0}));
}
