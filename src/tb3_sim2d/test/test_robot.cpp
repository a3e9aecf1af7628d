// The simulated robot: exact arcs against the closed form, the Burger's limits with curvature kept,
// acceleration limits, and stopping at contact.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "tb3_fsr/common/burger.h"
#include "tb3_sim2d/primitive_world.h"
#include "tb3_sim2d/robot.h"
#include "tb3_sim2d/simulator.h"

using namespace tb3_sim2d;

namespace {

std::shared_ptr<PrimitiveWorld> wallAt(double face_x) {
  auto w = std::make_shared<PrimitiveWorld>();
  w->addPolygon(wallPolygon({face_x + 0.05, -5.0}, {face_x + 0.05, 5.0}, 0.1));
  return w;
}

// Steps the simulator for `seconds`, repeating the command so the watchdog stays quiet.
void drive(Simulator& sim, const Twist2D& cmd, double seconds) {
  const auto n = static_cast<int>(std::llround(seconds / sim.config().step));
  for (int i = 0; i < n; ++i) {
    sim.setCommand(cmd);
    sim.step();
  }
}

}  // namespace

TEST(Robot, ArcMatchesClosedFormOverManySteps) {
  Simulator sim(wallAt(100.0), {}, {0.5, -0.2, 0.3});
  const double v = 0.15, w = 0.8;  // within the limits: 0.15 + 0.08 * 0.8 = 0.214 <= 0.2272
  drive(sim, {v, w}, 7.0);
  const double t = sim.time(), r = v / w, th0 = 0.3;
  EXPECT_NEAR(t, 7.0, 1e-12);
  EXPECT_NEAR(sim.pose().x, 0.5 + r * (std::sin(th0 + w * t) - std::sin(th0)), 1e-9);
  EXPECT_NEAR(sim.pose().y, -0.2 - r * (std::cos(th0 + w * t) - std::cos(th0)), 1e-9);
  EXPECT_NEAR(std::remainder(sim.pose().theta - (th0 + w * t), 2 * M_PI), 0.0, 1e-9);
  // Exact odometry: the same motion seen from the odom frame (the start pose).
  const tb3_fsr::Pose2D seen = tb3_fsr::compose(sim.mapToOdom(), sim.odomPose());
  EXPECT_NEAR(seen.x, sim.pose().x, 1e-9);
  EXPECT_NEAR(seen.y, sim.pose().y, 1e-9);
  EXPECT_NEAR(sim.twist().v, v, 1e-12);
  EXPECT_NEAR(sim.twist().omega, w, 1e-12);
}

TEST(Robot, StraightLineAndSpinOnTheSpot) {
  Simulator sim(wallAt(100.0), {}, {});
  drive(sim, {0.2, 0.0}, 2.0);
  EXPECT_NEAR(sim.pose().x, 0.4, 1e-12);
  EXPECT_NEAR(sim.pose().y, 0.0, 1e-12);
  drive(sim, {0.0, 1.0}, 1.0);
  EXPECT_NEAR(sim.pose().x, 0.4, 1e-12);
  EXPECT_NEAR(sim.pose().theta, 1.0, 1e-9);
}

TEST(Robot, CommandsOutsideTheLimitsAreScaledKeepingCurvature) {
  Simulator sim(wallAt(100.0), {}, {});
  EXPECT_EQ(sim.setCommand({1.0, 0.0}), CommandStatus::kLimited);
  sim.step();
  EXPECT_NEAR(sim.twist().v, tb3_fsr::burger::kMaxLinear, 1e-12);
  EXPECT_EQ(sim.setCommand({0.0, -10.0}), CommandStatus::kLimited);
  sim.step();
  EXPECT_NEAR(sim.twist().omega, -tb3_fsr::burger::kMaxAngular, 1e-12);
  // Both limits at once: the wheel limit binds, curvature 0.2 / 2.0 = 0.1 kept.
  EXPECT_EQ(sim.setCommand({0.2, 2.0}), CommandStatus::kLimited);
  sim.step();
  const Twist2D t = sim.twist();
  EXPECT_NEAR(t.omega / t.v, 10.0, 1e-9);
  EXPECT_NEAR(std::abs(t.v) + 0.08 * std::abs(t.omega), tb3_fsr::burger::kMaxWheelRim, 1e-12);
  EXPECT_EQ(sim.setCommand({0.1, 0.5}), CommandStatus::kAccepted);
  sim.step();
  EXPECT_NEAR(sim.twist().v, 0.1, 1e-12);
}

TEST(Robot, AccelerationLimits) {
  SimulatorConfig c;
  c.robot.max_linear_accel = 1.0;
  c.robot.max_angular_accel = 2.0;
  Simulator sim(wallAt(100.0), c, {});
  drive(sim, {0.2, 1.0}, 0.05);  // 5 steps: v 0.05, omega 0.1
  EXPECT_NEAR(sim.twist().v, 0.05, 1e-12);
  EXPECT_NEAR(sim.twist().omega, 0.1, 1e-12);
  drive(sim, {0.2, 1.0}, 1.0);
  // The target is the command scaled to the wheel limit: 0.2 + 0.08 * 1.0 = 0.28 > 0.2272.
  const double scale = tb3_fsr::burger::kMaxWheelRim / 0.28;
  EXPECT_NEAR(sim.twist().v, 0.2 * scale, 1e-12);
  EXPECT_NEAR(sim.twist().omega, 1.0 * scale, 1e-12);
}

TEST(Robot, StopsAtContactAndReportsCollision) {
  const double face = 1.0, r = tb3_fsr::burger::kRadius;
  Simulator sim(wallAt(face), {}, {0.0, 0.0, 0.0});
  drive(sim, {0.22, 0.0}, 6.0);  // would travel 1.32 m
  EXPECT_NEAR(sim.pose().x, face - r, 1e-5);
  EXPECT_LE(sim.pose().x, face - r);
  EXPECT_TRUE(sim.inCollision());
  EXPECT_EQ(sim.twist().v, 0.0);
  // Turning on the spot and backing away are free; the flag clears.
  drive(sim, {0.0, 1.0}, 0.5);
  EXPECT_NEAR(sim.pose().x, face - r, 1e-5);
  drive(sim, {0.0, -1.0}, 0.5);
  drive(sim, {-0.1, 0.0}, 0.5);
  EXPECT_NEAR(sim.pose().x, face - r - 0.05, 1e-5);
  EXPECT_FALSE(sim.inCollision());
}

TEST(Robot, SlantedApproachStopsAtContactOnTheArc) {
  const double face = 1.0, r = tb3_fsr::burger::kRadius;
  auto world = wallAt(face);
  const Motion m = moveUntilContact(*world, {face - r - 0.01, 0.0, 0.5}, {0.22, 0.3}, 1.0, r);
  EXPECT_TRUE(m.blocked);
  EXPECT_GT(m.fraction, 0.0);
  EXPECT_LT(m.fraction, 1.0);
  EXPECT_NEAR(m.pose.x, face - r, 1e-6);
  EXPECT_FALSE(world->discCollides({m.pose.x, m.pose.y}, r));
}
