// Both controllers in closed loop with the unicycle model (exact arcs, 100 Hz, the Burger's acceleration limits
// on the drive), no ROS: goal within 5 mm and 1 deg where the robot comes to rest, the axle within 0.05 m of
// the planned route (the tracking controller: within its corner blends' max_deviation), velocity and
// acceleration limits at every step; the continuous reference without a stop, B within 1 cm, within 1.10 x the
// lower bound of the time and inside a costmap's free cells; the seed's configuration (profile report); one zero command then silence, NaN
// inputs, empty and replaced plans, the final-approach timeout, the clock pausing on a stale pose; and the
// faults of issue 11: no progress, the goal declared while still moving, a new plan while driving.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "tb3_fsr/common/path.h"
#include "tb3_fsr/control/tracking_controller.h"
#include "tb3_fsr/control/progress_monitor.h"
#include "tb3_fsr/control/waypoint_controller.h"
#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/tools/closed_loop.h"

using namespace tb3_fsr;

namespace {
constexpr double kDt = 0.01;
constexpr double kDeg = M_PI / 180.0;

// The tracking controller's axle cuts each corner by at most its blends' max_deviation, plus its tracking error.
const double kTrackingCrossTrack = BlendParams{}.max_deviation + 0.005;

// Plans as /plan carries them (planPoses).
std::vector<Pose2D> lPath() { return planPoses({{0.0, 0.0}, {2.0, 0.0}, {2.0, 1.5}}, 0.0, M_PI / 2); }
std::vector<Pose2D> polyline() {
  return planPoses({{0.0, 0.0}, {1.5, 0.0}, {2.5, 1.2}, {4.0, 1.2}, {4.3, -0.3}}, 0.5, -2.5);
}

// Either controller with the default parameters: I/O linearization when `tracking`, else posture regulation.
std::unique_ptr<PathController> defaultController(bool tracking) {
  if (tracking) return std::make_unique<IoLinearizationController>(PathControllerParams{}, TrackingParams{});
  return std::make_unique<WaypointPostureController>(PathControllerParams{}, WaypointParams{});
}

void expectGoalReached(const ClosedLoopResult& r, double max_cross_track = 0.05) {
  EXPECT_EQ(r.state, ControllerState::kGoalReached) << r.message;
  EXPECT_LE(r.final_position_error, 0.005);
  EXPECT_LE(std::abs(r.final_heading_error), kDeg);
  EXPECT_LE(r.max_cross_track, max_cross_track);
  EXPECT_TRUE(r.limits_held);
  EXPECT_TRUE(r.accel_held) << r.max_linear_accel_cmd << " m/s^2, " << r.max_angular_accel_cmd << " rad/s^2";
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
  expectGoalReached(r, kTrackingCrossTrack);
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
  expectGoalReached(r, kTrackingCrossTrack);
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
    expectGoalReached(runClosedLoop(c, polyline(), start, kDt, 120.0), kTrackingCrossTrack);
  }
}

TEST(PathController, NonFinitePoseGivesZeroCommandAndKeepsThePlan) {
  IoLinearizationController c(PathControllerParams{}, TrackingParams{});
  c.setPlan(lPath(), lPath().front(), 0.0);
  c.step(lPath().front(), {}, 0.0);
  const ControlOutput bad = c.step({std::nan(""), 0.0, 0.0}, {}, 0.01);
  EXPECT_TRUE(bad.pose_invalid);
  EXPECT_TRUE(bad.publish);
  EXPECT_EQ(bad.command.v, 0.0);
  EXPECT_EQ(bad.command.omega, 0.0);
  EXPECT_EQ(bad.state, ControllerState::kTracking);
  const ControlOutput bad_time = c.step(lPath().front(), {}, std::nan(""));
  EXPECT_EQ(bad_time.command.v, 0.0);
  EXPECT_TRUE(c.active());
  // It goes on once the pose is good again.
  const ControlOutput good = c.step(lPath().front(), {}, 0.5);
  EXPECT_TRUE(std::isfinite(good.command.v) && std::isfinite(good.command.omega));
}

