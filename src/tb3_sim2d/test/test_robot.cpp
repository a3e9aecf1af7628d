// The simulated robot: exact arcs against the closed form, the Burger's limits with curvature kept,
// acceleration limits, and stopping at contact.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "tb3_fsr/common/burger.h"
#include "tb3_sim2d/primitive_world.h"
#include "tb3_sim2d/robot.h"
#include "tb3_sim2d/simulator.h"
#include "test_helpers.h"

using namespace tb3_sim2d;
using tb3_sim2d_test::idealDrive;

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
  // The Burger's acceleration limits: omega binds (0.8 rad/s at 3.2 rad/s^2 takes 25 steps at k/25 of the
  // command) and the ramp keeps the curvature, so the robot is on the closed-form arc, 12 steps behind it.
  Simulator sim(wallAt(100.0), {}, {0.5, -0.2, 0.3});
  const double v = 0.15, w = 0.8;  // within the limits: 0.15 + 0.08 * 0.8 = 0.214 <= 0.2272
  drive(sim, {v, w}, 7.0);
  EXPECT_NEAR(sim.time(), 7.0, 1e-12);
  const double t = sim.time() - 0.12, r = v / w, th0 = 0.3;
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
  Simulator sim(wallAt(100.0), idealDrive(), {});
  drive(sim, {0.2, 0.0}, 2.0);
  EXPECT_NEAR(sim.pose().x, 0.4, 1e-12);
  EXPECT_NEAR(sim.pose().y, 0.0, 1e-12);
  drive(sim, {0.0, 1.0}, 1.0);
  EXPECT_NEAR(sim.pose().x, 0.4, 1e-12);
  EXPECT_NEAR(sim.pose().theta, 1.0, 1e-9);
}

TEST(Robot, CommandsOutsideTheLimitsAreScaledKeepingCurvature) {
  Simulator sim(wallAt(100.0), idealDrive(), {});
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

TEST(Robot, AccelerationLimitsOnByDefaultKeepCurvature) {
  // The Burger's 2.5 m/s^2 and 3.2 rad/s^2 (burger.h) with no configuration.
  Simulator sim(wallAt(100.0), {}, {});
  // The target is the command scaled to the wheel limit: 0.2 + 0.08 * 1.0 = 0.28 > 0.2272.
  const double scale = tb3_fsr::burger::kMaxWheelRim / 0.28;
  drive(sim, {0.2, 1.0}, 0.05);  // 5 steps of 0.032 rad/s (omega binds), v along the same arc
  EXPECT_NEAR(sim.twist().omega, 0.16, 1e-12);
  EXPECT_NEAR(sim.twist().v, 0.032, 1e-12);
  drive(sim, {0.2, 1.0}, 1.0);
  EXPECT_NEAR(sim.twist().v, 0.2 * scale, 1e-12);
  EXPECT_NEAR(sim.twist().omega, 1.0 * scale, 1e-12);
  // Stopping (the watchdog, then no command) brakes within the limits too, along the arc.
  Twist2D before = sim.twist();
  for (int i = 0; i < 100; ++i) {
    sim.step();
    EXPECT_TRUE(tb3_fsr::withinAcceleration(before, sim.twist(), sim.config().step));
    EXPECT_NEAR(sim.twist().omega * 0.2, sim.twist().v * 1.0, 1e-12);
    before = sim.twist();
  }
  EXPECT_EQ(sim.twist().v, 0.0);
  EXPECT_EQ(sim.twist().omega, 0.0);
  // Bad limits are refused.
  SimulatorConfig bad;
  bad.robot.accel.max_angular = 0.0;
  EXPECT_THROW(Simulator(wallAt(100.0), bad, {}), std::invalid_argument);
}

TEST(Robot, StopsAtContactAndReportsCollision) {
  const double face = 1.0, r = tb3_fsr::burger::kRadius;
  Simulator sim(wallAt(face), idealDrive(), {0.0, 0.0, 0.0});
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
