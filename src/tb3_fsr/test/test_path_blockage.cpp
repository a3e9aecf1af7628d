// The navigator's path check against a costmap as /costmap carries it: lethal and inflated cells ahead within the
// look-ahead (inflated ones closer than keep_clearance to an obstacle, or mover_clearance to a moving mark), the
// escape from a start inside the inflation, unknown cells, the part of the plan behind the robot.
#include <gtest/gtest.h>

#include <limits>
#include <optional>
#include <vector>

#include "tb3_fsr/navigation/path_blockage.h"
#include "tb3_fsr/planning/costmap.h"

namespace tb3_fsr {
namespace {

// 4 x 2 m of free cells (0.05 m) at (0, 0).
OccupancyGrid freeGrid() { return OccupancyGrid(80, 40, 0.05, Pose2D{}, Costmap::kFreeValue); }

void set(OccupancyGrid& g, double x, double y, int8_t v) { g.at(g.worldToCell(x, y)) = v; }

const std::vector<Point2D> kRoute{{0.2, 1.0}, {2.0, 1.0}, {2.0, 1.8}};

// Every inflated cell blocks, whatever obstacle it was inflated from (these grids set inflated cells alone).
BlockageCheck everyInflatedCell() {
  BlockageCheck c;
  c.keep_clearance = std::numeric_limits<double>::infinity();
  return c;
}

TEST(PathBlockage, FreePathIsNotBlocked) {
  EXPECT_FALSE(findBlockage(freeGrid(), {0.2, 1.0}, kRoute, {}).blocked);
}

TEST(PathBlockage, FindsTheFirstBlockedPointWithinTheLookAhead) {
  OccupancyGrid g = freeGrid();
  set(g, 1.52, 1.0, Costmap::kInflatedValue);
  set(g, 1.72, 1.0, Costmap::kLethalValue);
  const Blockage b = findBlockage(g, {0.5, 1.02}, kRoute, everyInflatedCell());
  ASSERT_TRUE(b.blocked);
  EXPECT_NEAR(b.at.x, 1.5, 0.026);  // within half a cell of the inflated cell's near edge
  EXPECT_NEAR(b.distance, 1.0, 0.026);
  BlockageCheck near = everyInflatedCell();
  near.look_ahead = 0.9;
  EXPECT_FALSE(findBlockage(g, {0.5, 1.02}, kRoute, near).blocked);
  // Past it (the robot beyond the blocked cells) nothing blocks any more: only what is ahead counts.
  EXPECT_FALSE(findBlockage(g, {1.9, 1.0}, kRoute, everyInflatedCell()).blocked);
  // Round the corner of the route.
  set(g, 2.0, 1.6, Costmap::kLethalValue);
  const Blockage c = findBlockage(g, {1.9, 1.0}, kRoute, everyInflatedCell());
  ASSERT_TRUE(c.blocked);
  EXPECT_NEAR(c.distance, 0.1 + 0.6, 0.026);  // x = 2.0 is the cell's left edge: the path enters it at y 1.6
}

TEST(PathBlockage, InflationAroundTheStartIsEscapedButNotLethalCells) {
  OccupancyGrid g = freeGrid();
  for (double x = 0.1; x <= 0.35; x += 0.05) set(g, x, 1.0, Costmap::kInflatedValue);
  EXPECT_FALSE(findBlockage(g, {0.2, 1.0}, kRoute, everyInflatedCell()).blocked);
  BlockageCheck strict = everyInflatedCell();
  strict.escape = 0.05;
  EXPECT_TRUE(findBlockage(g, {0.2, 1.0}, kRoute, strict).blocked);
  // After the first free cell, inflation blocks again, however close.
  set(g, 0.45, 1.0, Costmap::kInflatedValue);
  const Blockage b = findBlockage(g, {0.2, 1.0}, kRoute, everyInflatedCell());
  ASSERT_TRUE(b.blocked);
  EXPECT_NEAR(b.at.x, 0.425, 0.026);
  set(g, 0.2, 1.0, Costmap::kLethalValue);
  EXPECT_EQ(findBlockage(g, {0.2, 1.0}, kRoute, everyInflatedCell()).distance, 0.0);
}

TEST(PathBlockage, InflatedCellsBlockOnlyCloserThanTheKeepClearanceToAnObstacle) {
  // A box's marks 4 cells (0.20 m, the planner's inflation_radius: the plan was pulled tight to it) beside the
  // route, inflated over it; then the marks grow towards the route, a cell at a time.
  OccupancyGrid g = freeGrid();
  const Cell route = g.worldToCell(1.0, 1.0);
  const auto mark = [&](int rows_off) {
    for (int x = route.x; x < route.x + 6; ++x) {
      g.at({x, route.y + rows_off}) = Costmap::kLethalValue;
      for (int y = route.y; y < route.y + rows_off; ++y) g.at({x, y}) = Costmap::kInflatedValue;
    }
  };
  mark(4);
  EXPECT_FALSE(findBlockage(g, {0.2, 1.0}, kRoute, {}).blocked) << "marks 0.20 m away";
  EXPECT_TRUE(findBlockage(g, {0.2, 1.0}, kRoute, everyInflatedCell()).blocked);
  mark(3);
  EXPECT_FALSE(findBlockage(g, {0.2, 1.0}, kRoute, {}).blocked) << "0.15 m: the keep_clearance is not closer";
  // The same marks as a mover's (/costmap/moving): every inflated cell within mover_clearance of them blocks.
  std::vector<Point2D> moving;
  for (int x = route.x; x < route.x + 6; ++x) moving.push_back(g.cellToWorld({x, route.y + 3}));
  const Blockage m = findBlockage(g, {0.2, 1.0}, kRoute, {}, moving);
  ASSERT_TRUE(m.blocked);
  EXPECT_NEAR(m.distance, 0.8, 0.026);
  mark(2);
  const Blockage b = findBlockage(g, {0.2, 1.0}, kRoute, {});
  ASSERT_TRUE(b.blocked) << "0.10 m: the footprint (0.105 m) would touch them";
  EXPECT_NEAR(b.distance, 0.8, 0.026);  // at the marks' first column, x = 1.0
  // An unknown cell is an obstacle where unknown cells block.
  OccupancyGrid u = freeGrid();
  for (int x = route.x; x < route.x + 6; ++x) {
    u.at({x, route.y + 2}) = OccupancyGrid::kUnknown;
    for (int y = route.y; y < route.y + 2; ++y) u.at({x, y}) = Costmap::kInflatedValue;
  }
  EXPECT_TRUE(findBlockage(u, {0.2, 1.0}, kRoute, {}).blocked);
  BlockageCheck allow;
  allow.unknown_blocks = false;
  EXPECT_FALSE(findBlockage(u, {0.2, 1.0}, kRoute, allow).blocked);
}

TEST(PathBlockage, UnknownAndOffTheMap) {
  OccupancyGrid g = freeGrid();
  set(g, 1.0, 1.0, OccupancyGrid::kUnknown);
  EXPECT_TRUE(findBlockage(g, {0.2, 1.0}, kRoute, {}).blocked);
  BlockageCheck allow;
  allow.unknown_blocks = false;
  EXPECT_FALSE(findBlockage(g, {0.2, 1.0}, kRoute, allow).blocked);
  const std::vector<Point2D> off{{0.2, 1.0}, {5.0, 1.0}};
  allow.look_ahead = 5.0;
  const Blockage b = findBlockage(freeGrid(), {0.2, 1.0}, off, allow);
  ASSERT_TRUE(b.blocked);
  EXPECT_NEAR(b.at.x, 4.0, 0.026);
  EXPECT_FALSE(findBlockage(OccupancyGrid(), {0.2, 1.0}, kRoute, {}).blocked);
}

TEST(PathBlockage, MovingMarksAgainstTheRobotAndItsPath) {
  // The robot at the route's start, facing along it (+x).
  const Pose2D robot{0.2, 1.0, 0.0};
  const Blockage blocked{true, 1.0, {1.2, 1.0}};
  const MovingMarks none = findMovingMarks({}, robot, kRoute, blocked, {});
  EXPECT_FALSE(none.at_blockage || none.close_ahead || none.next_to_robot);
  // A mark by the path 0.8 m ahead and one 0.6 m behind: with a yield_distance of 1 m only the one in front is
  // waited for; with the default (0, off) neither.
  MoverCheck yielding;
  yielding.yield_distance = 1.0;
  EXPECT_FALSE(findMovingMarks({{1.0, 1.3}, {-0.4, 1.0}}, robot, kRoute, blocked, {}).close_ahead);
  const MovingMarks m = findMovingMarks({{1.0, 1.3}, {-0.4, 1.0}}, robot, kRoute, blocked, yielding);
  EXPECT_TRUE(m.at_blockage);
  EXPECT_TRUE(m.close_ahead);
  EXPECT_NEAR(m.nearest_ahead.x, 1.0, 1e-12);
  EXPECT_FALSE(m.next_to_robot);
  // Beyond yield_distance, or off the path: not close ahead; none at the blockage when it is free.
  const MovingMarks far = findMovingMarks({{1.5, 1.2}, {1.0, 0.2}}, robot, kRoute, Blockage{}, yielding);
  EXPECT_FALSE(far.close_ahead || far.at_blockage);
  // Marks against the robot: their centre.
  const MovingMarks touching = findMovingMarks({{0.2, 1.3}, {0.4, 1.3}}, robot, kRoute, Blockage{}, {});
  EXPECT_TRUE(touching.next_to_robot);
  EXPECT_NEAR(touching.next_to_at.x, 0.3, 1e-12);
  EXPECT_NEAR(touching.next_to_at.y, 1.3, 1e-12);
}

TEST(PathBlockage, ADiscIsFreeOnlyClearOfObstacleUnknownAndTheEdge) {
  // A 4 m x 2 m grid of 5 cm cells; an obstacle cell [1.00, 1.05) x [1.00, 1.05).
  OccupancyGrid g = freeGrid();
  set(g, 1.02, 1.02, Costmap::kLethalValue);
  EXPECT_TRUE(discFree(g, {1.5, 1.0}, 0.155));
  // 0.12 m from the cell's side the footprint (0.105 m) clears it; with 0.05 m round it, not.
  EXPECT_TRUE(discFree(g, {1.05 + 0.12, 1.02}, 0.105));
  EXPECT_FALSE(discFree(g, {1.05 + 0.12, 1.02}, 0.155));
  EXPECT_FALSE(discFree(g, {1.02, 1.02}, 0.0));
  // Inflated cells are no obstacle; unknown ones and the edge of the map are.
  set(g, 2.02, 1.02, Costmap::kInflatedValue);
  EXPECT_TRUE(discFree(g, {2.02, 1.02}, 0.155));
  set(g, 3.02, 1.02, OccupancyGrid::kUnknown);
  EXPECT_FALSE(discFree(g, {3.1, 1.02}, 0.155));
  EXPECT_FALSE(discFree(g, {0.1, 1.0}, 0.155));
  EXPECT_FALSE(discFree(OccupancyGrid(), {0.1, 1.0}, 0.1));
}

TEST(PathBlockage, CentreOfTheMarksWithinARadius) {
  const std::vector<Point2D> marks{{1.0, 0.0}, {1.0, 0.2}, {0.8, 0.1}, {3.0, 3.0}};
  const std::optional<Point2D> c = centreOfMarksWithin(marks, {1.0, 0.1}, 0.25);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->x, 2.8 / 3.0, 1e-12);
  EXPECT_NEAR(c->y, 0.1, 1e-12);
  EXPECT_FALSE(centreOfMarksWithin(marks, {-2.0, 0.0}, 1.0));
  EXPECT_FALSE(centreOfMarksWithin({}, {0.0, 0.0}, 1.0));
}

}  // namespace
}  // namespace tb3_fsr