TEST(PathController, NonFinitePlanFailsWithOneZeroCommand) {
  WaypointPostureController c(PathControllerParams{}, WaypointParams{});
  std::vector<Pose2D> plan = lPath();
  plan[1].y = std::nan("");
  c.setPlan(plan, plan.front(), 0.0);
  EXPECT_EQ(c.state(), ControllerState::kFailed);
  EXPECT_NE(c.message().find("pose 1"), std::string::npos) << c.message();
  const ControlOutput first = c.step(plan.front(), {}, 0.01);
  EXPECT_TRUE(first.publish);
  EXPECT_TRUE(first.state_changed);
  EXPECT_EQ(first.command.v, 0.0);
  EXPECT_EQ(first.command.omega, 0.0);
  EXPECT_FALSE(c.step(plan.front(), {}, 0.02).publish);
}

TEST(PathController, EmptyPlanStopsAndNewPlanReplacesTheOld) {
  WaypointPostureController c(PathControllerParams{}, WaypointParams{});
  // Idle from the start: silent.
  EXPECT_FALSE(c.step({}, {}, 0.0).publish);
  c.setPlan(lPath(), lPath().front(), 0.0);
  Pose2D pose = lPath().front();
  for (int k = 1; k < 300; ++k) pose = integrateArc(pose, c.step(pose, {}, k * kDt).command, kDt);
  EXPECT_GT(pose.x, 0.2);
  // An empty plan while driving (0.22 m/s): IDLE, the commands slow down to zero within the acceleration
  // limits (9 steps at 2.5 m/s^2), the last one zero, then silence.
  Twist2D last = c.step(pose, {}, 2.99).command;
  ASSERT_GT(last.v, 0.2);
  c.setPlan({}, pose, 3.0);
  EXPECT_EQ(c.state(), ControllerState::kIdle);
  int k = 1;
  for (; k < 20; ++k) {
    const ControlOutput out = c.step(pose, {}, 3.0 + k * kDt);
    ASSERT_TRUE(out.publish) << k;
    EXPECT_TRUE(withinAcceleration(last, out.command, kDt)) << k;
    last = out.command;
    if (last.v == 0.0 && last.omega == 0.0) break;
  }
  EXPECT_EQ(k, 9);
  EXPECT_FALSE(c.step(pose, {}, 3.0 + (k + 1) * kDt).publish);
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
    out = c.step(pose, {}, k * kDt);
    pose = integrateArc(pose, out.command, kDt);
  }
  const double before = out.reference.b_reference.x;
  // Two seconds without a step (no pose): the reference resumes where it was, not 0.4 m further.
  out = c.step(pose, {}, 1.0 + 2.0);
  EXPECT_LE(out.reference.b_reference.x - before, TrackingParams{}.trajectory.max_speed * PathControllerParams{}.max_time_gap + 1e-9);
}

// --- Issue 11 item 14: both controllers plan within the acceleration limits.

TEST(AccelerationLimits, PostureRegulationRampsEveryLeg) {
  WaypointPostureController c(PathControllerParams{}, WaypointParams{});
  int ramps = 0;
  double last_v = 0.0;
  const ClosedLoopResult r = runClosedLoop(c, polyline(), polyline().front(), kDt, 120.0, [&](const ClosedLoopStep& s) {
    if (last_v == 0.0 && s.output.command.v > 0.0) ++ramps;
    last_v = s.output.command.v;
  });
  expectGoalReached(r);
  EXPECT_GE(ramps, 4);  // starts from rest on every leg
  EXPECT_LE(r.max_linear_accel_cmd, burger::kMaxLinearAccel + 1e-9);
  EXPECT_LE(r.max_angular_accel_cmd, burger::kMaxAngularAccel + 1e-9);
}

TEST(AccelerationLimits, TurnsOnTheSpotBrakeWithoutOvershoot) {
  // A half turn at the start: the braking curve ends it within the turn tolerance, without turning back.
  WaypointPostureController c(PathControllerParams{}, WaypointParams{});
  const std::vector<Pose2D> plan = planPoses({{0.0, 0.0}, {-1.0, 0.0}}, 0.0, M_PI);
  int omega_reversals = 0;
  double last_w = 0.0;
  const ClosedLoopResult r = runClosedLoop(c, plan, plan.front(), kDt, 60.0, [&](const ClosedLoopStep& s) {
    const double w = s.output.command.omega;
    if (s.output.state == ControllerState::kTracking && w * last_w < 0.0 && std::abs(w - last_w) > 0.01)
      ++omega_reversals;
    if (w != 0.0) last_w = w;
  });
  expectGoalReached(r);
  EXPECT_EQ(omega_reversals, 0);
}

