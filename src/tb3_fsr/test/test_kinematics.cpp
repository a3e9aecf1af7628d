#include <gtest/gtest.h>

#include "tb3_fsr/common/kinematics.h"

using namespace tb3_fsr;

TEST(Kinematics, WheelsRoundTrip) {
  const Twist2D t{0.15, -1.3};
  const WheelSpeeds w = twistToWheels(t);
  const Twist2D back = wheelsToTwist(w);
  EXPECT_NEAR(back.v, t.v, 1e-12);
  EXPECT_NEAR(back.omega, t.omega, 1e-12);
}

TEST(Kinematics, SeedEquation21) {
  // Equal wheel speeds: straight line at r * w.
  Twist2D t = wheelsToTwist({5.0, 5.0});
  EXPECT_NEAR(t.v, 0.033 * 5.0, 1e-12);
  EXPECT_NEAR(t.omega, 0.0, 1e-12);
  // Opposite wheels: turn on the spot at 2 r w / d.
  t = wheelsToTwist({5.0, -5.0});
  EXPECT_NEAR(t.v, 0.0, 1e-12);
  EXPECT_NEAR(t.omega, 2 * 0.033 * 5.0 / 0.160, 1e-12);
}

TEST(Kinematics, ArcMatchesClosedFormCircle) {
  // v / omega = R: after a quarter turn from the origin heading +x, the robot is at (R, R) heading +y.
  const double R = 0.5, omega = 0.4;
  const Pose2D end = integrateArc({0, 0, 0}, {R * omega, omega}, (M_PI / 2) / omega);
  EXPECT_NEAR(end.x, R, 1e-12);
  EXPECT_NEAR(end.y, R, 1e-12);
  EXPECT_NEAR(end.theta, M_PI / 2, 1e-12);
}

TEST(Kinematics, ManySmallArcsEqualOneArc) {
  Pose2D p{1.0, -2.0, 0.3};
  const Twist2D t{0.2, -0.9};
  for (int i = 0; i < 1000; ++i) p = integrateArc(p, t, 0.01);
  const Pose2D once = integrateArc({1.0, -2.0, 0.3}, t, 10.0);
  EXPECT_NEAR(p.x, once.x, 1e-9);
  EXPECT_NEAR(p.y, once.y, 1e-9);
  EXPECT_NEAR(p.theta, once.theta, 1e-9);
}

TEST(Kinematics, StraightLineAndSpin) {
  const Pose2D s = integrateArc({0, 0, M_PI / 4}, {0.2, 0.0}, 2.0);
  EXPECT_NEAR(s.x, 0.4 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s.y, 0.4 / std::sqrt(2.0), 1e-12);
  const Pose2D r = integrateArc({1, 1, 0}, {0.0, 1.0}, 1.0);
  EXPECT_NEAR(r.x, 1.0, 1e-12);
  EXPECT_NEAR(r.y, 1.0, 1e-12);
  EXPECT_NEAR(r.theta, 1.0, 1e-12);
  // Near-zero omega continues smoothly into the arc formula.
  const Pose2D a = integrateArc({0, 0, 0}, {0.2, 1e-8}, 1.0);
  const Pose2D b = integrateArc({0, 0, 0}, {0.2, 1e-6}, 1.0);
  EXPECT_NEAR(a.x, b.x, 1e-9);
  EXPECT_NEAR(a.y, b.y, 1e-6);
}
