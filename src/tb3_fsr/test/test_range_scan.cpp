#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "tb3_fsr/localization/range_scan.h"

namespace tb3_fsr {
namespace {

RangeScan fourBeams() {
  RangeScan s;
  s.angle_min = 0.0;
  s.angle_increment = M_PI / 2.0;
  s.range_min = 0.12;
  s.range_max = 3.5;
  s.ranges = {1.0f, std::numeric_limits<float>::infinity(), 2.0f, std::nanf("")};
  return s;
}

TEST(RangeScan, ValidReturnsInTheRobotFrame) {
  const ScanPoints p = scanPoints(fourBeams(), Pose2D{-0.032, 0.0, 0.0});
  EXPECT_EQ(p.beams, 4);
  EXPECT_EQ(p.returns, 2);
  ASSERT_EQ(p.points.size(), 2u);
  EXPECT_NEAR(p.points[0].x, 0.968, 1e-9);
  EXPECT_NEAR(p.points[0].y, 0.0, 1e-9);
  EXPECT_NEAR(p.points[1].x, -2.032, 1e-9);
  EXPECT_NEAR(p.points[1].y, 0.0, 1e-9);
}

TEST(RangeScan, MountRotationAndRangeLimits) {
  RangeScan s = fourBeams();
  s.ranges = {0.05f, -std::numeric_limits<float>::infinity(), 3.5f, 1.0f};  // too close, too close, max, ok
  const ScanPoints p = scanPoints(s, Pose2D{0.1, 0.2, M_PI / 2.0});
  ASSERT_EQ(p.points.size(), 1u);
  // Beam 3 points along -y of the laser; the laser is turned a quarter left: +x of the robot.
  EXPECT_NEAR(p.points[0].x, 1.1, 1e-9);
  EXPECT_NEAR(p.points[0].y, 0.2, 1e-9);
}

TEST(RangeScan, ThinningKeepsAnEvenSpread) {
  std::vector<Point2D> points;
  for (int i = 0; i < 360; ++i) points.push_back({static_cast<double>(i), 0.0});
  const auto kept = thinned(points, 90);
  ASSERT_EQ(kept.size(), 90u);
  EXPECT_EQ(kept[0].x, 0.0);
  EXPECT_EQ(kept[1].x, 4.0);
  EXPECT_EQ(kept[89].x, 356.0);
  EXPECT_EQ(thinned(points, 0).size(), 360u);
  EXPECT_EQ(thinned(points, 500).size(), 360u);
}

TEST(RangeScan, RejectsInconsistentScans) {
  RangeScan s = fourBeams();
  s.range_max = 0.1;
  EXPECT_THROW(scanPoints(s, Pose2D{}), std::invalid_argument);
  s = fourBeams();
  s.angle_increment = std::nan("");
  EXPECT_THROW(scanPoints(s, Pose2D{}), std::invalid_argument);
  EXPECT_THROW(scanPoints(fourBeams(), Pose2D{std::nan(""), 0.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace tb3_fsr