TEST(AccelerationLimits, TheFinalTurnFollowsItsProfile) {
  // A plan that only turns, by 150 deg: the final turn's rest-to-rest profile (turn_acceleration 3, 0.9 of
  // 2.84 rad/s) takes 2.59 / 2.556 + 2.556 / 3 = 1.87 s; the feedback alone (gain 4 below 11 deg) needed about
  // 1 s more. Then the goal is declared after rest.duration at rest.
  for (bool tracking : {false, true}) {
    const std::unique_ptr<PathController> c = defaultController(tracking);
    const std::vector<Pose2D> plan{{1.0, 1.0, 0.0}, {1.0, 1.0, 150.0 * kDeg}};
    int omega_reversals = 0;
    double last_w = 0.0;
    const ClosedLoopResult r = runClosedLoop(*c, plan, plan.front(), kDt, 60.0, [&](const ClosedLoopStep& s) {
      const double w = s.output.command.omega;
      if (w * last_w < 0.0) ++omega_reversals;
      if (w != 0.0) last_w = w;
    });
    expectGoalReached(r);
    EXPECT_LE(r.time, 2.05) << c->name();
    EXPECT_LE(std::abs(r.final_heading_error), 0.2 * kDeg + 1e-9) << c->name();
    EXPECT_EQ(omega_reversals, 0) << c->name();
  }
}

TEST(AccelerationLimits, NewPlanWhileDrivingSlowsDownWithinTheLimits) {
  // Today a new plan dropped I/O linearization from 0.20 to 0 m/s in one step.
  IoLinearizationController c(PathControllerParams{}, TrackingParams{});
  const std::vector<Pose2D> first = planPoses({{0.0, 0.0}, {3.0, 0.0}}, 0.0, 0.0);
  c.setPlan(first, first.front(), 0.0);
  Pose2D pose = first.front();
  Twist2D velocity, command;
  int k = 0;
  for (; k < 600; ++k) {  // 6 s: cruising at 0.2 m/s
    command = c.step(pose, velocity, k * kDt).command;
    velocity = limitAcceleration(command, velocity, kDt).twist;
    pose = integrateArc(pose, velocity, kDt);
  }
  ASSERT_GT(command.v, 0.19);
  const std::vector<Pose2D> second = planPoses({{pose.x, pose.y}, {pose.x, pose.y + 1.0}}, pose.theta, M_PI / 2);
  c.setPlan(second, pose, k * kDt);
  for (int i = 0; i < 100; ++i, ++k) {
    const Twist2D next = c.step(pose, velocity, k * kDt).command;
    EXPECT_TRUE(withinAcceleration(command, next, kDt)) << i << ": " << command.v << " -> " << next.v;
    command = next;
    velocity = limitAcceleration(command, velocity, kDt).twist;
    pose = integrateArc(pose, velocity, kDt);
  }
}

TEST(AccelerationLimits, TrajectoryAccelerationsBeyondTheRobotAreRefused) {
  TrackingParams p;
  EXPECT_EQ(validate(p, VelocityLimits{}), "");
  p.trajectory.max_turn_acceleration = 6.0;  // the old default
  EXPECT_NE(validate(p, VelocityLimits{}).find("max_turn_acceleration"), std::string::npos);
  PathControllerParams common;
  common.turn_acceleration = 4.0;
  EXPECT_NE(validate(common).find("turn_acceleration"), std::string::npos);
}

// --- Issue 11 item 6: no progress ends the plan.

TEST(NoProgress, BlockedRobotFailsAfterTheProgressTimeout) {
  // The drive does not move (against an obstacle): today posture regulation stays TRACKING for ever and I/O
  // linearization fails only after its trajectory plus settle_timeout.
  const Actuator blocked = [](const Twist2D&) { return Twist2D{}; };
  WaypointPostureController posture(PathControllerParams{}, WaypointParams{});
  IoLinearizationController iofl(PathControllerParams{}, TrackingParams{});
  for (PathController* c : {static_cast<PathController*>(&posture), static_cast<PathController*>(&iofl)}) {
    const ClosedLoopResult r = runClosedLoop(*c, lPath(), lPath().front(), kDt, 200.0, {}, blocked);
    EXPECT_EQ(r.state, ControllerState::kFailed) << c->name();
    EXPECT_NE(r.message.find("no progress for 10.0 s at (0.000, 0.000)"), std::string::npos) << r.message;
    EXPECT_NEAR(r.time, 10.0, 0.05) << c->name();
    EXPECT_TRUE(r.stop_command_sent);
    EXPECT_TRUE(r.silent_after_end);
  }
}

