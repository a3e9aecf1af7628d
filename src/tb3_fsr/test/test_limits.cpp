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

TEST(Limits, TopTurnRateOnTheSpot) {
  EXPECT_NEAR(maxTurnRateOnTheSpot(), 2.84, 1e-12);  // the Burger: both limits agree
  VelocityLimits slow_wheels;
  slow_wheels.max_wheel_rim = 0.08;                   // the rim binds: 0.08 / 0.08 rad/s
  EXPECT_NEAR(maxTurnRateOnTheSpot(slow_wheels), 1.0, 1e-12);
  EXPECT_FALSE(limitTwist({0.0, maxTurnRateOnTheSpot(slow_wheels)}, slow_wheels).limited);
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

TEST(AccelerationLimits, SmallChangesUntouched) {
  const double dt = 0.01;
  const LimitedTwist l = limitAcceleration({0.12, 0.5}, {0.1, 0.49}, dt);
  EXPECT_FALSE(l.limited);
  EXPECT_DOUBLE_EQ(l.twist.v, 0.12);
  EXPECT_DOUBLE_EQ(l.twist.omega, 0.5);
  // Each limit is reachable alone: 2.5 m/s^2 and 3.2 rad/s^2 for one step.
  EXPECT_FALSE(limitAcceleration({0.025, 0.0}, {}, dt).limited);
  EXPECT_FALSE(limitAcceleration({0.0, -0.032}, {}, dt).limited);
}

TEST(AccelerationLimits, ScalingTheChangeKeepsTheCurvatureOfAnArc) {
  const double dt = 0.01;
  // From rest, to rest, and faster or slower along one arc: the result stays on that arc (omega / v kept).
  const struct { Twist2D target, current; } cases[] = {
      {{0.2, 1.0}, {0.0, 0.0}}, {{0.0, 0.0}, {0.2, 1.0}}, {{0.2, -1.0}, {0.02, -0.1}},
      {{-0.1, 2.0}, {-0.01, 0.2}}, {{0.0, 2.84}, {0.0, 0.0}}, {{0.22, 0.0}, {0.0, 0.0}}};
  for (const auto& c : cases) {
    const LimitedTwist l = limitAcceleration(c.target, c.current, dt);
    EXPECT_TRUE(l.limited);
    EXPECT_TRUE(withinAcceleration(c.current, l.twist, dt));
    EXPECT_NEAR(l.twist.v * c.target.omega, l.twist.omega * c.target.v, 1e-12);
    // Tight: one of the two limits is active.
    const bool active = std::abs(std::abs(l.twist.v - c.current.v) - 2.5 * dt) < 1e-12 ||
                        std::abs(std::abs(l.twist.omega - c.current.omega) - 3.2 * dt) < 1e-12;
    EXPECT_TRUE(active);
  }
}

TEST(AccelerationLimits, ChangeKeepsItsDirectionAndStaysWithinTheVelocityLimits) {
  const double dt = 0.01;
  const Twist2D current{0.2, 0.3}, target{-0.1, -2.5};  // both within the velocity limits
  const LimitedTwist l = limitAcceleration(target, current, dt);
  EXPECT_TRUE(l.limited);
  EXPECT_NEAR((l.twist.v - current.v) * (target.omega - current.omega),
              (l.twist.omega - current.omega) * (target.v - current.v), 1e-12);
  EXPECT_NEAR(l.scale, 0.032 / 2.8, 1e-12);
  EXPECT_TRUE(withinLimits(l.twist));
  // Repeated steps reach the target.
  Twist2D t = current;
  int steps = 0;
  while ((t.v != target.v || t.omega != target.omega) && steps < 1000) {
    t = limitAcceleration(target, t, dt).twist;
    ++steps;
  }
  EXPECT_EQ(t.v, target.v);
  EXPECT_EQ(t.omega, target.omega);
  EXPECT_EQ(steps, 88);  // 2.8 rad/s at 3.2 rad/s^2: 0.875 s
}

TEST(AccelerationLimits, BadInputs) {
  EXPECT_EQ(limitAcceleration({NAN, 0.0}, {0.1, 0.0}, 0.01).twist.v, 0.0);
  EXPECT_TRUE(limitAcceleration({0.1, 0.0}, {INFINITY, 0.0}, 0.01).limited);
  // No time, no change.
  const LimitedTwist l = limitAcceleration({0.2, 0.0}, {0.1, 0.0}, 0.0);
  EXPECT_TRUE(l.limited);
  EXPECT_EQ(l.twist.v, 0.1);
  EXPECT_FALSE(withinAcceleration({}, {0.1, 0.0}, 0.0));
}
