// I/O feedback linearization: the true inverse of T(theta), the law, |omega| <= |u| / b, NaN handling.
#include <gtest/gtest.h>

#include <cmath>

#include "tb3_fsr/control/io_linearization.h"
#include "tb3_fsr/common/limits.h"

using namespace tb3_fsr;

TEST(IoLinearization, InverseIsTheTrueInverse) {
  for (double b : {0.02, 0.08, 0.3}) {
    for (double theta = -M_PI; theta <= M_PI; theta += 0.37) {
      const Eigen::Matrix2d t = decouplingMatrix(theta, b);
      const Eigen::Matrix2d ti = inverseDecouplingMatrix(theta, b);
      EXPECT_TRUE((t * ti).isApprox(Eigen::Matrix2d::Identity(), 1e-12)) << theta << " " << b;
      EXPECT_TRUE((ti * t).isApprox(Eigen::Matrix2d::Identity(), 1e-12)) << theta << " " << b;
    }
  }
  // The seed's printed eq. 3.3 (top-right -b sin(theta)) is not the inverse for a generic angle.
  const double theta = 0.6, b = 0.08;
  Eigen::Matrix2d printed;
  printed << std::cos(theta), -b * std::sin(theta), -std::sin(theta) / b, std::cos(theta) / b;
  EXPECT_FALSE((decouplingMatrix(theta, b) * printed).isApprox(Eigen::Matrix2d::Identity(), 1e-3));
}

TEST(IoLinearization, OutputPointAndDecoupledVelocity) {
  const Pose2D pose{1.0, 2.0, M_PI / 2};
  const Point2D b = outputPoint(pose, 0.1);
  EXPECT_NEAR(b.x, 1.0, 1e-12);
  EXPECT_NEAR(b.y, 2.1, 1e-12);
  // On the reference: u = y_d_dot, and B moves with exactly that velocity (T (v, omega) = u).
  const IoLinearizationGains g{2.0, 3.0, 0.1};
  const Point2D ref_velocity{0.05, -0.1};
  const Twist2D cmd = ioLinearizationLaw(pose, b, ref_velocity, g);
  const Eigen::Vector2d ydot = decouplingMatrix(pose.theta, g.b) * Eigen::Vector2d(cmd.v, cmd.omega);
  EXPECT_NEAR(ydot.x(), 0.05, 1e-12);
  EXPECT_NEAR(ydot.y(), -0.1, 1e-12);
  // Error only: u = K e, per axis gains.
  const Twist2D fb = ioLinearizationLaw({0.0, 0.0, 0.0}, {0.08 + 0.01, 0.02}, {0.0, 0.0}, {2.0, 3.0, 0.08});
  EXPECT_NEAR(fb.v, 2.0 * 0.01, 1e-12);
  EXPECT_NEAR(fb.omega, 3.0 * 0.02 / 0.08, 1e-12);
}

TEST(IoLinearization, OmegaBoundedByUOverB) {
  const IoLinearizationGains g{1.0, 1.0, 0.08};
  for (double theta = -3.0; theta <= 3.0; theta += 0.5) {
    for (double a = 0.0; a < 2 * M_PI; a += 0.4) {
      const Point2D u{0.2 * std::cos(a), 0.2 * std::sin(a)};
      const Pose2D pose{0.0, 0.0, theta};
      const Twist2D cmd = ioLinearizationLaw(pose, outputPoint(pose, g.b), u, g);
      EXPECT_LE(std::abs(cmd.omega), 0.2 / g.b + 1e-12);
      EXPECT_NEAR(std::hypot(cmd.v, g.b * cmd.omega), 0.2, 1e-12);  // T is a rotation times diag(1, b)
    }
  }
}

TEST(IoLinearization, NonFiniteInputGivesZeroCommand) {
  const double nan = std::nan("");
  const IoLinearizationGains g;
  const Twist2D a = limitTwist(ioLinearizationLaw({nan, 0.0, 0.0}, {1.0, 0.0}, {0.0, 0.0}, g)).twist;
  const Twist2D b = limitTwist(ioLinearizationLaw({0.0, 0.0, 0.0}, {1.0, 0.0}, {nan, 0.0}, g)).twist;
  EXPECT_EQ(a.v, 0.0);
  EXPECT_EQ(a.omega, 0.0);
  EXPECT_EQ(b.v, 0.0);
  EXPECT_EQ(b.omega, 0.0);
  EXPECT_FALSE(validate(IoLinearizationGains{1.0, 1.0, 0.0}).empty());
  EXPECT_FALSE(validate(IoLinearizationGains{1.0, nan, 0.1}).empty());
  EXPECT_TRUE(validate(IoLinearizationGains{}).empty());
}