TEST(NoProgress, StuckHalfWayFailsThere) {
  // A wall across the first leg at x = 1: the drive stops the robot there (it still turns).
  WaypointPostureController c(PathControllerParams{}, WaypointParams{});
  Pose2D pose = lPath().front();
  Twist2D velocity;
  c.setPlan(lPath(), pose, 0.0);
  double t = 0.0;
  for (; t < 100.0 && c.active(); t += kDt) {
    const Twist2D command = c.step(pose, velocity, t).command;
    velocity = limitAcceleration(command, velocity, kDt).twist;
    const Pose2D next = integrateArc(pose, velocity, kDt);
    if (next.x > 1.0) velocity.v = 0.0;
    pose = integrateArc(pose, velocity, kDt);
  }
  EXPECT_EQ(c.state(), ControllerState::kFailed);
  EXPECT_NE(c.message().find("no progress for 10.0 s at (1.000"), std::string::npos) << c.message();
  EXPECT_LT(t, 1.0 / 0.22 + 10.5);
}

TEST(NoProgress, MonitorCountsDistanceAndHeading) {
  ProgressMonitor m;
  m.start();
  EXPECT_FALSE(m.update(2.0, 0.5, 0.01));
  for (int i = 0; i < 999; ++i) EXPECT_FALSE(m.update(2.0 - 0.009, 0.5 - 0.017, 0.01));  // < 1 cm, < 1 deg
  EXPECT_TRUE(m.update(2.0, 0.5, 0.01));
  m.start();
  EXPECT_FALSE(m.update(2.0, 0.5, 0.01));
  for (int i = 0; i < 500; ++i) EXPECT_FALSE(m.update(2.0, 0.5, 0.01));
  EXPECT_FALSE(m.update(2.0, 0.5 - 0.018, 0.01));  // a turn of a degree is progress
  EXPECT_NEAR(m.stalled(), 0.0, 1e-12);
  for (int i = 0; i < 500; ++i) EXPECT_FALSE(m.update(2.0, 0.48, 0.01));
  EXPECT_FALSE(m.update(1.989, 0.48, 0.01));  // a centimetre along the route too
  EXPECT_NEAR(m.stalled(), 0.0, 1e-12);
  // A new target: the heading error jumps up (not progress), and turning it down by a degree is.
  for (int i = 0; i < 500; ++i) EXPECT_FALSE(m.update(1.989, 0.01, 0.01));
  EXPECT_FALSE(m.update(1.989, 2.0, 0.01));
  EXPECT_GT(m.stalled(), 4.9);
  EXPECT_FALSE(m.update(1.989, 2.0 - 0.018, 0.01));
  EXPECT_NEAR(m.stalled(), 0.0, 1e-12);
}

// --- Issue 11 item 7: the goal is reached at rest.

TEST(GoalAtRest, LaggingDriveStopsBeforeTheGoalIsDeclared) {
  // A drive that answers with a first-order lag (0.3 s): when the errors first fall within tolerance the robot
  // still turns; declared then, it would come to rest outside the tolerance.
  for (bool tracking : {false, true}) {
    const std::unique_ptr<PathController> c = defaultController(tracking);
    Twist2D at_end{1.0, 1.0};
    const ClosedLoopResult r = runClosedLoop(
        *c, lPath(), lPath().front(), kDt, 200.0,
        [&](const ClosedLoopStep& s) {
          if (s.output.state_changed && s.output.state == ControllerState::kGoalReached) at_end = s.velocity;
        },
        [state = Twist2D{}](const Twist2D& t) mutable {
          const double a = kDt / 0.3;
          state = {state.v + a * (t.v - state.v), state.omega + a * (t.omega - state.omega)};
          return state;
        });
    EXPECT_EQ(r.state, ControllerState::kGoalReached) << r.message;
    EXPECT_LE(std::abs(at_end.v), PathControllerParams{}.rest.linear) << c->name();
    EXPECT_LE(std::abs(at_end.omega), PathControllerParams{}.rest.angular) << c->name();
    // Where it comes to rest (the drive's lag runs out after the zero command): still within tolerance.
    EXPECT_LE(r.final_position_error, 0.005) << c->name();
    EXPECT_LE(std::abs(r.final_heading_error), kDeg) << c->name();
  }
}

