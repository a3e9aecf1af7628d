// The simulator's safety and bookkeeping: watchdog, non-finite commands, teleport with continuous
// odometry, reset, the laser schedule and ranges, odometry noise statistics, step pacing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "tb3_fsr/common/burger.h"
#include "tb3_sim2d/primitive_world.h"
#include "tb3_sim2d/simulator.h"
#include "tb3_sim2d/step_pacer.h"

using namespace tb3_sim2d;

namespace {

// The inner faces of a square room at +-3 m.
std::shared_ptr<PrimitiveWorld> room() {
  auto w = std::make_shared<PrimitiveWorld>();
  const double h = 3.05;
  w->addPolygon(wallPolygon({-h, -h}, {h, -h}, 0.1));
  w->addPolygon(wallPolygon({h, -h}, {h, h}, 0.1));
  w->addPolygon(wallPolygon({h, h}, {-h, h}, 0.1));
  w->addPolygon(wallPolygon({-h, h}, {-h, -h}, 0.1));
  return w;
}

}  // namespace

TEST(Simulator, WatchdogStopsHalfASecondAfterTheLastCommand) {
  Simulator sim(room(), {}, {});
  sim.setCommand({0.2, 0.0});
  int moving_steps = 0;
  for (int i = 0; i < 100; ++i) {
    sim.step();
    if (sim.twist().v > 0.0) ++moving_steps;
  }
  EXPECT_EQ(moving_steps, 50);  // 0.5 s at 100 Hz, then stopped
  EXPECT_TRUE(sim.commandTimedOut());
  EXPECT_NEAR(sim.pose().x, 0.1, 1e-12);
  // Without any command the robot stays put.
  Simulator idle(room(), {}, {});
  idle.step();
  EXPECT_EQ(idle.twist().v, 0.0);
}

TEST(Simulator, NonFiniteCommandsAreRejectedAndStopTheRobot) {
  Simulator sim(room(), {}, {});
  sim.setCommand({0.2, 0.0});
  sim.step();
  EXPECT_GT(sim.twist().v, 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const Twist2D& bad : {Twist2D{nan, 0.0}, Twist2D{0.1, inf}, Twist2D{-inf, nan}}) {
    EXPECT_EQ(sim.setCommand(bad), CommandStatus::kRejected);
    const tb3_fsr::Pose2D before = sim.pose();
    sim.step();
    EXPECT_EQ(sim.twist().v, 0.0);
    EXPECT_EQ(sim.twist().omega, 0.0);
    EXPECT_EQ(sim.pose().x, before.x);
    EXPECT_TRUE(tb3_fsr::isFinite(sim.pose()));
  }
}

TEST(Simulator, TeleportKeepsOdometryContinuous) {
  Simulator sim(room(), {}, {0.5, 0.5, 0.2});
  for (int i = 0; i < 100; ++i) {
    sim.setCommand({0.2, 0.5});
    sim.step();
  }
  const tb3_fsr::Pose2D odom_before = sim.odomPose();
  const tb3_fsr::Pose2D target{-1.0, 2.0, -2.5};
  ASSERT_EQ(sim.teleport(target), TeleportStatus::kDone);
  EXPECT_EQ(sim.odomPose().x, odom_before.x);  // odometry does not jump
  EXPECT_EQ(sim.odomPose().y, odom_before.y);
  const tb3_fsr::Pose2D seen = tb3_fsr::compose(sim.mapToOdom(), sim.odomPose());
  EXPECT_NEAR(seen.x, target.x, 1e-12);
  EXPECT_NEAR(seen.y, target.y, 1e-12);
  EXPECT_NEAR(tb3_fsr::angleDiff(seen.theta, target.theta), 0.0, 1e-12);
  EXPECT_EQ(sim.twist().v, 0.0);
  // Into a wall, not finite, or out of the building (the room's walls span +-3.1 m): refused, nothing changes.
  EXPECT_EQ(sim.teleport({2.95, 0.0, 0.0}), TeleportStatus::kCollides);
  EXPECT_EQ(sim.teleport({NAN, 0.0, 0.0}), TeleportStatus::kNotFinite);
  EXPECT_EQ(sim.teleport({50.0, 50.0, 0.0}), TeleportStatus::kOutsideWorld);
  EXPECT_EQ(sim.teleport({0.0, -3.2, 0.0}), TeleportStatus::kOutsideWorld);
  EXPECT_EQ(sim.pose().x, target.x);
  EXPECT_EQ(sim.pose().y, target.y);
  // Reset: back at the start, stopped, no command.
  sim.setCommand({0.2, 0.0});
  sim.reset();
  EXPECT_EQ(sim.pose().x, 0.5);
  EXPECT_EQ(sim.pose().y, 0.5);
  sim.step();
  EXPECT_EQ(sim.twist().v, 0.0);
  EXPECT_THROW(Simulator(room(), {}, {2.95, 0.0, 0.0}), std::invalid_argument);
}

TEST(Simulator, LaserEveryTwentiethStepWithExactRanges) {
  Simulator sim(room(), {}, {0.0, 0.0, M_PI / 2});
  int scans = 0;
  for (int i = 1; i <= 100; ++i)
    if (sim.step()) {
      EXPECT_EQ(i % 20, 0);
      ++scans;
    }
  EXPECT_EQ(scans, 5);  // 5 Hz
  const auto ranges = sim.scan();
  ASSERT_EQ(ranges.size(), 360u);
  // The laser sits 0.032 m behind the centre, facing the robot's heading (+y): beam 0 looks at y = 3.
  EXPECT_NEAR(ranges[0], 3.032, 1e-5);
  EXPECT_NEAR(ranges[180], 2.968, 1e-5);
  EXPECT_NEAR(ranges[90], 3.0, 1e-5);  // towards -x
  // Beyond range_max: +inf (REP 117).
  EXPECT_TRUE(std::isinf(ranges[45]) && ranges[45] > 0);
}

