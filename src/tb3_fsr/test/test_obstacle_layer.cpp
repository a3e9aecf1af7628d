// The obstacle layer on synthetic scans: marking and ray-trace clearing, -inf returns, the static map's
// margin, still and moving obstacles (with range noise, from a robot driving at them), persistence and
// clearing around a point.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "tb3_fsr/obstacles/obstacle_layer.h"

namespace tb3_fsr {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Disc {
  Point2D centre;
  double radius;
};

// A 6 x 6 m room (0.05 m cells, origin (-3, -3)) whose border cells are walls.
Costmap room() {
  OccupancyGrid g(120, 120, 0.05, Pose2D{-3.0, -3.0, 0.0}, OccupancyGrid::kFree);
  for (int i = 0; i < 120; ++i) g.at({i, 0}) = g.at({i, 119}) = g.at({0, i}) = g.at({119, i}) = OccupancyGrid::kOccupied;
  return Costmap(g, CostmapParams{});
}

double rayDisc(const Point2D& o, double dx, double dy, const Disc& d) {
  const double ox = o.x - d.centre.x, oy = o.y - d.centre.y;
  const double b = ox * dx + oy * dy, c = ox * ox + oy * oy - d.radius * d.radius;
  if (c <= 0.0) return 0.0;
  const double disc = b * b - c;
  if (b >= 0.0 || disc < 0.0) return kInf;
  return -b - std::sqrt(disc);
}

struct Box {  // axis-aligned
  Point2D lo, hi;
};

double rayBox(const Point2D& o, double dx, double dy, const Box& b) {
  double t0 = 0.0, t1 = kInf;
  for (int axis = 0; axis < 2; ++axis) {
    const double p = axis == 0 ? o.x : o.y, d = axis == 0 ? dx : dy;
    const double lo = axis == 0 ? b.lo.x : b.lo.y, hi = axis == 0 ? b.hi.x : b.hi.y;
    if (std::abs(d) < 1e-12) {
      if (p < lo || p > hi) return kInf;
      continue;
    }
    double a = (lo - p) / d, c = (hi - p) / d;
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
  }
  return t0 <= t1 ? t0 : kInf;
}

// 360 beams from `sensor`, against the room's wall faces (x, y = +-2.95), the discs and the boxes: the LDS-01's
// 0.12..3.5 m with REP 117 infinities, Gaussian noise of `noise` m.
PlacedScan scan(double time, const Pose2D& sensor, const std::vector<Disc>& discs, double noise = 0.0,
                std::mt19937* rng = nullptr, const std::vector<Box>& boxes = {}) {
  PlacedScan s;
  s.time = time;
  s.sensor = sensor;
  s.angle_increment = 2.0 * M_PI / 360;
  s.range_min = 0.12;
  s.range_max = 3.5;
  std::normal_distribution<double> n(0.0, noise > 0.0 ? noise : 1.0);
  for (int i = 0; i < 360; ++i) {
    const double a = sensor.theta + i * s.angle_increment, dx = std::cos(a), dy = std::sin(a);
    double r = kInf;
    const double face = 2.95;
    if (dx > 1e-12) r = std::min(r, (face - sensor.x) / dx);
    if (dx < -1e-12) r = std::min(r, (-face - sensor.x) / dx);
    if (dy > 1e-12) r = std::min(r, (face - sensor.y) / dy);
    if (dy < -1e-12) r = std::min(r, (-face - sensor.y) / dy);
    for (const Disc& d : discs) r = std::min(r, rayDisc(position(sensor), dx, dy, d));
    for (const Box& b : boxes) r = std::min(r, rayBox(position(sensor), dx, dy, b));
    if (r > s.range_max) r = kInf;
    else if (r < s.range_min) r = -kInf;
    else if (noise > 0.0) r = std::clamp(r + n(*rng), s.range_min, s.range_max);
    s.ranges.push_back(static_cast<float>(r));
  }
  return s;
}

std::size_t markedNear(const ObstacleLayer& layer, const Point2D& p, double radius) {
  std::size_t n = 0;
  const OccupancyGrid& g = layer.combined();
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x)
      if (layer.marked({x, y}) && distance(g.cellToWorld({x, y}), p) <= radius) ++n;
  return n;
}