// --- Issue 11 item 11 (the core half): in an ideal loop I/O linearization tracks within half a millimetre.

TEST(IoLinearizationTracking, IdealLoopTracksWithinHalfAMillimetre) {
  IoLinearizationController c(PathControllerParams{}, TrackingParams{});
  double max_b_error = 0.0;
  const ClosedLoopResult r = runClosedLoop(c, polyline(), polyline().front(), kDt, 120.0, [&](const ClosedLoopStep& s) {
    if (s.output.state == ControllerState::kTracking) max_b_error = std::max(max_b_error, s.output.reference.b_error);
  });
  expectGoalReached(r, kTrackingCrossTrack);
  EXPECT_LE(max_b_error, 0.0005);
}

// --- Issue 15: a tracking reference that keeps moving; the seed's configuration.

TEST(ContinuousReference, NoStopWithinTheTimeTargetAndOneCentimetre) {
  for (const std::vector<Pose2D>& plan : {polyline(), lPath()}) {
    IoLinearizationController c(PathControllerParams{}, TrackingParams{});
    double max_b_error = 0.0;
    const ClosedLoopResult r = runClosedLoop(c, plan, plan.front(), kDt, 120.0, [&](const ClosedLoopStep& s) {
      if (s.output.state == ControllerState::kTracking) max_b_error = std::max(max_b_error, s.output.reference.b_error);
    });
    expectGoalReached(r, kTrackingCrossTrack);
    EXPECT_EQ(r.stops, 0);
    EXPECT_LE(max_b_error, 0.01);
    EXPECT_LE(r.time, 1.10 * r.lower_bound_time);
    EXPECT_EQ(r.velocity_sign_changes, 0);
  }
}

TEST(ContinuousReference, ADeadEndIsNotAStall) {
  // A tree's dead end (unshortcut BiRRT): out 3 m, a cusp, and back 3 m just beside the way out. The progress
  // test follows the robot along the route; snapped to the way out the length left would grow for 14 s.
  const std::vector<Pose2D> plan = planPoses({{0.0, 0.0}, {3.0, 0.0}, {0.0, 0.15}}, 0.0, M_PI);
  IoLinearizationController c(PathControllerParams{}, TrackingParams{});
  expectGoalReached(runClosedLoop(c, plan, plan.front(), kDt, 120.0), kTrackingCrossTrack);
}

TEST(NoProgress, ARouteThatPassesCloseToItselfIsNotAStall) {
  // An unshortcut tree route (compare_connections, seed 4, K = 1, R = 0): a dead end whose way back passes 0.1 m
  // from the way out, then a turn of 117 degrees towards the next vertex. Both controllers reach the goal.
  const std::vector<Pose2D> plan = planPoses({{-1.93, -2.04}, {-2.26, -2.68}, {-2.53, -3.43}, {-2.81, -3.05},
                                              {-2.04, -2.84}, {-1.92, -2.66}, {-2.08, -2.06}}, -2.37, 0.0);
  WaypointPostureController posture(PathControllerParams{}, WaypointParams{});
  IoLinearizationController iofl(PathControllerParams{}, TrackingParams{});
  for (PathController* c : {static_cast<PathController*>(&posture), static_cast<PathController*>(&iofl)}) {
    const ClosedLoopResult r = runClosedLoop(*c, plan, plan.front(), kDt, 200.0);
    EXPECT_EQ(r.state, ControllerState::kGoalReached) << c->name() << ": " << r.message;
  }
}

