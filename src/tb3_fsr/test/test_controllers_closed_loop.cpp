// Both controllers in closed loop with the unicycle model (exact arcs, 100 Hz), no ROS: goal within 5 mm and
// 1 deg, the axle within 0.05 m of the planned route, limits at every step, one zero command then silence,
// NaN inputs, empty and replaced plans, the final-approach timeout, and the clock pausing on a stale pose.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tb3_fsr/common/path.h"
#include "tb3_fsr/control/tracking_controller.h"
#include "tb3_fsr/control/waypoint_controller.h"
#include "tb3_fsr/tools/closed_loop.h"

using namespace tb3_fsr;

namespace {
constexpr double kDt = 0.01;
constexpr double kDeg = M_PI / 180.0;

// Plans as /plan carries them (planPoses).
std::vector<Pose2D> lPath() { return planPoses({{0.0, 0.0}, {2.0, 0.0}, {2.0, 1.5}}, 0.0, M_PI / 2); }
std::vector<Pose2D> polyline() {
  return planPoses({{0.0, 0.0}, {1.5, 0.0}, {2.5, 1.2}, {4.0, 1.2}, {4.3, -0.3}}, 0.5, -2.5);
}

void expectGoalReached(const ClosedLoopResult& r, double max_cross_track = 0.05) {
  EXPECT_EQ(r.state, ControllerState::kGoalReached) << r.message;
  EXPECT_LE(r.final_position_error, 0.005);
  EXPECT_LE(std::abs(r.final_heading_error), kDeg);
  EXPECT_LE(r.max_cross_track, max_cross_track);
  EXPECT_TRUE(r.limits_held);
  EXPECT_TRUE(r.stop_command_sent);
  EXPECT_TRUE(r.silent_after_end);
}
}  // namespace

TEST(WaypointPosture, FollowsAnLShapedPath) {
  WaypointPostureController c(PathControllerParams{}, WaypointParams{});
  std::vector<std::size_t> waypoints;
  const ClosedLoopResult r = runClosedLoop(c, lPath(), lPath().front(), kDt, 120.0, [&](const ClosedLoopStep& s) {
    if (waypoints.empty() || waypoints.back() != c.waypointIndex()) waypoints.push_back(c.waypointIndex());
    // Forward only: posture regulation keeps v >= 0 when it starts facing the vertex.
    EXPECT_GE(s.output.command.v, -1e-12);
  });
  expectGoalReached(r);
  EXPECT_EQ(waypoints, (std::vector<std::size_t>{1, 2}));
  EXPECT_GT(r.limited_steps, 0u);
  EXPECT_LE(r.time, 2.0 * r.lower_bound_time);  // measured 1.30 (bench_controllers, corner_left)
}

TEST(WaypointPosture, SeededStartPosesAroundAnLShapedPath) {
  // The robot is rarely exactly on pose 0: random offsets and headings (seeded).
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> offset(-0.01, 0.01), heading(-M_PI, M_PI);
  for (int i = 0; i < 8; ++i) {
    const Pose2D start{offset(rng), offset(rng), heading(rng)};
    WaypointPostureController c(PathControllerParams{}, WaypointParams{});
    expectGoalReached(runClosedLoop(c, lPath(), start, kDt, 120.0));
  }
}

TEST(WaypointPosture, SeedGainsReachTheGoalSlowly) {
  PathControllerParams common;
  common.final_gains = kSeedPostureGains;
  common.final_approach_timeout = 400.0;
  WaypointParams wp;
  wp.gains = kSeedPostureGains;
  WaypointPostureController c(common, wp);
  const ClosedLoopResult r = runClosedLoop(c, lPath(), lPath().front(), kDt, 600.0);
  expectGoalReached(r);
  EXPECT_GT(r.time, 2.5 * r.lower_bound_time);  // measured 3.3: v falls with rho
}

