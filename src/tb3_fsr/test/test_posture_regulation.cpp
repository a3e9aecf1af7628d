// The book's posture law: polar coordinates, the sin(2g)/(2g) limit, the k1 in omega (Lyapunov), closed loop
// from 96 start poses with the unicycle model and the Burger's limits.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tb3_fsr/common/limits.h"
#include "tb3_fsr/control/posture_regulation.h"

using namespace tb3_fsr;

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr double kDt = 0.01;
}  // namespace

TEST(PostureRegulation, SinCosOverGammaHasLimitOne) {
  EXPECT_DOUBLE_EQ(sinCosOverGamma(0.0), 1.0);
  EXPECT_NEAR(sinCosOverGamma(1e-7), 1.0, 1e-12);
  EXPECT_NEAR(sinCosOverGamma(-1e-5), 1.0, 1e-9);
  for (double g : {0.3, -1.0, 2.5, M_PI})
    EXPECT_NEAR(sinCosOverGamma(g), std::sin(g) * std::cos(g) / g, 1e-12) << g;
  // Continuous across the switch to the series.
  EXPECT_NEAR(sinCosOverGamma(0.49999e-4), sinCosOverGamma(0.50001e-4), 1e-12);
}

TEST(PostureRegulation, PolarCoordinatesInTheDesiredFrame) {
  // Behind the goal, facing it: rho = 1, gamma = 0, delta = 0.
  PolarError e = polarError({-1.0, 0.0, 0.0}, {});
  EXPECT_NEAR(e.rho, 1.0, 1e-12);
  EXPECT_NEAR(e.gamma, 0.0, 1e-12);
  EXPECT_NEAR(e.delta, 0.0, 1e-12);
  // To the left of the goal, heading along x: the goal is to its right (gamma = -90 deg).
  e = polarError({0.0, 1.0, 0.0}, {});
  EXPECT_NEAR(e.gamma, -M_PI / 2, 1e-12);
  EXPECT_NEAR(e.delta, -M_PI / 2, 1e-12);
  // The same geometry in a rotated and shifted desired frame gives the same coordinates.
  const Pose2D desired{2.0, -1.0, 0.7};
  const Pose2D pose = compose(desired, {0.0, 1.0, 0.0});
  const PolarError f = polarError(pose, desired);
  EXPECT_NEAR(f.rho, 1.0, 1e-12);
  EXPECT_NEAR(f.gamma, -M_PI / 2, 1e-12);
  EXPECT_NEAR(f.delta, -M_PI / 2, 1e-12);
}

TEST(PostureRegulation, BookLawCarriesK1InOmega) {
  const PostureGains g{0.5, 1.5, 2.0};
  const PolarError e{0.7, 0.4, -0.3};
  const Twist2D t = postureRegulationLaw(e, g);
  EXPECT_NEAR(t.v, 0.5 * 0.7 * std::cos(0.4), 1e-12);
  EXPECT_NEAR(t.omega, 1.5 * 0.4 + 0.5 * std::sin(0.4) * std::cos(0.4) / 0.4 * (0.4 + 2.0 * -0.3), 1e-12);
  // gamma = 0 uses the limit: omega = k1 k3 delta.
  EXPECT_NEAR(postureRegulationLaw({1.0, 0.0, 0.2}, g).omega, 0.5 * 2.0 * 0.2, 1e-12);
}

TEST(PostureRegulation, LyapunovDerivativeIsTheBooks) {
  // Along the law, dV/dt = -k1 rho^2 cos^2(gamma) - k2 gamma^2 (finite differences over a tiny step).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(-1.0, 1.0), ang(-M_PI, M_PI);
  const PostureGains g{1.0, 3.0, 2.0};
  for (int i = 0; i < 200; ++i) {
    const Pose2D pose{xy(rng), xy(rng), ang(rng)};
    const PolarError e = polarError(pose, {});
    if (std::abs(std::abs(e.gamma) - M_PI) < 0.05 || std::abs(std::abs(e.delta) - M_PI) < 0.05 || e.rho < 0.05)
      continue;  // away from the angle wrap and the origin, where the finite difference is meaningful
    const double h = 1e-6;
    const PolarError next = polarError(integrateArc(pose, postureRegulationLaw(e, g), h), {});
    const double dv = (postureLyapunov(next, g.k3) - postureLyapunov(e, g.k3)) / h;
    const double expected = -g.k1 * e.rho * e.rho * std::cos(e.gamma) * std::cos(e.gamma) - g.k2 * e.gamma * e.gamma;
    EXPECT_NEAR(dv, expected, 1e-4 + 1e-4 * std::abs(expected)) << pose.x << " " << pose.y << " " << pose.theta;
  }
}