TEST(ObstacleLayer, MarksAStillObstacleAndLeavesTheMapToTheMap) {
  const Costmap map = room();
  ObstacleLayer layer(map, {});
  const Disc box{{1.0, 0.0}, 0.2};
  const GridWindow changed = layer.addScan(scan(0.0, {-1.0, 0.0, 0.0}, {box}));
  ASSERT_FALSE(changed.empty());
  const std::size_t marks = markedNear(layer, box.centre, box.radius + 0.08);
  EXPECT_GT(marks, 8u);
  EXPECT_EQ(marks, layer.markedCount());  // nothing on the walls, nothing between
  EXPECT_TRUE(layer.movingCells().empty());
  const Cell face = layer.combined().worldToCell(0.81, 0.0);
  EXPECT_TRUE(layer.marked(face));
  EXPECT_EQ(layer.combined().at(face), OccupancyGrid::kOccupied);
  EXPECT_TRUE(changed.contains(face));
  EXPECT_FALSE(layer.marked(layer.combined().worldToCell(0.5, 0.0)));
  // The same scan again changes nothing.
  EXPECT_TRUE(layer.addScan(scan(0.2, {-1.0, 0.0, 0.0}, {box})).empty());
}

TEST(ObstacleLayer, BeamsClearWhatIsGone) {
  const Costmap map = room();
  ObstacleLayer layer(map, {});
  layer.addScan(scan(0.0, {-1.0, 0.0, 0.0}, {{{1.0, 0.0}, 0.2}}));
  ASSERT_GT(layer.markedCount(), 0u);
  // The box is taken away: the beams now reach the wall through its cells.
  const GridWindow changed = layer.addScan(scan(0.2, {-1.0, 0.0, 0.0}, {}));
  EXPECT_EQ(layer.markedCount(), 0u);
  EXPECT_TRUE(changed.contains(layer.combined().worldToCell(0.81, 0.0)));
  EXPECT_EQ(layer.combined().data, map.grid().data);
}

TEST(ObstacleLayer, ReturnsCloserThanRangeMinAreObstaclesAtRangeMin) {
  ObstacleLayer layer(room(), {});
  PlacedScan s = scan(0.0, {0.0, 0.0, 0.0}, {});
  s.ranges[0] = -std::numeric_limits<float>::infinity();
  s.ranges[90] = std::numeric_limits<float>::quiet_NaN();  // no measurement: ignored
  layer.addScan(s);
  EXPECT_EQ(layer.markedCount(), 1u);
  EXPECT_TRUE(layer.marked(layer.combined().worldToCell(0.12, 0.0)));
}

TEST(ObstacleLayer, StillObstacleStaysStillUnderNoiseWhileTheRobotDrivesAtIt) {
  // The Burger at 0.22 m/s towards a box, scans at 5 Hz with the LDS-01's 1 cm noise.
  ObstacleLayer layer(room(), {});
  std::mt19937 rng(11);
  const Disc box{{2.0, 0.3}, 0.25};
  for (int k = 0; k < 40; ++k) {
    const double t = 0.2 * k;
    layer.addScan(scan(t, {-2.5 + 0.22 * t, 0.0, 0.0}, {box}, 0.01, &rng));
    ASSERT_TRUE(layer.movingCells().empty()) << "scan " << k;
  }
  EXPECT_GT(markedNear(layer, box.centre, box.radius + 0.1), 8u);
}

TEST(ObstacleLayer, ABoxSeenFromAllSidesUnderPoseJitterStaysStill) {
  // Round a 0.4 m box at 1.2 m, its faces coming into view one after the other, the pose the layer is given
  // off by up to 2 cm and 0.5 degrees (a localizer's corrections) and 1 cm of range noise.
  ObstacleLayer layer(room(), {});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> off(-0.02, 0.02), turn(-0.009, 0.009);
  const Box box{{0.3, -0.2}, {0.7, 0.2}};
  for (int k = 0; k <= 120; ++k) {
    const double a = 2.0 * M_PI * k / 120.0;
    const Pose2D truth{0.5 + 1.2 * std::cos(a), 1.2 * std::sin(a), a + M_PI / 2};
    PlacedScan s = scan(0.2 * k, truth, {}, 0.01, &rng, {box});
    s.sensor = {truth.x + off(rng), truth.y + off(rng), truth.theta + turn(rng)};
    layer.addScan(s);
    ASSERT_TRUE(layer.movingCells().empty()) << "scan " << k;
  }
  EXPECT_GT(markedNear(layer, {0.5, 0.0}, 0.4), 20u);
}

