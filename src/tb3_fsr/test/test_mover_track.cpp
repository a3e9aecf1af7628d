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
  const double stopped = t;
  for (; t < stopped + 5.0; t += 0.2) track.update(t, marksOf({0.36, -0.1}), robot);
  ASSERT_TRUE(track.walking(t));
  EXPECT_NEAR(track.walking(t)->x, -1.0, 0.05);
  // Forgotten after `memory`.
  EXPECT_FALSE(track.walking(stopped + 10.5));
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

}  // namespace
}  // namespace tb3_fsr
