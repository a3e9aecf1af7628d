#include <gtest/gtest.h>

#include "tb3_fsr/common/pose.h"

using namespace tb3_fsr;

TEST(Angles, NormaliseToHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(normalizeAngle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(normalizeAngle(-M_PI), M_PI);
  EXPECT_NEAR(normalizeAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(normalizeAngle(2 * M_PI + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(normalizeAngle(-2 * M_PI - 0.5), -0.5, 1e-12);
  EXPECT_DOUBLE_EQ(normalizeAngle(0.0), 0.0);
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double n = normalizeAngle(a);
    EXPECT_GT(n, -M_PI);
    EXPECT_LE(n, M_PI);
    EXPECT_NEAR(std::sin(n), std::sin(a), 1e-9);
    EXPECT_NEAR(std::cos(n), std::cos(a), 1e-9);
  }
  EXPECT_NEAR(angleDiff(M_PI - 0.1, -M_PI + 0.1), -0.2, 1e-12);
}

TEST(Pose, ComposeInverseRelative) {
  const Pose2D a{1.0, 2.0, M_PI / 2};
  const Pose2D b{1.0, 0.0, 0.0};
  const Pose2D c = compose(a, b);
  EXPECT_NEAR(c.x, 1.0, 1e-12);
  EXPECT_NEAR(c.y, 3.0, 1e-12);
  EXPECT_NEAR(c.theta, M_PI / 2, 1e-12);
  const Pose2D id = compose(a, inverse(a));
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.theta, 0.0, 1e-12);
  const Pose2D r = relative(a, c);
  EXPECT_NEAR(r.x, b.x, 1e-12);
  EXPECT_NEAR(r.y, b.y, 1e-12);
  EXPECT_NEAR(r.theta, b.theta, 1e-12);
  EXPECT_FALSE(isFinite(Pose2D{NAN, 0, 0}));
  EXPECT_TRUE(isFinite(a));
}
