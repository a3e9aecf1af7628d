// The collision monitor: the footprint's free travel along command arcs (against brute-force sampling), the
// zones and the speed limit, and closed loops of a full-speed command at a return ahead (the robot stops short
// of it) under the Burger's acceleration limits.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "tb3_fsr/common/limits.h"
#include "tb3_fsr/obstacles/collision_monitor.h"

namespace tb3_fsr {
namespace {

constexpr double kR = burger::kRadius;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The travel until the disc first comes within `radius` of a point, by walking the exact arc in 0.1 mm steps.
double sampledTravel(const std::vector<Point2D>& points, int direction, double k, double radius, double limit) {
  for (double s = 0.0; s <= limit; s += 1e-4) {
    const double th = k * s;
    const double x = std::abs(k) < 1e-9 ? s : std::sin(th) / k;
    const double y = std::abs(k) < 1e-9 ? 0.0 : (1.0 - std::cos(th)) / k;
    for (const Point2D& p : points)
      if (std::hypot(p.x - direction * x, p.y - direction * y) < radius) return s;
  }
  return kInf;
}

TEST(CollisionMonitor, FreeTravelStraight) {
  EXPECT_NEAR(CollisionMonitor::freeTravel({{1.0, 0.0}}, 1, 0.0, kR), 1.0 - kR, 1e-12);
  EXPECT_NEAR(CollisionMonitor::freeTravel({{1.0, 0.05}}, 1, 0.0, kR), 1.0 - std::sqrt(kR * kR - 0.0025), 1e-12);
  EXPECT_TRUE(std::isinf(CollisionMonitor::freeTravel({{1.0, 0.2}}, 1, 0.0, kR)));
  EXPECT_TRUE(std::isinf(CollisionMonitor::freeTravel({{-1.0, 0.0}}, 1, 0.0, kR)));   // behind
  EXPECT_NEAR(CollisionMonitor::freeTravel({{-1.0, 0.0}}, -1, 0.0, kR), 1.0 - kR, 1e-12);  // reversing into it
  // Touching: ahead stops at once, beside or behind is left there.
  EXPECT_EQ(CollisionMonitor::freeTravel({{0.08, 0.0}}, 1, 0.0, kR), 0.0);
  EXPECT_EQ(CollisionMonitor::freeTravel({{0.05, 0.06}}, 1, 0.0, kR), 0.0);  // 50 degrees off the way ahead
  EXPECT_TRUE(std::isinf(CollisionMonitor::freeTravel({{-0.08, 0.0}}, 1, 0.0, kR)));
  EXPECT_TRUE(std::isinf(CollisionMonitor::freeTravel({{0.01, 0.1}}, 1, 0.0, kR)));  // beside
}

TEST(CollisionMonitor, FreeTravelOnArcsMatchesSampling) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> coord(-1.5, 1.5), curv(-8.0, 8.0);
  int finite = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Point2D> pts;
    for (int i = 0; i < 12; ++i) {
      Point2D p{coord(rng), coord(rng)};
      if (std::hypot(p.x, p.y) > kR + 0.01) pts.push_back(p);
    }
    const double k = trial % 10 == 0 ? 0.0 : curv(rng);
    const int dir = trial % 2 == 0 ? 1 : -1;
    // One full turn of the arc bounds the travel (after it the disc repeats itself).
    const double limit = std::abs(k) > 1e-9 ? std::min(4.0, 2.0 * M_PI / std::abs(k)) : 4.0;
    const double exact = CollisionMonitor::freeTravel(pts, dir, k, kR);
    const double sampled = sampledTravel(pts, dir, k, kR, limit);
    if (std::isinf(sampled)) {
      EXPECT_TRUE(std::isinf(exact) || exact > limit - 1e-3) << trial;
    } else {
      ++finite;
      EXPECT_NEAR(exact, sampled, 2e-4) << "trial " << trial << " k " << k << " dir " << dir;
    }
  }
  EXPECT_GT(finite, 80);
}

TEST(CollisionMonitor, ZonesGrowWithSpeedAndTheLimitStopsWithinTheFreeTravel) {
  const CollisionMonitor m({});
  EXPECT_NEAR(m.zone(0.0, 2.5), 0.05, 1e-12);
  EXPECT_NEAR(m.zone(0.22, 2.5), 0.022 + 0.22 * 0.22 / 5.0 + 0.05, 1e-12);
  EXPECT_GT(m.zone(0.22, 0.5), m.zone(0.22, 2.5));
  for (double d : {0.06, 0.1, 0.3, 1.0}) {
    const double v = m.speedLimit(d, 0.5);
    EXPECT_NEAR(m.zone(v, 0.5), d, 1e-9) << d;
  }
  EXPECT_EQ(m.speedLimit(0.04, 0.5), 0.0);
}

TEST(CollisionMonitor, NoScanStops) {
  CollisionMonitor m({});
  SafetyDecision d = m.filter({0.2, 0.0}, {}, 0.0, 1.0);
  EXPECT_EQ(d.state, SafetyState::kStopped);
  EXPECT_EQ(d.command.v, 0.0);
  EXPECT_EQ(d.reason, "no scan yet");
  m.setScan({}, 1.0);
  EXPECT_EQ(m.filter({0.2, 0.1}, {}, 0.0, 1.4).state, SafetyState::kClear);
  d = m.filter({0.2, 0.1}, {}, 0.0, 1.6);
  EXPECT_EQ(d.state, SafetyState::kStopped);
  EXPECT_EQ(d.command.omega, 0.0);
  EXPECT_NE(d.reason.find("no scan for 0.60 s"), std::string::npos) << d.reason;
}

