// The blockage handler's decisions: replan round a still obstacle, wait for a moving one (and plan round it after
// blocked_wait), recoveries (stop, clear, back off or turn, settle, replan) up to max_recoveries and then the
// abort with the reason, being stuck, the count starting again after progress.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "tb3_fsr/navigation/blockage_handler.h"

namespace tb3_fsr {
namespace {

using Situation = BlockageHandler::Situation;

Situation clear() {
  Situation s;
  s.robot = {0.0, 0.0};
  s.remaining = 10.0;
  s.can_back_off = true;
  return s;
}

// A still obstacle 1.2 m ahead, or a mover 0.5 m ahead (within mover_stop_distance: waited for).
Situation blocked(bool moving = false) {
  Situation s = clear();
  s.blockage = moving ? Blockage{true, 0.5, {0.5, 0.05}} : Blockage{true, 1.2, {1.2, 0.05}};
  s.moving = moving;
  return s;
}

// A mover by the path, close in front of the robot, not on the path (yet).
Situation moverCloseAhead() {
  Situation s = clear();
  s.mover_close_ahead = true;
  s.mover_ahead_at = {0.6, 0.4};
  return s;
}

// A mover against the robot (its marks centred on `at`) that walked along `walked` (none: not seen walking); both
// sides free, the robot facing `heading`.
Situation moverAgainstTheRobot(const Point2D& at, const std::optional<Point2D>& walked, double heading) {
  Situation s = blocked(true);
  s.mover_near_robot = true;
  s.mover_at = at;
  s.mover_line = stepAsideLine(s.robot, s.mover_at, walked);
  s.heading = heading;
  s.left_free = s.right_free = true;
  return s;
}

// What a fresh handler does when, after waiting blocked_wait for the mover, no plan starts from the robot's place.
BlockageAction afterWaitingInVain(const Situation& s) {
  BlockageHandler h;
  h.update(0.0, s);
  EXPECT_TRUE(h.update(5.0, s).replan);
  const BlockageAction a = h.planResult(5.0, false, "START_OCCUPIED: robot footprint in collision", s, true);
  EXPECT_TRUE(a.manoeuvre) << a.reason;
  return a;
}

// Drives the recovery after a failed replan through its manoeuvre and settling up to the next replan.
BlockageAction throughRecovery(BlockageHandler& h, double& t, const BlockageAction& start) {
  EXPECT_TRUE(start.stop && start.clear_obstacles && start.manoeuvre) << start.reason;
  EXPECT_EQ(h.phase(), BlockageHandler::Phase::kManoeuvring);
  t += start.motion.duration + start.motion.then_duration;
  h.manoeuvreDone(t);
  EXPECT_EQ(h.phase(), BlockageHandler::Phase::kSettling);
  EXPECT_FALSE(h.update(t + 0.3, blocked()).replan);
  t += h.params().settle_time + 0.01;
  const BlockageAction again = h.update(t, blocked());
  EXPECT_TRUE(again.replan);
  return again;
}

TEST(BlockageHandler, AStillObstacleIsPlannedRoundWithoutAStop) {
  BlockageHandler h;
  EXPECT_FALSE(h.update(0.0, clear()).replan);
  const BlockageAction a = h.update(0.1, blocked());
  EXPECT_TRUE(a.replan);
  EXPECT_FALSE(a.stop);
  EXPECT_NE(a.reason.find("(1.20, 0.05), 1.20 m ahead"), std::string::npos) << a.reason;
  const BlockageAction r = h.planResult(0.1, true, "", blocked());
  EXPECT_FALSE(r.stop || r.replan || r.abort);
  EXPECT_EQ(h.replans(), 1);
  EXPECT_EQ(h.phase(), BlockageHandler::Phase::kDriving);
  // Blocked again at once: not replanned in a loop, only after replan_interval.
  EXPECT_FALSE(h.update(0.5, blocked()).replan);
  EXPECT_TRUE(h.update(1.2, blocked()).replan);
}

TEST(BlockageHandler, AMoverIsWaitedForThenPlannedRound) {
  BlockageHandler h;
  const BlockageAction wait = h.update(1.0, blocked(true));
  EXPECT_TRUE(wait.stop);
  EXPECT_FALSE(wait.replan);
  EXPECT_NE(wait.reason.find("waiting for a moving obstacle"), std::string::npos);
  EXPECT_FALSE(h.update(5.9, blocked(true)).replan);
  const BlockageAction round = h.update(6.0, blocked(true));
  EXPECT_TRUE(round.replan);
  EXPECT_NE(round.reason.find("stayed 5.0 s"), std::string::npos) << round.reason;
  // No way round it (it stands in a passage): waiting again, mover_waits times, then a recovery.
  for (int k = 1; k <= 3; ++k) {
    const BlockageAction again = h.planResult(6.0 + 5.0 * (k - 1), false, "NO_PATH", blocked(true));
    EXPECT_FALSE(again.stop || again.manoeuvre) << again.reason;
    EXPECT_NE(again.reason.find("waiting again (" + std::to_string(k) + " of 3)"), std::string::npos) << again.reason;
    EXPECT_EQ(h.phase(), BlockageHandler::Phase::kWaiting);
    ASSERT_TRUE(h.update(6.0 + 5.0 * k, blocked(true)).replan);
  }
  EXPECT_TRUE(h.planResult(21.0, false, "NO_PATH", blocked(true)).manoeuvre);
  EXPECT_EQ(h.recoveries(), 1);
  // A mover that walks on off the path: the robot goes on as soon as the path is free, however near the path the
  // mover still walks.
  BlockageHandler g;
  g.update(1.0, blocked(true));
  EXPECT_FALSE(g.update(1.5, blocked(true)).replan);
  const BlockageAction go = g.update(2.0, clear());
  EXPECT_TRUE(go.replan);
  EXPECT_EQ(go.reason, "the way is clear again");
  // One that walks on along the path: driven towards once it is farther ahead than mover_stop_distance.
  BlockageHandler f;
  f.update(1.0, blocked(true));
  Situation on_ahead = blocked(true);
  on_ahead.blockage = {true, 0.59, {0.59, 0.05}};
  EXPECT_FALSE(f.update(1.5, on_ahead).replan);
  on_ahead.blockage = {true, 0.61, {0.61, 0.05}};
  EXPECT_EQ(f.update(2.0, on_ahead).reason, "the way is clear again");
  // Marks that stop moving there are no way on: the robot waits them out, then plans round them.
  BlockageHandler e;
  e.update(1.0, blocked(true));
  Situation stays = blocked(true);
  stays.moving = false;
  EXPECT_FALSE(e.update(2.0, stays).replan);
  EXPECT_NE(e.update(6.0, stays).reason.find("planning round a moving obstacle that stayed"), std::string::npos);
}

TEST(BlockageHandler, AMoverFartherAheadOnThePathIsDrivenTowardsAndWaitedForClose) {
  BlockageHandler h;
  Situation far = blocked(true);
  far.blockage = {true, 1.5, {1.5, 0.05}};
  // It walks on (a crossing is over before the robot gets there): no stop, no plan round it.
  for (double t = 0.0; t < 3.0; t += 0.1) {
    const BlockageAction a = h.update(t, far);
    ASSERT_FALSE(a.stop || a.replan || a.manoeuvre) << t << ": " << a.reason;
  }
  EXPECT_EQ(h.phase(), BlockageHandler::Phase::kDriving);
  // Still there as the robot comes within mover_stop_distance: waited for.
  Situation close = far;
  close.blockage = {true, 0.6, {1.5, 0.05}};
  const BlockageAction wait = h.update(3.0, close);
  EXPECT_TRUE(wait.stop);
  EXPECT_NE(wait.reason.find("waiting for a moving obstacle at (1.50, 0.05)"), std::string::npos) << wait.reason;
  // One farther ahead that walks into the robot as it moves on is waited for at once.
  BlockageHandler g;
  far.mover_approaching = true;
  far.mover_approaching_at = {1.8, 0.3};
  const BlockageAction coming = g.update(0.0, far);
  EXPECT_TRUE(coming.stop);
  EXPECT_NE(coming.reason.find("coming at the robot at (1.80, 0.30)"), std::string::npos) << coming.reason;
  // A still obstacle that far ahead is planned round at once.
  BlockageHandler still;
  Situation box = far;
  box.moving = box.mover_approaching = false;
  EXPECT_TRUE(still.update(0.0, box).replan);
}

TEST(BlockageHandler, NoPathRoundRecoversThenAbortsWithTheReason) {
  BlockageHandler h;
  double t = 0.0;
  ASSERT_TRUE(h.update(t, blocked()).replan);
  BlockageAction a = h.planResult(t, false, "NO_PATH: the goal's free region is not connected", blocked());
  for (int k = 1; k <= 3; ++k) {
    EXPECT_NE(a.reason.find("recovery " + std::to_string(k) + " of 3"), std::string::npos) << a.reason;
    EXPECT_NE(a.reason.find("backing off"), std::string::npos) << a.reason;
    EXPECT_NEAR(a.motion.twist.v, -0.1, 1e-12);
    EXPECT_NEAR(a.motion.duration, 1.5, 1e-12);
    EXPECT_EQ(h.recoveries(), k);
    throughRecovery(h, t, a);
    a = h.planResult(t, false, "NO_PATH: the goal's free region is not connected", blocked());
  }
  EXPECT_TRUE(a.abort);
  EXPECT_TRUE(a.stop);
  EXPECT_EQ(a.reason.rfind("blocked at (1.20, 0.05): no path around the obstacle", 0), 0u) << a.reason;
  EXPECT_EQ(h.phase(), BlockageHandler::Phase::kAborted);
  EXPECT_LT(t, 60.0);
  EXPECT_FALSE(h.update(t + 1.0, blocked()).replan);
}

TEST(BlockageHandler, TurnsOnTheSpotWhenTheWayBackIsBlockedAndStuckRecoversToo) {
  BlockageHandler h;
  Situation s = clear();
  s.can_back_off = false;
  const BlockageAction a = h.stuck(3.0, "controller: no progress for 10 s at (1.00, 2.00)", s);
  EXPECT_TRUE(a.manoeuvre);
  EXPECT_EQ(a.motion.twist.v, 0.0);
  EXPECT_NEAR(a.motion.twist.omega * a.motion.duration, M_PI, 1e-12);
  EXPECT_NE(a.reason.find("turning on the spot"), std::string::npos);
  // Held by the collision monitor for too long: stuck as well.
  BlockageHandler g;
  Situation held = clear();
  held.safety_stopped = true;
  held.safety_stopped_since = 1.0;
  EXPECT_FALSE(g.update(5.9, held).manoeuvre);
  const BlockageAction b = g.update(6.0, held);
  EXPECT_TRUE(b.manoeuvre);
  EXPECT_NE(b.reason.find("collision monitor"), std::string::npos) << b.reason;
}

TEST(BlockageHandler, StepsAsideFromAMoverThatRanIntoTheRobot) {
  // A mover against the robot's left (+y), not seen walking: waiting would never end (it stands while the robot
  // is in its way). Its line runs through the robot.
  Situation s = moverAgainstTheRobot({0.0, 0.35}, std::nullopt, 0.0);
  EXPECT_NEAR(s.mover_line.y, -1.0, 1e-12);
  s.left_free = false;
  const BlockageAction a = afterWaitingInVain(s);
  EXPECT_NE(a.reason.find("stepping aside"), std::string::npos) << a.reason;
  // Away from the mover is -y; its free side (right of that line) is -x, behind the robot, leaning away from the
  // mover by about 20 degrees, to 0.4 m off the line: a short turn, then backwards.
  const Point2D target = stepAsideTarget(s.robot, s.mover_at, s.mover_line, -1, 0.4);
  const double step = 0.4 / std::sqrt(1.0 - 0.35 * 0.35);
  EXPECT_NEAR(distance(target, s.robot), step, 1e-12);
  EXPECT_NEAR(target.x, -0.4, 1e-12);
  EXPECT_LT(target.y, -0.12);
  EXPECT_NEAR(std::abs(a.motion.twist.omega) * a.motion.duration, std::atan2(-target.y, -target.x), 1e-9);
  EXPECT_NEAR(a.motion.then.v * a.motion.then_duration, -step, 1e-9);
}

TEST(BlockageHandler, StepsAsideAcrossTheWayAMoverWalked) {
  // A mover that walked -x into the robot and touches it a little ahead of abeam on the right: the step goes
  // across its way (+-y), to the side of it the robot stands on (+y, the robot's left), leaning away from it.
  Situation s = moverAgainstTheRobot({0.25, -0.08}, Point2D{-1.0, 0.0}, M_PI / 2);
  EXPECT_EQ(sideOfLine(s.robot, s.mover_at, s.mover_line), -1);  // right of a way walked -x, at y = -0.08
  const BlockageAction a = afterWaitingInVain(s);
  // The robot is right of the way (cross < 0): the step goes to its right side, +y; straight across would go
  // a little towards the mover, so it leans away: a fifth of it or more.
  const Point2D target = stepAsideTarget(s.robot, s.mover_at, s.mover_line, -1, 0.4);
  EXPECT_NEAR(distance(target, s.robot), 0.4, 1e-12);
  EXPECT_GT(target.y, 0.35);
  const double d = distance(s.robot, s.mover_at);
  EXPECT_GE((target.x * -s.mover_at.x + target.y * -s.mover_at.y) / d, 0.4 * 0.35 - 1e-9);
  // Facing +y already: a short turn left (away from the mover) and forwards.
  EXPECT_GT(a.motion.twist.omega, 0.0);
  EXPECT_LT(a.motion.duration * std::abs(a.motion.twist.omega), 0.4);
  EXPECT_GT(a.motion.then.v, 0.0);
  // Its right side taken: the other one.
  s.right_free = false;
  const BlockageAction b = afterWaitingInVain(s);
  EXPECT_LT(b.motion.then.v, 0.0);  // -y: backwards, facing +y
  const Point2D other = stepAsideTarget(s.robot, s.mover_at, s.mover_line, 1, 0.4);
  EXPECT_LT(other.x, -0.2);  // away from the mover, not into it
  // Across its way first (at y = -0.08), then on to 0.4 m off it: a longer step than on the robot's own side.
  EXPECT_NEAR(other.y, -0.48, 1e-9);
  EXPECT_GT(distance(other, s.robot), 0.5);
  EXPECT_NEAR(-b.motion.then.v * b.motion.then_duration, distance(other, s.robot), 1e-9);
}

TEST(BlockageHandler, StepsAsideToTheSideOfItsWayTheRobotStandsOnHoweverClose) {
  // A mover that walked -x into the robot, its marks' centre 3 cm to the robot's right (the robot a little right
  // of its way, +y): crossing in front of it would take the robot along its way, and it walks on into it.
  const Situation s = moverAgainstTheRobot({0.3, -0.03}, Point2D{-1.0, 0.0}, M_PI / 2);
  EXPECT_EQ(sideOfLine(s.robot, s.mover_at, s.mover_line), -1);
  const BlockageAction a = afterWaitingInVain(s);
  EXPECT_GT(a.motion.then.v, 0.0);  // +y, facing it
  EXPECT_LT(a.motion.duration * std::abs(a.motion.twist.omega), 0.4);
}

TEST(BlockageHandler, AMoverThatStandsAgainstTheWaitingRobotIsSteppedAsideFrom) {
  // Yielding to a mover close ahead, which then walks into the robot and stands there (it waits for the robot):
  // after contact_wait the robot steps aside, long before blocked_wait runs out.
  BlockageHandler h;
  Situation s = moverCloseAhead();
  ASSERT_TRUE(h.update(0.0, s).stop);
  s.mover_near_robot = true;
  s.mover_at = {0.3, 0.1};
  s.mover_line = stepAsideLine(s.robot, s.mover_at, Point2D{-1.0, 0.0});
  s.left_free = s.right_free = true;
  EXPECT_FALSE(h.update(1.0, s).manoeuvre);
  s.mover_near_robot = false;  // it walked on: the contact time starts again
  EXPECT_FALSE(h.update(1.5, s).manoeuvre);
  s.mover_near_robot = true;
  EXPECT_FALSE(h.update(2.0, s).manoeuvre);
  EXPECT_FALSE(h.update(2.9, s).manoeuvre);
  // A mover that walks past the robot, touching it, waits for nothing: no step (it could take the robot back
  // into its way); once it stands, contact_wait counts from then.
  BlockageHandler past;
  ASSERT_TRUE(past.update(0.0, s).stop);
  s.mover_walks_past = true;
  EXPECT_FALSE(past.update(0.1, s).manoeuvre);
  EXPECT_FALSE(past.update(2.0, s).manoeuvre);
  s.mover_walks_past = false;
  EXPECT_FALSE(past.update(2.1, s).manoeuvre);
  EXPECT_FALSE(past.update(3.0, s).manoeuvre);
  EXPECT_TRUE(past.update(3.2, s).manoeuvre);
  // Nor does a contact of an earlier wait count: after the way cleared and the robot drove on, a new wait with a
  // mover against the robot takes contact_wait again.
  BlockageHandler again;
  ASSERT_TRUE(again.update(0.0, s).stop);
  EXPECT_FALSE(again.update(0.1, s).manoeuvre);
  ASSERT_TRUE(again.update(0.5, clear()).replan);
  ASSERT_TRUE(again.planResult(0.5, true, "", clear()).reason.empty());
  ASSERT_TRUE(again.update(20.0, s).stop);
  EXPECT_FALSE(again.update(20.1, s).manoeuvre);
  EXPECT_FALSE(again.update(20.9, s).manoeuvre);
  EXPECT_TRUE(again.update(21.2, s).manoeuvre);
  const BlockageAction a = h.update(3.0, s);
  ASSERT_TRUE(a.manoeuvre) << a.reason;
  EXPECT_TRUE(a.stop && a.clear_obstacles);
  EXPECT_NE(a.reason.find("a moving obstacle stands against the robot at (0.30, 0.10)"), std::string::npos) << a.reason;
  EXPECT_NE(a.reason.find("stepping aside (1 of 3)"), std::string::npos) << a.reason;
  EXPECT_EQ(h.recoveries(), 1);
  // A yield, not a failed recovery: after it, all max_recoveries are left before an abort.
  h.manoeuvreDone(7.0);
  const BlockageAction after = h.update(7.7, s);
  ASSERT_TRUE(after.replan);
  EXPECT_EQ(after.reason, "after stepping aside: replanning");
  double t = 7.7;
  BlockageAction r = h.planResult(t, false, "NO_PATH: no way", clear());
  for (int k = 1; k <= 3; ++k) {
    ASSERT_TRUE(r.manoeuvre) << k << ": " << r.reason;
    EXPECT_NE(r.reason.find("recovery " + std::to_string(k) + " of 3"), std::string::npos) << r.reason;
    r = throughRecovery(h, t, r);
    r = h.planResult(t, false, "NO_PATH: no way", clear());
  }
  EXPECT_TRUE(r.abort) << r.reason;
}

TEST(BlockageHandler, AMoverCloseAheadIsYieldedToBeforeItBlocksThePath) {
  // A mover coming in from the side: by the path, close in front, not on it yet.
  BlockageHandler h;
  Situation s = moverCloseAhead();
  const BlockageAction a = h.update(1.0, s);
  EXPECT_TRUE(a.stop);
  EXPECT_FALSE(a.replan);
  EXPECT_NE(a.reason.find("waiting for a moving obstacle close ahead at (0.60, 0.40)"), std::string::npos)
      << a.reason;
  EXPECT_EQ(h.phase(), BlockageHandler::Phase::kWaiting);
  EXPECT_FALSE(h.update(2.0, s).replan);  // still by the path: the robot waits
  const BlockageAction b = h.update(2.5, clear());
  EXPECT_TRUE(b.replan);
  EXPECT_NE(b.reason.find("clear"), std::string::npos) << b.reason;
  // A mover off the path, or on it beyond mover_stop_distance, does not stop the robot.
  ASSERT_TRUE(h.planResult(2.5, true, "", clear()).reason.empty());
  Situation farther = blocked(true);
  farther.blockage = {true, 1.5, {1.5, 0.05}};
  EXPECT_FALSE(h.update(3.0, farther).stop);
}

TEST(BlockageHandler, AMoverComingAtTheRobotFromAnySideIsWaitedFor) {
  // A mover walking into the robot from behind, far from the path ahead: the robot stops for it too.
  BlockageHandler h;
  Situation s = clear();
  s.mover_approaching = true;
  s.mover_approaching_at = {-0.5, -0.3};
  const BlockageAction a = h.update(1.0, s);
  EXPECT_TRUE(a.stop);
  EXPECT_NE(a.reason.find("waiting for a moving obstacle coming at the robot at (-0.50, -0.30)"), std::string::npos)
      << a.reason;
  EXPECT_EQ(h.phase(), BlockageHandler::Phase::kWaiting);
  EXPECT_FALSE(h.update(1.5, s).replan);  // it still comes: the robot stands
  const BlockageAction b = h.update(2.0, clear());  // it passed, or stopped against the robot
  EXPECT_TRUE(b.replan);
  EXPECT_NE(b.reason.find("clear"), std::string::npos) << b.reason;
}

TEST(BlockageHandler, MarksThatStayCloseAheadAreYieldedToOnce) {
  // Marks that stay by the path (a box's edge taken for a mover): one wait, a plan round them, then the robot
  // drives on by them, however long the new plan; marks close ahead elsewhere, and a mover walking into the
  // robot there, are yielded to again.
  BlockageHandler h;
  Situation s = moverCloseAhead();
  ASSERT_TRUE(h.update(0.0, s).stop);
  const BlockageAction round = h.update(5.0, s);
  ASSERT_TRUE(round.replan);
  EXPECT_NE(round.reason.find("planning round a moving obstacle"), std::string::npos) << round.reason;
  h.planResult(5.0, true, "", s);
  EXPECT_FALSE(h.update(5.1, s).stop);
  s.remaining = 30.0;  // a detour round them
  EXPECT_FALSE(h.update(7.0, s).stop);
  s.remaining = 8.0;
  s.mover_ahead_at = {1.0, 0.6};  // 0.45 m from where they stayed
  EXPECT_FALSE(h.update(9.0, s).stop);
  Situation coming = s;
  coming.mover_approaching = true;
  coming.mover_approaching_at = s.mover_ahead_at;
  const BlockageAction a = h.update(9.5, coming);
  ASSERT_TRUE(a.stop);
  EXPECT_NE(a.reason.find("coming at the robot"), std::string::npos) << a.reason;
  BlockageHandler other;
  ASSERT_TRUE(other.update(0.0, moverCloseAhead()).stop);
  ASSERT_TRUE(other.update(5.0, moverCloseAhead()).replan);
  other.planResult(5.0, true, "", s);
  s.mover_ahead_at = {1.2, 0.8};  // 0.72 m away: another mover
  const BlockageAction b = other.update(6.0, s);
  ASSERT_TRUE(b.stop);
  EXPECT_NE(b.reason.find("close ahead at (1.20, 0.80)"), std::string::npos) << b.reason;
  // A new goal forgets them.
  other.reset();
  EXPECT_TRUE(other.update(7.0, moverCloseAhead()).stop);
}

TEST(BlockageHandler, AMoverThatStaysInTheWayOfEveryPlanRoundItIsRecoveredFrom) {
  // It stands where each plan round it goes on (it waits for the robot to clear its way): the plans succeed, and
  // each is blocked by it again at once.
  BlockageHandler h;
  double t = 0.0;
  const auto waitRunsOut = [&]() {
    EXPECT_TRUE(h.update(t, blocked(true)).stop);
    t += 5.0;
    return h.update(t, blocked(true));
  };
  for (int k = 1; k <= 3; ++k) {
    const BlockageAction round = waitRunsOut();
    ASSERT_TRUE(round.replan) << k << ": " << round.reason;
    h.planResult(t, true, "", blocked(true));
  }
  const BlockageAction move = waitRunsOut();
  EXPECT_TRUE(move.manoeuvre && move.clear_obstacles) << move.reason;
  EXPECT_NE(move.reason.find("a moving obstacle in the way of 3 plans round it in a row"), std::string::npos)
      << move.reason;
  EXPECT_EQ(h.recoveries(), 1);
  // Plans round it with progress_reset of progress between them are no deadlock.
  BlockageHandler g;
  Situation s = blocked(true);
  for (int k = 1; k <= 6; ++k) {
    g.update(t, s);
    t += 5.0;
    ASSERT_TRUE(g.update(t, s).replan) << k;
    g.planResult(t, true, "", s);
    s.remaining -= 1.5;
  }
  EXPECT_EQ(g.recoveries(), 0);
}

TEST(BlockageHandler, ProgressStartsTheCountAgain) {
  BlockageParams p;
  p.max_recoveries = 1;
  BlockageHandler h(p);
  double t = 0.0;
  h.update(t, blocked());
  const BlockageAction a = h.planResult(t, false, "NO_PATH", blocked());
  const BlockageAction again = throughRecovery(h, t, a);
  ASSERT_TRUE(again.replan);
  h.planResult(t, true, "", blocked());  // a way round after all
  // 1.5 m of progress along the plan, blocked again: a fresh recovery, not the abort.
  Situation later = blocked();
  later.remaining = 8.5;
  h.update(t + 1.0, clear());
  Situation progressed = clear();
  progressed.remaining = 8.5;
  h.update(t + 2.0, progressed);
  ASSERT_TRUE(h.update(t + 3.0, later).replan);
  const BlockageAction b = h.planResult(t + 3.0, false, "NO_PATH", later);
  EXPECT_FALSE(b.abort) << b.reason;
  EXPECT_TRUE(b.manoeuvre);
  EXPECT_EQ(h.recoveries(), 2);
  h.reset();
  EXPECT_EQ(h.recoveries(), 0);
}

TEST(BlockageHandler, BadParametersAreNamed) {
  BlockageParams p;
  p.back_off_speed = 0.0;
  EXPECT_NE(validate(p).find("back_off_speed"), std::string::npos);
  EXPECT_THROW(BlockageHandler{p}, std::invalid_argument);
  BlockageParams q;
  q.stale_radius = -0.1;
  EXPECT_NE(validate(q).find("stale_radius"), std::string::npos);
  BlockageParams r;
  r.mover_stop_distance = std::nan("");
  EXPECT_NE(validate(r).find("mover_stop_distance"), std::string::npos);
}

}  // namespace
}  // namespace tb3_fsr
