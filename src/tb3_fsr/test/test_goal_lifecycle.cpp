#include <gtest/gtest.h>

#include "tb3_fsr/navigation/goal_lifecycle.h"

using namespace tb3_fsr;
using Robot = Transition::Robot;

namespace {

const std::vector<Pose2D> kPlan{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {1.0, 1.0, M_PI / 2}};

// A goal accepted and planned: the controller drives it.
GoalLifecycle driving(const std::string& id) {
  GoalLifecycle g;
  g.accept(id, kPlan.back());
  g.planned(kPlan);
  return g;
}

void expectEnded(const GoalEnd& e, const std::string& id, GoalState state, const std::string& message) {
  EXPECT_EQ(e.goal_id, id);
  EXPECT_EQ(e.state, state) << toString(e.state);
  EXPECT_EQ(e.message, message);
}

}  // namespace

TEST(GoalLifecycle, AcceptPlanDriveSucceed) {
  GoalLifecycle g;
  EXPECT_EQ(g.state(), GoalState::kIdle);
  EXPECT_FALSE(g.active());
  Transition t = g.accept("a", kPlan.back());
  EXPECT_TRUE(t.changed);
  EXPECT_TRUE(t.ended.empty());
  EXPECT_EQ(t.robot, Robot::kNone);
  EXPECT_EQ(g.state(), GoalState::kPlanning);
  EXPECT_EQ(g.goalId(), "a");

  t = g.planned(kPlan);
  EXPECT_EQ(t.robot, Robot::kDrive);
  EXPECT_EQ(g.state(), GoalState::kDriving);
  EXPECT_EQ(g.plan().size(), 3u);
  EXPECT_EQ(g.drivingGoalId(), "a");

  t = g.controllerEnded("a", true, "goal reached");
  ASSERT_EQ(t.ended.size(), 1u);
  expectEnded(t.ended[0], "a", GoalState::kSucceeded, "goal reached");
  EXPECT_EQ(t.robot, Robot::kNone);  // the controller stopped by itself
  EXPECT_FALSE(g.active());
  EXPECT_TRUE(g.drivingGoalId().empty());
  // Nothing more happens to an ended goal.
  EXPECT_TRUE(g.cancel("a").ended.empty());
  EXPECT_TRUE(g.abort("late").ended.empty());
  EXPECT_TRUE(g.controllerEnded("a", false, "late").ended.empty());
  EXPECT_EQ(g.state(), GoalState::kSucceeded);
}

TEST(GoalLifecycle, ControllerFailureAbortsWithItsMessage) {
  GoalLifecycle g = driving("a");
  const Transition t = g.controllerEnded("a", false, "no progress for 10.0 s at (1.00, 2.00)");
  ASSERT_EQ(t.ended.size(), 1u);
  expectEnded(t.ended[0], "a", GoalState::kAborted, "controller FAILED: no progress for 10.0 s at (1.00, 2.00)");
  EXPECT_EQ(t.robot, Robot::kNone);
  EXPECT_EQ(g.message(), t.ended[0].message);
}

TEST(GoalLifecycle, ControllerStatusOfOtherGoalsIsIgnored) {
  GoalLifecycle g = driving("a");
  EXPECT_TRUE(g.controllerEnded("", true, "bare /plan").ended.empty());
  EXPECT_TRUE(g.controllerEnded("b", true, "someone else").ended.empty());
  EXPECT_EQ(g.state(), GoalState::kDriving);
  EXPECT_EQ(g.drivingGoalId(), "a");
}