TEST(CollisionMonitor, TurningOnTheSpotAndDrivingAwayPass) {
  CollisionMonitor m({});
  m.setScan({{0.1, 0.0}}, 0.0);  // touching, ahead
  EXPECT_EQ(m.filter({0.0, 1.0}, {}, 0.0, 0.1).command.omega, 1.0);
  const SafetyDecision back = m.filter({-0.1, 0.0}, {}, 0.0, 0.1);
  EXPECT_EQ(back.state, SafetyState::kClear);
  EXPECT_EQ(back.command.v, -0.1);
  EXPECT_EQ(m.filter({0.1, 0.0}, {}, 0.0, 0.1).state, SafetyState::kStopped);
}

TEST(CollisionMonitor, AStopForAReturnLetsTheTurnThroughOnceTheRobotStands) {
  CollisionMonitor m({});
  m.setScan({{0.1, 0.0}}, 0.0);  // touching, ahead
  // I/O linearization next to a person: a little forward, mostly turning.
  SafetyDecision d = m.filter({0.05, -1.4}, {}, 0.0, 0.1);
  EXPECT_EQ(d.state, SafetyState::kStopped);
  EXPECT_EQ(d.command.v, 0.0);
  EXPECT_EQ(d.command.omega, -1.4);
  // Still braking: nothing goes through.
  d = m.filter({0.05, -1.4}, {}, 0.1, 0.1);
  EXPECT_EQ(d.state, SafetyState::kStopped);
  EXPECT_EQ(d.command.v, 0.0);
  EXPECT_EQ(d.command.omega, 0.0);
}

TEST(CollisionMonitor, SlowingKeepsTheCurvature) {
  CollisionMonitor m({});
  m.setScan({{0.20, 0.0}}, 0.0);
  const SafetyDecision d = m.filter({0.22, 0.3}, {}, 0.0, 0.0);
  ASSERT_EQ(d.state, SafetyState::kSlowing) << d.reason;
  EXPECT_LT(d.command.v, 0.22);
  EXPECT_NEAR(d.command.omega / d.command.v, 0.3 / 0.22, 1e-9);
  EXPECT_NEAR(d.command.v, d.speed_limit, 1e-12);
}

// Drives the Burger (acceleration-limited like the simulator, 100 Hz) with `command` through the monitor, the
// returns fixed in the world and rescanned at 5 Hz; returns the closest approach of the footprint's edge.
double closedLoop(const std::vector<Point2D>& returns, const Twist2D& command, double seconds,
                  SafetyState* final_state = nullptr) {
  CollisionMonitor m({});
  Pose2D pose;
  Twist2D twist;
  double closest = kInf;
  SafetyDecision d;
  for (int k = 0; k < static_cast<int>(seconds * 100); ++k) {
    const double t = 0.01 * k;
    if (k % 20 == 0) m.setScan(returns, t);
    d = m.filter(command, pose, twist.v, t);
    twist = limitAcceleration(d.command, twist, 0.01, AccelerationLimits{}).twist;
    pose = integrateArc(pose, twist, 0.01);
    for (const Point2D& p : returns) closest = std::min(closest, distance(position(pose), p) - kR);
  }
  if (final_state != nullptr) *final_state = d.state;
  return closest;
}

TEST(CollisionMonitor, AFullSpeedCommandStopsShortOfAReturnAhead) {
  for (double gap : {0.05, 0.1, 0.3, 1.0}) {
    SafetyState state;
    const double closest = closedLoop({{kR + gap, 0.0}}, {0.22, 0.0}, 8.0, &state);
    EXPECT_GT(closest, 0.0) << gap;
    EXPECT_EQ(state, SafetyState::kStopped) << gap;
    if (gap > 0.1) {
      EXPECT_NEAR(closest, 0.05, 0.01) << gap;  // it creeps up to the margin
    }
  }
  // On an arc, and backwards.
  EXPECT_GT(closedLoop({{0.4, 0.25}}, {0.22, 1.0}, 8.0), 0.0);
  EXPECT_GT(closedLoop({{-0.4, 0.0}}, {-0.22, 0.0}, 8.0), 0.0);
}

TEST(CollisionMonitor, AReturnAppearingInsideTheStopZoneStopsAtOnce) {
  CollisionMonitor m({});
  m.setScan({}, 0.0);
  EXPECT_EQ(m.filter({0.22, 0.0}, {}, 0.22, 0.0).state, SafetyState::kClear);
  m.setScan({{kR + 0.06, 0.0}}, 0.2);  // a person steps in front
  const SafetyDecision d = m.filter({0.22, 0.0}, {}, 0.22, 0.2);
  EXPECT_EQ(d.state, SafetyState::kStopped);
  EXPECT_EQ(d.command.v, 0.0);
  EXPECT_NE(d.reason.find("stop zone"), std::string::npos) << d.reason;
  // The robot's motion since the scan counts: the same return seen 10 cm before, after 10 cm of travel.
  m.setScan({{kR + 0.16, 0.0}}, 0.4);
  EXPECT_EQ(m.filter({0.22, 0.0}, {0.1, 0.0, 0.0}, 0.22, 0.45).state, SafetyState::kStopped);
}

TEST(CollisionMonitor, BadParametersAreNamed) {
  CollisionMonitorParams p;
  p.slow_decel = 3.0;
  EXPECT_NE(validate(p).find("slow_decel"), std::string::npos);
  p = {};
  p.scan_timeout = 0.0;
  EXPECT_THROW(CollisionMonitor{p}, std::invalid_argument);
}

}  // namespace
}  // namespace tb3_fsr
