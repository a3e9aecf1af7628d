// The ROS glue's input rules, without a master: poseFromMsg (finite position, quaternion norm in [0.9, 1.1],
// normalised) and gridFromMsg (caps, sizes, resolution, origin).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tb3_fsr/ros/conversions.h"

using namespace tb3_fsr;

namespace {

geometry_msgs::Pose pose(double x, double y, double yaw, double scale = 1.0) {
  geometry_msgs::Pose p;
  p.position.x = x;
  p.position.y = y;
  p.orientation.z = scale * std::sin(yaw / 2.0);
  p.orientation.w = scale * std::cos(yaw / 2.0);
  return p;
}

nav_msgs::OccupancyGrid grid(uint32_t width, uint32_t height) {
  nav_msgs::OccupancyGrid m;
  m.info.width = width;
  m.info.height = height;
  m.info.resolution = 0.05f;
  m.info.origin = pose(-1.0, 2.0, 0.0);
  m.data.assign(static_cast<std::size_t>(width) * height, 0);
  return m;
}

}  // namespace

TEST(PoseFromMsg, UnitAndNearUnitQuaternionsGiveTheirYaw) {
  for (double scale : {1.0, 0.9, 0.95, 1.05, 1.1}) {
    Pose2D p;
    EXPECT_EQ(poseFromMsg(pose(1.0, -2.0, 2.5, scale), p), "") << scale;
    EXPECT_EQ(p.x, 1.0);
    EXPECT_EQ(p.y, -2.0);
    EXPECT_NEAR(p.theta, 2.5, 1e-12) << scale;
  }
}

TEST(PoseFromMsg, QuaternionsThatAreNoRotationAreRefusedWithTheirNorm) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Case {
    geometry_msgs::Pose msg;
    const char* words;
  };
  geometry_msgs::Pose zero = pose(0.0, 0.0, 0.0, 0.0), nan_q = pose(0.0, 0.0, 0.0), inf_q = pose(0.0, 0.0, 0.0);
  nan_q.orientation.x = nan;
  inf_q.orientation.w = inf;
  for (const Case& c : {Case{zero, "norm 0,"}, Case{pose(0.0, 0.0, 1.0, 0.89), "norm 0.89"},
                        Case{pose(0.0, 0.0, 1.0, 1.11), "norm 1.11"}, Case{nan_q, "norm nan"},
                        Case{inf_q, "norm inf"}}) {
    Pose2D p{7.0, 7.0, 7.0};
    const std::string why = poseFromMsg(c.msg, p);
    EXPECT_NE(why.find("orientation quaternion"), std::string::npos) << why;
    EXPECT_NE(why.find(c.words), std::string::npos) << why;
    EXPECT_NE(why.find("[0.9, 1.1]"), std::string::npos) << why;
    EXPECT_EQ(p.x, 7.0);  // untouched
  }
  Pose2D p;
  EXPECT_NE(poseFromMsg(pose(nan, 0.0, 0.0), p).find("position"), std::string::npos);
  EXPECT_NE(poseFromMsg(pose(0.0, inf, 0.0), p).find("not finite"), std::string::npos);
}

TEST(GridFromMsg, AGoodMapConverts) {
  OccupancyGrid g;
  ASSERT_EQ(gridFromMsg(grid(4, 3), 12, g), "");
  EXPECT_EQ(g.width, 4);
  EXPECT_EQ(g.height, 3);
  EXPECT_EQ(g.resolution, static_cast<double>(0.05f));
  EXPECT_EQ(g.origin.x, -1.0);
  EXPECT_EQ(g.data.size(), 12u);
}

TEST(GridFromMsg, MalformedMapsAreRefusedWithAReason) {
  struct Case {
    nav_msgs::OccupancyGrid msg;
    const char* words;
    std::size_t max_cells = 1000;
  };
  std::vector<Case> cases;
  cases.push_back({grid(4, 3), "data values"});
  cases.back().msg.data.pop_back();
  cases.push_back({grid(4, 3), "resolution"});
  cases.back().msg.info.resolution = std::numeric_limits<float>::quiet_NaN();
  cases.push_back({grid(4, 3), "resolution"});
  cases.back().msg.info.resolution = 0.0f;
  cases.push_back({grid(4, 3), "origin"});
  cases.back().msg.info.origin.position.y = std::numeric_limits<double>::infinity();
  cases.push_back({grid(4, 3), "origin: orientation quaternion"});
  cases.back().msg.info.origin.orientation.w = 0.0;
  cases.push_back({grid(4, 3), "exceed max_map_cells (11)", 11});
  cases.push_back({grid(0, 3), "empty grid"});
  // Beyond the cap before any conversion: 70000 x 70000 overflows 32 bits (and an int).
  nav_msgs::OccupancyGrid huge = grid(1, 1);
  huge.info.width = huge.info.height = 70000;
  cases.push_back({huge, "exceed max_map_cells"});
  for (const Case& c : cases) {
    OccupancyGrid g;
    g.width = 99;
    const std::string why = gridFromMsg(c.msg, c.max_cells, g);
    EXPECT_NE(why.find(c.words), std::string::npos) << c.words << ": " << why;
    EXPECT_EQ(g.width, 99);  // untouched
  }
}