TEST(ContinuousReference, StaysInTheFreeCellsOfTheCostmap) {
  // The L path with an obstacle just inside its corner (free from both segments, 0.2 m inflation): with the
  // costmap's check the blend shrinks and the robot's axle never enters the inflation.
  OccupancyGrid grid(160, 120, 0.025, {-1.0, -1.0, 0.0}, OccupancyGrid::kFree);
  grid.at(grid.worldToCell(2.0 - 0.24, 0.24)) = OccupancyGrid::kOccupied;
  const Costmap costmap(grid, CostmapParams{});
  const std::vector<Pose2D> plan = lPath();
  ASSERT_TRUE(costmap.isSegmentFree({0.0, 0.0}, {2.0, 0.0}));
  ASSERT_TRUE(costmap.isSegmentFree({2.0, 0.0}, {2.0, 1.5}));
  for (bool checked : {false, true}) {
    TrackingParams p;
    p.blend.max_deviation = 0.2;
    IoLinearizationController c(PathControllerParams{}, p);
    if (checked) c.setClearanceCheck([&](const Point2D& a, const Point2D& b) { return costmap.isSegmentFree(a, b); });
    int outside = 0;
    const ClosedLoopResult r = runClosedLoop(c, plan, plan.front(), kDt, 120.0, [&](const ClosedLoopStep& s) {
      if (!costmap.isFree(position(s.pose))) ++outside;
    });
    expectGoalReached(r, 0.2 + 0.005);
    EXPECT_EQ(r.stops, 0);
    if (checked)
      EXPECT_EQ(outside, 0);
    else
      EXPECT_GT(outside, 0);  // the larger blend would have cut into the inflation
  }
}

TEST(ReportProfile, PolylineReferenceAndTheSwitchWithinPointTwoMetres) {
  // The seed's code: b = 0.2 m, gains (2, 1.5), y_d along the vertices at 0.15 m/s, posture regulation with
  // (0.8, 1.2, 1.5) once the axle is within 0.2 m of the goal.
  PathControllerParams common;
  common.final_gains = {0.8, 1.2, 1.5};
  common.final_approach_timeout = 400.0;
  TrackingParams p;
  p.gains = {2.0, 1.5, 0.2};
  p.reference = ReferenceKind::kPolyline;
  p.polyline_speed = 0.15;
  p.switch_radius = 0.2;
  ASSERT_EQ(validate(p, VelocityLimits{}), "");
  IoLinearizationController c(common, p);
  const std::vector<Pose2D> plan = lPath();
  double at_switch = -1.0, first_b_error = -1.0;
  ControllerState last = ControllerState::kTracking;
  const ClosedLoopResult r = runClosedLoop(c, plan, plan.front(), kDt, 400.0, [&](const ClosedLoopStep& s) {
    if (first_b_error < 0.0 && s.output.stepped) first_b_error = s.output.reference.b_error;
    if (last == ControllerState::kTracking && s.output.state == ControllerState::kFinalApproach)
      at_switch = distance(s.pose, plan.back());
    last = s.output.state;
  });
  EXPECT_EQ(r.state, ControllerState::kGoalReached) << r.message;
  EXPECT_LE(r.final_position_error, 0.005);
  EXPECT_LE(std::abs(r.final_heading_error), kDeg);
  EXPECT_NEAR(first_b_error, 0.2, 1e-9);  // y_d starts on the start vertex, B is b ahead of it
  EXPECT_GT(at_switch, 0.15);
  EXPECT_LT(at_switch, 0.2);
}

TEST(ReportProfile, WaypointModeWithoutTheTurnOnTheSpot) {
  // turn_first false: the law alone from vertex to vertex; with it the robot stands and turns at each vertex.
  for (bool turn_first : {true, false}) {
    WaypointParams wp;
    wp.turn_first = turn_first;
    WaypointPostureController c(PathControllerParams{}, wp);
    int spot_turns = 0;
    const ClosedLoopResult r = runClosedLoop(c, polyline(), polyline().front(), kDt, 200.0, [&](const ClosedLoopStep& s) {
      if (s.output.state == ControllerState::kTracking && s.output.command.v == 0.0 && s.output.command.omega != 0.0)
        ++spot_turns;
    });
    EXPECT_EQ(r.state, ControllerState::kGoalReached) << r.message;
    if (turn_first) {
      EXPECT_GT(spot_turns, 50);
      EXPECT_GE(r.stops, 3);  // standing at each of the three inner vertices while it turns
    } else {
      EXPECT_EQ(spot_turns, 0);
    }
  }
}