TEST(ObstacleLayer, AMoverIsMovingAndItsWakeClears) {
  // A person crossing 1.5 m in front of a standing robot at 0.6 m/s.
  ObstacleLayerParams params;
  ObstacleLayer layer(room(), params);
  std::mt19937 rng(5);
  const Pose2D sensor{-1.5, 0.0, 0.0};
  auto person = [](double t) { return Disc{{0.0, -2.0 + 0.6 * t}, 0.25}; };
  std::size_t moving_scans = 0, scans_seeing_it = 0;
  for (int k = 0; k <= 30; ++k) {
    const double t = 0.2 * k;
    layer.addScan(scan(t, sensor, {person(t)}, 0.01, &rng));
    const Disc d = person(t);
    if (std::abs(d.centre.y) > 1.5) continue;
    ++scans_seeing_it;
    // After the first sight the marks at the person are moving, and no still mark is left behind.
    if (k > 1 && !layer.movingCells().empty()) ++moving_scans;
    EXPECT_EQ(markedNear(layer, d.centre, 0.9), layer.markedCount()) << "scan " << k << " at y " << d.centre.y;
  }
  EXPECT_GE(moving_scans + 2, scans_seeing_it);
  // Gone (t = 6 s, y = 1.6): its marks are cleared by the beams or forgotten after moving_persistence.
  for (int k = 31; k <= 40; ++k) layer.addScan(scan(0.2 * k, sensor, {}, 0.01, &rng));
  EXPECT_EQ(layer.markedCount(), 0u);
}

TEST(ObstacleLayer, UnseenMarksAreForgottenAfterTheirPersistence) {
  ObstacleLayerParams params;
  params.persistence = 5.0;
  ObstacleLayer layer(room(), params);
  layer.addScan(scan(0.0, {-1.0, 0.0, 0.0}, {{{1.0, 0.0}, 0.2}}));
  const std::size_t marks = layer.markedCount();
  ASSERT_GT(marks, 0u);
  EXPECT_TRUE(layer.expire(4.9).empty());
  EXPECT_EQ(layer.markedCount(), marks);
  EXPECT_FALSE(layer.expire(5.1).empty());
  EXPECT_EQ(layer.markedCount(), 0u);
}

TEST(ObstacleLayer, ClearAroundAPoint) {
  ObstacleLayer layer(room(), {});
  layer.addScan(scan(0.0, {-1.0, 0.0, 0.0}, {{{1.0, 0.0}, 0.2}, {{-1.0, 2.0}, 0.2}}));
  const std::size_t near = markedNear(layer, {1.0, 0.0}, 0.4);
  ASSERT_GT(near, 0u);
  ASSERT_GT(layer.markedCount(), near);
  EXPECT_FALSE(layer.clear({1.0, 0.0}, 0.4).empty());
  EXPECT_EQ(markedNear(layer, {1.0, 0.0}, 0.4), 0u);
  EXPECT_GT(layer.markedCount(), 0u);
}

TEST(ObstacleLayer, FootprintClearingKeepsTheRobotsStartFree) {
  // A mover against the robot (its face 0.11 m from the robot's centre, 0.142 m from the laser behind it) and a
  // -inf return straight ahead, which marks range_min: inside the footprint.
  const Point2D robot{0.025, 0.025};  // a cell centre
  const Pose2D sensor{robot.x - 0.032, robot.y, 0.0};
  PlacedScan s = scan(0.0, sensor, {{{robot.x + 0.36, robot.y}, 0.25}});
  s.ranges[0] = -std::numeric_limits<float>::infinity();
  ObstacleLayer without(room(), {});
  without.addScan(s);
  ASSERT_GT(markedNear(without, robot, burger::kRadius), 0u);
  EXPECT_FALSE(Costmap(without.combined(), CostmapParams{}).isFootprintFree(robot));  // START_OCCUPIED

  s.robot = robot;
  ObstacleLayer with(room(), {});
  with.addScan(s);
  EXPECT_EQ(markedNear(with, robot, with.params().footprint_clearing), 0u);
  EXPECT_GT(markedNear(with, {robot.x + 0.36, robot.y}, 0.3), 0u);  // the rest of the mover's face stays
  const Costmap costmap(with.combined(), CostmapParams{});
  EXPECT_TRUE(costmap.isFootprintFree(robot));  // a start the planner may leave the inflation from
  EXPECT_FALSE(costmap.isFree(robot));
}

TEST(ObstacleLayer, BadParametersAreNamed) {
  ObstacleLayerParams p;
  p.persistence = 0.0;
  EXPECT_NE(validate(p).find("persistence"), std::string::npos);
  p = {};
  p.raytrace_range = kInf;
  EXPECT_NE(validate(p).find("raytrace_range"), std::string::npos);
  p = {};
  p.footprint_clearing = -0.1;
  EXPECT_NE(validate(p).find("footprint_clearing"), std::string::npos);
  EXPECT_THROW(ObstacleLayer(room(), p), std::invalid_argument);
  EXPECT_THROW(ObstacleLayer(Costmap(), ObstacleLayerParams{}), std::invalid_argument);
}

}  // namespace
}  // namespace tb3_fsr