TEST(GoalLifecycle, NewGoalPreemptsWithoutStopping) {
  GoalLifecycle g = driving("a");
  Transition t = g.accept("b", {2.0, 2.0, 0.0});
  ASSERT_EQ(t.ended.size(), 1u);
  expectEnded(t.ended[0], "a", GoalState::kPreempted, "preempted by goal b");
  EXPECT_EQ(t.robot, Robot::kNone);  // the old plan is driven until the new one replaces it
  EXPECT_EQ(g.goalId(), "b");
  EXPECT_EQ(g.state(), GoalState::kPlanning);
  EXPECT_EQ(g.drivingGoalId(), "a");
  t = g.planned(kPlan);
  EXPECT_EQ(t.robot, Robot::kDrive);
  EXPECT_TRUE(t.ended.empty());
  EXPECT_EQ(g.drivingGoalId(), "b");
  // The old plan's late outcome changes nothing.
  EXPECT_TRUE(g.controllerEnded("a", true, "reached").ended.empty());
  EXPECT_EQ(g.state(), GoalState::kDriving);
  t = g.controllerEnded("b", true, "reached");
  ASSERT_EQ(t.ended.size(), 1u);
  EXPECT_EQ(t.ended[0].state, GoalState::kSucceeded);
}

TEST(GoalLifecycle, NewGoalThatFailsToPlanStopsTheRobot) {
  GoalLifecycle g = driving("a");
  g.accept("b", {5.0, 5.0, 0.0});
  const Transition t = g.abort("GOAL_OCCUPIED: goal (5.000, 5.000) is in an obstacle");
  ASSERT_EQ(t.ended.size(), 1u);
  expectEnded(t.ended[0], "b", GoalState::kAborted, "GOAL_OCCUPIED: goal (5.000, 5.000) is in an obstacle");
  EXPECT_EQ(t.robot, Robot::kStop);
  EXPECT_TRUE(g.drivingGoalId().empty());
}

TEST(GoalLifecycle, NoStopWhenTheOldPlanAlreadyEnded) {
  GoalLifecycle g = driving("a");
  g.accept("b", {5.0, 5.0, 0.0});
  g.controllerEnded("a", true, "reached");  // the robot arrived while b was planned
  const Transition t = g.abort("NO_PATH: no path");
  ASSERT_EQ(t.ended.size(), 1u);
  EXPECT_EQ(t.robot, Robot::kNone);
}

TEST(GoalLifecycle, RefusedGoalPreemptsAndStops) {
  GoalLifecycle g = driving("a");
  const Transition t = g.refuse("b", "INVALID_REQUEST: goal orientation has norm 0");
  ASSERT_EQ(t.ended.size(), 2u);
  expectEnded(t.ended[0], "a", GoalState::kPreempted, "preempted by goal b");
  expectEnded(t.ended[1], "b", GoalState::kAborted, "INVALID_REQUEST: goal orientation has norm 0");
  EXPECT_EQ(t.robot, Robot::kStop);
  EXPECT_EQ(g.goalId(), "b");
  EXPECT_EQ(g.distanceRemaining({0.0, 0.0}), 0.0);  // no goal pose known
}

TEST(GoalLifecycle, FailuresAtRestNeedNoStop) {
  GoalLifecycle g;
  Transition t = g.refuse("a", "INVALID_REQUEST: bad");
  ASSERT_EQ(t.ended.size(), 1u);
  EXPECT_EQ(t.robot, Robot::kNone);
  g.accept("b", {1.0, 0.0, 0.0});
  t = g.abort("GOAL_OCCUPIED: occupied");
  ASSERT_EQ(t.ended.size(), 1u);
  EXPECT_EQ(t.ended[0].goal_id, "b");
  EXPECT_EQ(t.robot, Robot::kNone);
}

TEST(GoalLifecycle, CancelStops) {
  GoalLifecycle g = driving("a");
  EXPECT_TRUE(g.cancel("other").ended.empty());
  EXPECT_EQ(g.state(), GoalState::kDriving);
  const Transition t = g.cancel("a");
  ASSERT_EQ(t.ended.size(), 1u);
  expectEnded(t.ended[0], "a", GoalState::kPreempted, "canceled");
  EXPECT_EQ(t.robot, Robot::kStop);
  // The controller's IDLE after the stop changes nothing.
  EXPECT_TRUE(g.controllerEnded("a", false, "empty plan: stopped").ended.empty());
  EXPECT_EQ(g.state(), GoalState::kPreempted);
}

TEST(GoalLifecycle, AbortHookStops) {
  GoalLifecycle idle;
  EXPECT_TRUE(idle.abort("localization lost").ended.empty());
  GoalLifecycle g = driving("a");
  const Transition t = g.abort("localization lost: no match for 2.0 s");
  ASSERT_EQ(t.ended.size(), 1u);
  expectEnded(t.ended[0], "a", GoalState::kAborted, "localization lost: no match for 2.0 s");
  EXPECT_EQ(t.robot, Robot::kStop);
}