TEST(IoLinearizationTracking, TracksAStraightLine) {
  IoLinearizationController c(PathControllerParams{}, TrackingParams{});
  const std::vector<Pose2D> plan = planPoses({{0.0, 0.0}, {3.0, 0.0}}, 0.0, 0.0);
  double max_b_error = 0.0;
  const ClosedLoopResult r = runClosedLoop(c, plan, plan.front(), kDt, 60.0, [&](const ClosedLoopStep& s) {
    if (s.output.state == ControllerState::kTracking) max_b_error = std::max(max_b_error, s.output.reference.b_error);
  });
  expectGoalReached(r, 0.005);
  EXPECT_LE(max_b_error, 0.005);
  EXPECT_EQ(r.limited_steps, 0u);
  EXPECT_LE(r.time, 1.3 * r.lower_bound_time);
}

TEST(IoLinearizationTracking, TracksAPolyline) {
  IoLinearizationController c(PathControllerParams{}, TrackingParams{});
  const std::vector<Pose2D> plan = polyline();
  double max_b_error = 0.0;
  const ClosedLoopResult r = runClosedLoop(c, plan, plan.front(), kDt, 120.0, [&](const ClosedLoopStep& s) {
    if (s.output.state == ControllerState::kTracking) max_b_error = std::max(max_b_error, s.output.reference.b_error);
  });
  expectGoalReached(r);
  EXPECT_LE(max_b_error, 0.01);
  EXPECT_LE(r.time, 2.0 * r.lower_bound_time);
}

TEST(IoLinearizationTracking, SwitchesToPostureRegulationWithALaggingDrive) {
  // A drive that answers with a first-order lag (0.15 s) and 5 % slow on omega: tracking leaves a residual
  // that the posture law removes.
  IoLinearizationController c(PathControllerParams{}, TrackingParams{});
  const std::vector<Pose2D> plan = polyline();
  std::vector<ControllerState> states;
  double offset_at_switch = -1.0;
  const ClosedLoopResult r = runClosedLoop(
      c, plan, plan.front(), kDt, 120.0,
      [&](const ClosedLoopStep& s) {
        if (states.empty() || states.back() != s.output.state) {
          if (s.output.state == ControllerState::kFinalApproach) offset_at_switch = distance(s.pose, plan.back());
          states.push_back(s.output.state);
        }
      },
      [state = Twist2D{}](const Twist2D& t) mutable {
        const double a = kDt / 0.15;
        state = {state.v + a * (t.v - state.v), state.omega + a * (0.95 * t.omega - state.omega)};
        return state;
      });
  expectGoalReached(r);
  EXPECT_EQ(states, (std::vector<ControllerState>{ControllerState::kTracking, ControllerState::kFinalApproach,
                                                   ControllerState::kGoalReached}));
  EXPECT_GT(offset_at_switch, 0.0);
}

TEST(IoLinearizationTracking, StartsFromOffsetPosesAndStaysNearThePath) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> offset(-0.01, 0.01), heading(-M_PI, M_PI);
  for (int i = 0; i < 8; ++i) {
    const Pose2D start{offset(rng), offset(rng), heading(rng)};
    IoLinearizationController c(PathControllerParams{}, TrackingParams{});
    expectGoalReached(runClosedLoop(c, polyline(), start, kDt, 120.0));
  }
}

TEST(PathController, NonFinitePoseGivesZeroCommandAndKeepsThePlan) {
  IoLinearizationController c(PathControllerParams{}, TrackingParams{});
  c.setPlan(lPath(), lPath().front(), 0.0);
  c.step(lPath().front(), 0.0);
  const ControlOutput bad = c.step({std::nan(""), 0.0, 0.0}, 0.01);
  EXPECT_TRUE(bad.pose_invalid);
  EXPECT_TRUE(bad.publish);
  EXPECT_EQ(bad.command.v, 0.0);
  EXPECT_EQ(bad.command.omega, 0.0);
  EXPECT_EQ(bad.state, ControllerState::kTracking);
  const ControlOutput bad_time = c.step(lPath().front(), std::nan(""));
  EXPECT_EQ(bad_time.command.v, 0.0);
  EXPECT_TRUE(c.active());
  // It goes on once the pose is good again.
  const ControlOutput good = c.step(lPath().front(), 0.5);
  EXPECT_TRUE(std::isfinite(good.command.v) && std::isfinite(good.command.omega));
}