TEST(Simulator, LaserNoiseIsSeededAndCloseReturnsAreMinusInfinity) {
  auto w = std::make_shared<PrimitiveWorld>();
  w->addPolygon(wallPolygon({1.05, -5}, {1.05, 5}, 0.1));
  SimulatorConfig c;
  c.laser.noise_stddev = 0.01;
  c.laser.seed = 7;
  Simulator a(w, c, {}), b(w, c, {});
  const auto ra = a.scan(), rb = b.scan();
  EXPECT_EQ(ra, rb);  // same seed, same noise
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int i = -20; i <= 20; ++i) {
    const int k = (i + 360) % 360;
    const double expected = 1.032 / std::cos(i * M_PI / 180);
    sum += ra[k] - expected;
    sum2 += (ra[k] - expected) * (ra[k] - expected);
    ++n;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.006);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.01, 0.005);
  // A return closer than range_min (0.12 m) is -inf: a wall 0.11 m to the right of the laser.
  auto side = std::make_shared<PrimitiveWorld>();
  side->addPolygon(wallPolygon({-5, -0.16}, {5, -0.16}, 0.1));  // face at y = -0.11
  Simulator close(side, c, {});
  const auto rc = close.scan();
  EXPECT_TRUE(std::isinf(rc[270]) && rc[270] < 0) << rc[270];
  EXPECT_NEAR(rc[240], 0.11 / std::sin(M_PI / 3), 0.04);  // 0.127 m, 60 degrees off the wall's normal
}

TEST(Simulator, OdometryNoiseGrowsWithDistanceAndIsSeeded) {
  SimulatorConfig c;
  c.odometry.enabled = true;
  c.odometry.alpha1 = 0.02;
  c.odometry.alpha2 = 0.01;
  c.odometry.alpha3 = 0.02;
  c.odometry.alpha4 = 0.005;
  // 200 runs of 1 m straight: the spread of the odometry's x error is about alpha3 = 2 cm, the
  // heading's about alpha2 = 0.01 rad, independent of the step.
  for (double step : {0.01, 0.05}) {
    c.step = step;
    double sx = 0, sx2 = 0, st2 = 0;
    const int runs = 200;
    for (int k = 0; k < runs; ++k) {
      c.odometry.seed = 1000 + k;
      Simulator sim(room(), c, {-1.0, 0.0, 0.0});
      for (int i = 0; i < std::lround(5.0 / step); ++i) {
        sim.setCommand({0.2, 0.0});
        sim.step();
      }
      ASSERT_NEAR(sim.pose().x, 0.0, 1e-9);
      const double ex = sim.odomPose().x - 1.0;
      sx += ex;
      sx2 += ex * ex;
      st2 += sim.odomPose().theta * sim.odomPose().theta;
    }
    EXPECT_NEAR(sx / runs, 0.0, 0.005) << step;
    EXPECT_NEAR(std::sqrt(sx2 / runs), 0.02, 0.004) << step;
    EXPECT_NEAR(std::sqrt(st2 / runs), 0.01, 0.002) << step;
  }
  c.odometry.seed = 5;
  Simulator a(room(), c, {}), b(room(), c, {});
  for (int i = 0; i < 50; ++i) {
    a.setCommand({0.2, 0.3});
    b.setCommand({0.2, 0.3});
    a.step();
    b.step();
  }
  EXPECT_EQ(a.odomPose().x, b.odomPose().x);
  EXPECT_NE(a.odomPose().x, tb3_fsr::relative(a.start(), a.pose()).x);
}

TEST(StepPacer, RealTimeFactorAndNoSkipping) {
  using Clock = StepPacer::Clock;
  using std::chrono::microseconds;
  using std::chrono::milliseconds;
  const Clock::time_point t0{};
  StepPacer pacer(0.01, 10.0, t0, milliseconds(10));  // a step every millisecond of wall time
  EXPECT_EQ(pacer.nextDeadline(), t0);
  EXPECT_FALSE(pacer.advance(t0 + microseconds(200)));
  EXPECT_EQ(pacer.nextDeadline(), t0 + milliseconds(1));
  // A little late (5 ms): the schedule holds, the next steps are due at once until caught up.
  EXPECT_FALSE(pacer.advance(t0 + milliseconds(6)));
  EXPECT_EQ(pacer.nextDeadline(), t0 + milliseconds(2));
  // Far behind (more than 10 ms): the schedule restarts from now; no burst, the simulation slows.
  EXPECT_TRUE(pacer.advance(t0 + milliseconds(20)));
  EXPECT_EQ(pacer.nextDeadline(), t0 + milliseconds(20));
  EXPECT_FALSE(pacer.advance(t0 + microseconds(20100)));
  EXPECT_EQ(pacer.nextDeadline(), t0 + milliseconds(21));
  StepPacer fast(0.01, 0.0, t0);
  EXPECT_FALSE(fast.advance(t0 + std::chrono::seconds(1)));
  EXPECT_EQ(fast.nextDeadline(), t0);
  EXPECT_THROW(StepPacer(0.01, -1.0), std::invalid_argument);
  EXPECT_THROW(StepPacer(0.0, 1.0), std::invalid_argument);
}