TEST(GoalLifecycle, EmptyPlanAborts) {
  GoalLifecycle g;
  g.accept("a", {1.0, 0.0, 0.0});
  const Transition t = g.planned({});
  ASSERT_EQ(t.ended.size(), 1u);
  EXPECT_EQ(t.ended[0].state, GoalState::kAborted);
  EXPECT_EQ(t.robot, Robot::kNone);
  EXPECT_TRUE(g.planned(kPlan).ended.empty());  // no longer planning: ignored
  EXPECT_EQ(g.state(), GoalState::kAborted);
}

TEST(GoalLifecycle, DistanceRemaining) {
  GoalLifecycle g;
  g.accept("a", kPlan.back());
  EXPECT_NEAR(g.distanceRemaining({0.0, 0.0}), std::sqrt(2.0), 1e-12);  // planning: straight to the goal
  g.planned(kPlan);
  EXPECT_NEAR(g.distanceRemaining({0.0, 0.0}), 2.0, 1e-12);  // along the plan (0,0) -> (1,0) -> (1,1)
  EXPECT_NEAR(g.distanceRemaining({0.5, 0.05}), 1.5, 1e-12);
  EXPECT_NEAR(g.distanceRemaining({1.0, 0.2}), 0.8, 1e-12);
  g.controllerEnded("a", true, "reached");
  EXPECT_NEAR(g.distanceRemaining({1.0, 0.999}), 0.001, 1e-12);  // ended: straight to the goal
}

TEST(GoalLifecycle, ReplannedPlansReplaceTheOldOneAndHoldStopsWhileDriving) {
  GoalLifecycle g = driving("a");
  const std::vector<Pose2D> round{{0.5, 0.0, 0.0}, {0.5, 0.5, M_PI / 2}, {1.0, 1.0, M_PI / 2}};
  Transition t = g.replanned(round, "round an obstacle");
  EXPECT_EQ(t.robot, Robot::kDrive);
  EXPECT_TRUE(t.ended.empty());
  EXPECT_EQ(g.state(), GoalState::kDriving);
  EXPECT_EQ(g.message(), "round an obstacle");
  EXPECT_EQ(g.plan().front().x, 0.5);
  t = g.hold("waiting for a moving obstacle");
  EXPECT_EQ(t.robot, Robot::kStop);
  EXPECT_EQ(g.state(), GoalState::kDriving);
  EXPECT_TRUE(g.drivingGoalId().empty());
  EXPECT_EQ(g.hold("again").robot, Robot::kNone);  // already stopped
  t = g.note("recovery 1 of 3");
  EXPECT_TRUE(t.changed);
  EXPECT_EQ(t.robot, Robot::kNone);
  EXPECT_FALSE(g.note("recovery 1 of 3").changed);
  EXPECT_EQ(g.replanned(round, "on again").robot, Robot::kDrive);
  EXPECT_EQ(g.drivingGoalId(), "a");
  // An empty replan aborts; nothing applies once the goal ended.
  t = g.replanned({}, "");
  ASSERT_EQ(t.ended.size(), 1u);
  EXPECT_EQ(t.ended[0].state, GoalState::kAborted);
  EXPECT_EQ(g.replanned(round, "late").robot, Robot::kNone);
  EXPECT_EQ(g.hold("late").robot, Robot::kNone);
}

TEST(GoalLifecycle, StateNames) {
  EXPECT_STREQ(toString(GoalState::kIdle), "IDLE");
  EXPECT_STREQ(toString(GoalState::kPlanning), "PLANNING");
  EXPECT_STREQ(toString(GoalState::kDriving), "DRIVING");
  EXPECT_STREQ(toString(GoalState::kSucceeded), "SUCCEEDED");
  EXPECT_STREQ(toString(GoalState::kAborted), "ABORTED");
  EXPECT_STREQ(toString(GoalState::kPreempted), "PREEMPTED");
}
