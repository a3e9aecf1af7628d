// The mover track: the way the mover nearest the robot walks, from the moving marks of successive periods.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tb3_fsr/navigation/mover_track.h"

namespace tb3_fsr {
namespace {

// The visible side of a disc mover of radius 0.25 centred on c, seen from the robot at the origin: marks every
// 5 cm along the arc that faces the robot.
std::vector<Point2D> marksOf(const Point2D& c) {
  std::vector<Point2D> out;
  const double facing = std::atan2(-c.y, -c.x);
  for (int k = -4; k <= 4; ++k) {
    const double a = facing + k * 0.2;
    out.push_back({c.x + 0.25 * std::cos(a), c.y + 0.25 * std::sin(a)});
  }
  return out;
}

TEST(MoverTrack, TheWayAMoverWalksIsKeptWhileItStandsAgainstTheRobot) {
  MoverTrack track;
  const Point2D robot{0.0, 0.0};
  EXPECT_FALSE(track.walking(0.0));
  // Walking -x at 0.5 m/s along y = -0.1 into the robot, 5 scans a second, then standing at contact.
  double t = 0.0;
  for (double x = 1.2; x > 0.36; x -= 0.1, t += 0.2) track.update(t, marksOf({x, -0.1}), robot);
  ASSERT_TRUE(track.walking(t));
  EXPECT_NEAR(track.walking(t)->x, -1.0, 0.05);
  EXPECT_NEAR(std::hypot(track.walking(t)->x, track.walking(t)->y), 1.0, 1e-9);
  EXPECT_TRUE(track.walksNow(t - 0.2));
  const double stopped = t;
  for (; t < stopped + 5.0; t += 0.2) track.update(t, marksOf({0.36, -0.1}), robot);
  ASSERT_TRUE(track.walking(t));
  EXPECT_NEAR(track.walking(t)->x, -1.0, 0.05);
  EXPECT_FALSE(track.walksNow(t - 0.2));  // it stands now: its way is kept, but it walks no more
  // Forgotten after `memory`.
  EXPECT_FALSE(track.walking(stopped + 10.5));
  // Walking on past the robot, it walks now; a sighting older than `fresh` says nothing.
  for (double x = 0.36; x > -0.5; x -= 0.1, t += 0.2) track.update(t, marksOf({x, -0.4}), robot);
  EXPECT_TRUE(track.walksNow(t - 0.2));
  EXPECT_FALSE(track.walksNow(t + 1.0));
}

TEST(MoverTrack, StillMarksAndFarOnesAreNoWalk) {
  MoverTrack track;
  const Point2D robot{0.0, 0.0};
  // A box's edge taken for a mover, with a centimetre of jitter.
  for (int k = 0; k < 20; ++k) track.update(0.2 * k, marksOf({0.6 + (k % 2 ? 0.01 : -0.01), 0.3}), robot);
  EXPECT_FALSE(track.walking(4.0));
  // A mover walking 2 m away.
  for (int k = 0; k < 20; ++k) track.update(4.0 + 0.2 * k, marksOf({2.5 - 0.1 * k, 2.0}), robot);
  EXPECT_FALSE(track.walking(8.0));
}

TEST(MoverTrack, AnotherMoverStartsAFreshTrack) {
  MoverTrack track;
  const Point2D robot{0.0, 0.0};
  double t = 0.0;
  for (double y = 1.2; y > 0.5; y -= 0.1, t += 0.2) track.update(t, marksOf({0.4, y}), robot);
  ASSERT_TRUE(track.walking(t));
  EXPECT_NEAR(track.walking(t)->y, -1.0, 0.05);
  // Another mover, nearer and 1 m from the first, walking +x: no step from one to the other counts as a walk,
  // and its own way replaces the first one's.
  track.update(t, marksOf({-0.8, -0.3}), robot);
  EXPECT_NEAR(track.walking(t)->y, -1.0, 0.05);
  for (double x = -0.7; x < -0.3; x += 0.1) track.update(t += 0.2, marksOf({x, -0.3}), robot);
  ASSERT_TRUE(track.walking(t));
  EXPECT_NEAR(track.walking(t)->x, 1.0, 0.05);
}

TEST(MoverTrack, AMoverWalkingIntoTheRobotAsItMovesOnIsApproaching) {
  // Head on at 0.5 m/s into the standing robot: approaching once within reach + horizon * speed.
  const MoverTrackParams p;
  MoverTrack track(p);
  double t = 0.0;
  bool seen = false;
  for (double x = 2.0; x > 0.4; x -= 0.1, t += 0.2) {
    track.update(t, marksOf({x, 0.0}), {0.0, 0.0});
    const std::optional<Point2D> at = track.approaching(t);
    // The marks' centre is nearer than the disc's.
    if (at) {
      EXPECT_LT(at->x, p.reach + p.horizon * 0.5 + 0.1) << at->x;
    }
    seen = seen || at.has_value();
  }
  EXPECT_TRUE(seen);
  EXPECT_FALSE(track.approaching(t + 1.0));  // nothing seen since: no word on it
}

TEST(MoverTrack, TheRobotsOwnMotionDecidesWhetherTheyMeet) {
  // The mover's disc and the robot walk straight on for 0.8 s, 5 updates a second, in a fixed frame.
  auto approaching = [](Point2D mover, Point2D mv, Point2D rv) {
    MoverTrack track;
    Point2D robot{0.0, 0.0};
    double t = 0.0;
    for (; t <= 0.8 + 1e-9; t += 0.2) {
      std::vector<Point2D> marks = marksOf({mover.x - robot.x, mover.y - robot.y});
      for (Point2D& m : marks) m.x += robot.x, m.y += robot.y;
      track.update(t, marks, robot);
      mover.x += 0.2 * mv.x, mover.y += 0.2 * mv.y;
      robot.x += 0.2 * rv.x, robot.y += 0.2 * rv.y;
    }
    return track.approaching(t - 0.2).has_value();
  };
  // Crossing just ahead of the robot (0.4 m at the start), the mover walks into it if the robot drives on at
  // 0.2 m/s, not if it stands.
  EXPECT_TRUE(approaching({0.56, -0.6}, {0.0, 0.5}, {0.2, 0.0}));
  EXPECT_FALSE(approaching({0.56, -0.6}, {0.0, 0.5}, {0.0, 0.0}));
  // Walking into the standing robot from the side, it misses the robot that drives on out of its way.
  EXPECT_TRUE(approaching({0.0, -1.2}, {0.0, 0.5}, {0.0, 0.0}));
  EXPECT_FALSE(approaching({0.0, -1.2}, {0.0, 0.5}, {0.22, 0.0}));
  // Catching up from behind at 0.4 m/s with the robot driving on at 0.22 m/s: it closes only 0.18 m/s, and is
  // yielded to within the 1.5 s horizon (1 s would see it only 0.2 m before it arrives).
  EXPECT_TRUE(approaching({-0.85, 0.0}, {0.4, 0.0}, {0.22, 0.0}));
  // Walking past 0.6 m off, or away from the robot, or standing: not approaching.
  EXPECT_FALSE(approaching({1.5, 0.6}, {-0.5, 0.0}, {0.0, 0.0}));
  EXPECT_FALSE(approaching({0.5, 0.0}, {0.5, 0.0}, {0.0, 0.0}));
  EXPECT_FALSE(approaching({0.5, 0.0}, {0.0, 0.0}, {0.0, 0.0}));
}

}  // namespace
}  // namespace tb3_fsr