namespace {
struct RegulationRun {
  double time = -1.0;       // s to 5 mm and 1 deg, -1 if not within the limit
  double max_v_increase = 0.0;
  bool limits_held = true;
};

RegulationRun regulate(Pose2D pose, const PostureGains& gains, double max_time) {
  RegulationRun run;
  const Pose2D goal{};
  double v_prev = postureLyapunov(polarError(pose, goal), gains.k3);
  for (int k = 0; k * kDt <= max_time; ++k) {
    const PolarError e = polarError(pose, goal);
    if (e.rho <= 0.005 && std::abs(angleDiff(pose.theta, goal.theta)) <= kDeg) {
      run.time = k * kDt;
      break;
    }
    const LimitedTwist cmd = limitTwist(postureRegulationLaw(e, gains));
    if (!withinLimits(cmd.twist)) run.limits_held = false;
    pose = integrateArc(pose, cmd.twist, kDt);
    const double v = postureLyapunov(polarError(pose, goal), gains.k3);
    run.max_v_increase = std::max(run.max_v_increase, v - v_prev);
    v_prev = v;
  }
  return run;
}
}  // namespace

TEST(PostureRegulation, ClosedLoopFrom96StartPosesWithVNonIncreasing) {
  // 12 bearings x 8 headings, 0.8 m from the goal (the seed's largest rho), default (tuned) gains.
  int count = 0;
  double worst = 0.0;
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j < 8; ++j) {
      const double bearing = i * 30 * kDeg;
      const Pose2D start{0.8 * std::cos(bearing), 0.8 * std::sin(bearing), normalizeAngle(j * 45 * kDeg + 0.1)};
      const RegulationRun run = regulate(start, PostureGains{}, 20.0);
      ASSERT_GE(run.time, 0.0) << "start " << start.x << " " << start.y << " " << start.theta;
      EXPECT_TRUE(run.limits_held);
      // Exact arcs at 100 Hz: V may not grow by more than rounding between steps.
      EXPECT_LE(run.max_v_increase, 1e-9) << "start " << start.x << " " << start.y << " " << start.theta;
      worst = std::max(worst, run.time);
      ++count;
    }
  }
  EXPECT_EQ(count, 96);
  EXPECT_LE(worst, 15.0);  // measured 13.1 s (bench_controllers)
}

TEST(PostureRegulation, SeedGainsConvergeThroughTheSlowHeadingMode) {
  // Seed mode: slow root of l^2 + k2 l + k1^2 k3 = 0 is about -0.027 1/s; the heading needs minutes.
  const PostureGains seed = kSeedPostureGains;
  const double slow = (-seed.k2 + std::sqrt(seed.k2 * seed.k2 - 4 * seed.k1 * seed.k1 * seed.k3)) / 2.0;
  EXPECT_NEAR(slow, -0.0273, 5e-4);
  for (int i = 0; i < 4; ++i) {
    const double bearing = (i * 90 + 45) * kDeg;
    const RegulationRun run = regulate({0.8 * std::cos(bearing), 0.8 * std::sin(bearing), 0.0}, seed, 260.0);
    ASSERT_GE(run.time, 0.0);
    EXPECT_GT(run.time, 60.0);  // well beyond the ~28 s rho alone needs
    EXPECT_LE(run.max_v_increase, 1e-9);
  }
}

TEST(PostureRegulation, NonFiniteInputGivesZeroCommand) {
  const double nan = std::nan("");
  const Twist2D raw = postureRegulationLaw(polarError({nan, 0.0, 0.0}, {}), PostureGains{});
  const LimitedTwist cmd = limitTwist(raw);
  EXPECT_EQ(cmd.twist.v, 0.0);
  EXPECT_EQ(cmd.twist.omega, 0.0);
  EXPECT_FALSE(validate(PostureGains{nan, 1.0, 1.0}).empty());
  EXPECT_FALSE(validate(PostureGains{1.0, 0.0, 1.0}).empty());
  EXPECT_TRUE(validate(kSeedPostureGains).empty());
}