TEST(PathController, NonFinitePlanFailsWithOneZeroCommand) {
  WaypointPostureController c(PathControllerParams{}, WaypointParams{});
  std::vector<Pose2D> plan = lPath();
  plan[1].y = std::nan("");
  c.setPlan(plan, plan.front(), 0.0);
  EXPECT_EQ(c.state(), ControllerState::kFailed);
  EXPECT_NE(c.message().find("pose 1"), std::string::npos) << c.message();
  const ControlOutput first = c.step(plan.front(), 0.01);
  EXPECT_TRUE(first.publish);
  EXPECT_TRUE(first.state_changed);
  EXPECT_EQ(first.command.v, 0.0);
  EXPECT_EQ(first.command.omega, 0.0);
  EXPECT_FALSE(c.step(plan.front(), 0.02).publish);
}

TEST(PathController, EmptyPlanStopsAndNewPlanReplacesTheOld) {
  WaypointPostureController c(PathControllerParams{}, WaypointParams{});
  // Idle from the start: silent.
  EXPECT_FALSE(c.step({}, 0.0).publish);
  c.setPlan(lPath(), lPath().front(), 0.0);
  Pose2D pose = lPath().front();
  for (int k = 1; k < 300; ++k) pose = integrateArc(pose, c.step(pose, k * kDt).command, kDt);
  EXPECT_GT(pose.x, 0.2);
  // An empty plan: IDLE, one zero command, silence.
  c.setPlan({}, pose, 3.0);
  EXPECT_EQ(c.state(), ControllerState::kIdle);
  const ControlOutput stop = c.step(pose, 3.01);
  EXPECT_TRUE(stop.publish);
  EXPECT_EQ(stop.command.v, 0.0);
  EXPECT_FALSE(c.step(pose, 3.02).publish);
  // A new plan from where the robot is replaces the old one and is driven to its own goal.
  const std::vector<Pose2D> back = planPoses({{pose.x, pose.y}, {0.0, 0.5}}, pose.theta, M_PI);
  const ClosedLoopResult r = runClosedLoop(c, back, pose, kDt, 60.0);
  expectGoalReached(r);
  EXPECT_NEAR(r.final_pose.x, 0.0, 0.005);
  EXPECT_NEAR(r.final_pose.y, 0.5, 0.005);
}

TEST(PathController, FinalApproachTimeoutFails) {
  PathControllerParams common;
  common.final_gains = kSeedPostureGains;  // needs minutes to settle the heading
  common.final_approach_timeout = 5.0;
  WaypointParams wp;
  wp.gains = kSeedPostureGains;
  WaypointPostureController c(common, wp);
  const std::vector<Pose2D> plan = planPoses({{0.0, 0.0}, {0.5, 0.0}}, 0.0, M_PI / 2);
  const ClosedLoopResult r = runClosedLoop(c, plan, plan.front(), kDt, 300.0);
  EXPECT_EQ(r.state, ControllerState::kFailed);
  EXPECT_NE(r.message.find("final approach timed out"), std::string::npos) << r.message;
  EXPECT_TRUE(r.stop_command_sent);
  EXPECT_TRUE(r.silent_after_end);
}

TEST(PathController, StalePoseStopsTheReferenceClock) {
  IoLinearizationController c(PathControllerParams{}, TrackingParams{});
  const std::vector<Pose2D> plan = planPoses({{0.0, 0.0}, {3.0, 0.0}}, 0.0, 0.0);
  c.setPlan(plan, plan.front(), 0.0);
  Pose2D pose = plan.front();
  ControlOutput out;
  for (int k = 0; k <= 100; ++k) {
    out = c.step(pose, k * kDt);
    pose = integrateArc(pose, out.command, kDt);
  }
  const double before = out.reference.b_reference.x;
  // Two seconds without a step (no pose): the reference resumes where it was, not 0.4 m further.
  out = c.step(pose, 1.0 + 2.0);
  EXPECT_LE(out.reference.b_reference.x - before, TrackingParams{}.trajectory.max_speed * PathControllerParams{}.max_time_gap + 1e-9);
}
