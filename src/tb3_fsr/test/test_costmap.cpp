#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planning_test_util.h"
#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/planning/motion_check.h"

namespace tb3_fsr {
namespace {

using test::fill;
using test::gridFromText;

// One obstacle cell in the middle of a free 41x41 grid.
OccupancyGrid singleObstacle() {
  OccupancyGrid g(41, 41, 0.05, Pose2D{-1.0, -1.0, 0.0}, OccupancyGrid::kFree);
  g.at({20, 20}) = OccupancyGrid::kOccupied;
  return g;
}

TEST(Costmap, InflationIsExactEuclidean) {
  for (double radius : {0.0, 0.12, 0.20, 0.33}) {
    CostmapParams params;
    params.inflation_radius = radius;
    const Costmap costmap(singleObstacle(), params);
    for (int y = 0; y < 41; ++y) {
      for (int x = 0; x < 41; ++x) {
        const double d = std::hypot(x - 20, y - 20) * 0.05;
        EXPECT_NEAR(costmap.clearance({x, y}), d, 1e-5) << x << "," << y;
        EXPECT_EQ(costmap.isFree(Cell{x, y}), d > radius + 1e-9) << "radius " << radius << " cell " << x << "," << y;
      }
    }
  }
}

TEST(Costmap, HandCountedInflation) {
  // Radius 0.12 m = 2.4 cells: offsets (2, 1) at 2.24 cells block, (2, 2) at 2.83 cells do not.
  CostmapParams params;
  params.inflation_radius = 0.12;
  const Costmap costmap(singleObstacle(), params);
  EXPECT_FALSE(costmap.isFree(Cell{22, 21}));
  EXPECT_TRUE(costmap.isFree(Cell{22, 22}));
  EXPECT_FALSE(costmap.isFree(Cell{20, 22}));
  EXPECT_TRUE(costmap.isFree(Cell{20, 23}));
  int blocked = 0;
  for (int y = 0; y < 41; ++y)
    for (int x = 0; x < 41; ++x) blocked += costmap.isFree(Cell{x, y}) ? 0 : 1;
  EXPECT_EQ(blocked, 21);  // lattice points within 2.4 of the origin: 1 + 4 + 4 + 4 + 8
}

TEST(Costmap, UnknownBlocksUnlessAllowed) {
  OccupancyGrid g(21, 21, 0.05, Pose2D{}, OccupancyGrid::kFree);
  g.at({10, 10}) = OccupancyGrid::kUnknown;
  CostmapParams params;
  params.inflation_radius = 0.1;
  const Costmap blocking(g, params);
  EXPECT_FALSE(blocking.isFree(Cell{10, 10}));
  EXPECT_FALSE(blocking.isFree(Cell{12, 10}));  // inflated like an obstacle
  EXPECT_TRUE(blocking.isFree(Cell{13, 10}));
  EXPECT_TRUE(blocking.isUnknown(g.cellToWorld({10, 10})));
  params.allow_unknown = true;
  const Costmap allowing(g, params);
  EXPECT_TRUE(allowing.isFree(Cell{10, 10}));
  EXPECT_TRUE(allowing.isFree(Cell{11, 10}));
}

TEST(Costmap, FootprintFreeStartInsideTheInflation) {
  const Costmap costmap(singleObstacle(), CostmapParams{});
  const OccupancyGrid& g = costmap.grid();
  const Point2D near = g.cellToWorld({23, 20});    // 0.15 m: inflated, footprint (0.105 m) free
  const Point2D touching = g.cellToWorld({22, 20});  // 0.10 m: the footprint touches the obstacle
  EXPECT_FALSE(costmap.isFree(near));
  EXPECT_TRUE(costmap.isFootprintFree(near));
  EXPECT_FALSE(costmap.isFootprintFree(touching));
  // Leaving the zone is allowed from the start only; crossing the footprint-blocked cells never is.
  const MotionCheck check(costmap, near);
  const Point2D away = g.cellToWorld({30, 20});
  EXPECT_TRUE(check.isValid(near));
  EXPECT_TRUE(check.isValid(near, away));
  EXPECT_TRUE(check.isValid(away, near));
  EXPECT_FALSE(costmap.isSegmentFree(near, away));
  EXPECT_FALSE(check.isValid(near, g.cellToWorld({10, 20})));  // through the obstacle
  EXPECT_FALSE(MotionCheck(costmap, away).isValid(near));       // only the start itself is excused
  const std::vector<int> components = costmap.startComponents(near);
  ASSERT_EQ(components.size(), 1u);
  EXPECT_EQ(components[0], costmap.component(Cell{0, 0}));
}

TEST(Costmap, SegmentChecksNeverCrossABlockedCell) {
  std::mt19937_64 rng(42);
  OccupancyGrid g(40, 30, 0.05, Pose2D{0.3, -0.2, 0.0}, OccupancyGrid::kFree);
  for (int k = 0; k < 120; ++k) g.at({static_cast<int>(rng() % 40), static_cast<int>(rng() % 30)}) = OccupancyGrid::kOccupied;
  CostmapParams params;
  params.inflation_radius = 0.0;
  const Costmap costmap(g, params);
  std::uniform_real_distribution<double> ux(0.3, 0.3 + 2.0), uy(-0.2, -0.2 + 1.5);
  int free_segments = 0, blocked_segments = 0, disagreements = 0;
  for (int k = 0; k < 20000; ++k) {
    const Point2D a{ux(rng), uy(rng)}, b{ux(rng) * 0.2 + a.x * 0.8, uy(rng) * 0.2 + a.y * 0.8};
    const bool dense = test::denselyFree(costmap, {a, b});
    const bool fast = costmap.isSegmentFree(a, b);
    // A free verdict is never wrong. A blocked verdict for a densely free segment happens only where
    // the segment clips a blocked cell by less than the sampling step (the check is exact there).
    ASSERT_TRUE(!fast || dense) << "(" << a.x << ", " << a.y << ") -> (" << b.x << ", " << b.y << ")";
    if (fast) ++free_segments;
    if (!dense) ++blocked_segments;
    if (dense && !fast) ++disagreements;
  }
  EXPECT_GT(free_segments, 1000);
  EXPECT_GT(blocked_segments, 1000);
  EXPECT_LT(disagreements, 200);
}

TEST(Costmap, CornerCrossingChecksBothSideCells) {
  // Cells (1, 0) and (0, 1) are blocked; the diagonal from cell (0, 0) to (1, 1) passes exactly through
  // their shared corner and must be refused.
  const Costmap costmap(gridFromText({"....", ".#..", "..#.", "...."}, 1.0), CostmapParams{0.0, 0.0, false});
  EXPECT_FALSE(costmap.isSegmentFree({1.5, 1.5}, {2.5, 2.5}));
  EXPECT_FALSE(costmap.isSegmentFree({0.5, 0.5}, {3.5, 3.5}));
  EXPECT_TRUE(costmap.isSegmentFree({0.5, 0.5}, {0.5, 3.5}));
  EXPECT_TRUE(costmap.isSegmentFree({2.5, 3.5}, {3.5, 2.5}));  // a corner with free side cells
  EXPECT_FALSE(costmap.isSegmentFree({0.5, 3.5}, {1.5, 2.5}));  // ends in a blocked cell
  EXPECT_TRUE(costmap.isSegmentFree({2.0, 3.5}, {2.0, 3.5}));  // a point
  EXPECT_FALSE(costmap.isSegmentFree({0.5, 0.5}, {9.5, 0.5}));  // leaves the map
}

TEST(Costmap, ComponentsSplitByWalls) {
  OccupancyGrid g(60, 20, 0.05, Pose2D{}, OccupancyGrid::kFree);
  fill(g, 29, 0, 31, 20, OccupancyGrid::kOccupied);
  const Costmap costmap(g, CostmapParams{});
  const int left = costmap.component(Cell{5, 10}), right = costmap.component(Cell{55, 10});
  EXPECT_GE(left, 0);
  EXPECT_GE(right, 0);
  EXPECT_NE(left, right);
  EXPECT_EQ(costmap.component(Cell{30, 10}), -1);
  EXPECT_NEAR(costmap.freeMin().x, 0.0, 1e-12);
  EXPECT_NEAR(costmap.freeMax().x, 3.0, 1e-12);
}

TEST(Costmap, ComponentsAreFourConnected) {
  // The planners step between edge neighbours: free cells that touch only at a corner are apart.
  OccupancyGrid g(4, 3, 0.05, Pose2D{}, OccupancyGrid::kOccupied);
  g.at({0, 0}) = g.at({1, 1}) = g.at({2, 1}) = g.at({3, 1}) = g.at({3, 2}) = OccupancyGrid::kFree;
  CostmapParams params;
  params.inflation_radius = 0.0;
  const Costmap costmap(g, params);
  EXPECT_EQ(costmap.freeCellCount(), 5u);
  EXPECT_GE(costmap.component(Cell{0, 0}), 0);
  EXPECT_NE(costmap.component(Cell{0, 0}), costmap.component(Cell{1, 1}));
  EXPECT_EQ(costmap.component(Cell{1, 1}), costmap.component(Cell{3, 2}));
  EXPECT_EQ(costmap.component(Cell{1, 0}), -1);
  EXPECT_NEAR(costmap.freeMin().y, 0.0, 1e-12);
  EXPECT_NEAR(costmap.freeMax().x, 0.20, 1e-12);
  EXPECT_NEAR(costmap.freeMax().y, 0.15, 1e-12);
}

TEST(Costmap, PublishedValues) {
  OccupancyGrid g(21, 5, 0.05, Pose2D{}, OccupancyGrid::kFree);
  g.at({0, 2}) = OccupancyGrid::kOccupied;
  g.at({20, 2}) = OccupancyGrid::kUnknown;
  const OccupancyGrid out = Costmap(g, CostmapParams{}).toOccupancyGrid();
  EXPECT_EQ(out.at({0, 2}), Costmap::kLethalValue);
  EXPECT_EQ(out.at({2, 2}), Costmap::kInflatedValue);
  EXPECT_EQ(out.at({10, 2}), Costmap::kFreeValue);
  EXPECT_EQ(out.at({20, 2}), OccupancyGrid::kUnknown);
  EXPECT_EQ(out.at({18, 2}), Costmap::kInflatedValue);
}

TEST(Costmap, RejectsInconsistentGrids) {
  OccupancyGrid g(10, 10, 0.05, Pose2D{}, OccupancyGrid::kFree);
  g.data.pop_back();
  EXPECT_THROW(Costmap(g, CostmapParams{}), std::invalid_argument);
  OccupancyGrid zero(10, 10, 0.0, Pose2D{}, OccupancyGrid::kFree);
  EXPECT_THROW(Costmap(zero, CostmapParams{}), std::invalid_argument);
  CostmapParams negative;
  negative.inflation_radius = -0.1;
  EXPECT_THROW(Costmap(OccupancyGrid(5, 5, 0.05, Pose2D{}, 0), negative), std::invalid_argument);
}

}  // namespace
// The windowed update against a costmap built from scratch on the same grid: every cell's value, the
// clearances up to the horizon, the free components and the sampling box agree.
void expectSameCostmap(const Costmap& updated, const Costmap& fresh) {
  const OccupancyGrid& g = fresh.grid();
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const Cell c{x, y};
      ASSERT_EQ(updated.value(c), fresh.value(c)) << x << "," << y;
      ASSERT_EQ(updated.isFree(c), fresh.isFree(c)) << x << "," << y;
      ASSERT_EQ(updated.isLethal(c), fresh.isLethal(c)) << x << "," << y;
      const double d = fresh.clearance(c);
      if (d <= updated.clearanceHorizon()) {
        ASSERT_NEAR(updated.clearance(c), d, 1e-5) << x << "," << y;
      } else {
        ASSERT_GE(updated.clearance(c), updated.clearanceHorizon() - 1e-5) << x << "," << y;
      }
      // Components are labelled in scan order, so equal labels mean the same partition.
      ASSERT_EQ(updated.component(c), fresh.component(c)) << x << "," << y;
    }
  }
  EXPECT_EQ(updated.freeCellCount(), fresh.freeCellCount());
  EXPECT_EQ(updated.freeMin().x, fresh.freeMin().x);
  EXPECT_EQ(updated.freeMax().y, fresh.freeMax().y);
}

TEST(Costmap, WindowedUpdateEqualsARebuild) {
  // Two rooms joined by a doorway (x 40..41, y 25..34); boxes appear and vanish (the obstacle layer's marks),
  // one closing the doorway so that the free space splits into components.
  OccupancyGrid g(80, 60, 0.05, Pose2D{-1.0, -0.5, 0.0}, OccupancyGrid::kFree);
  fill(g, 0, 0, 80, 2, OccupancyGrid::kOccupied);
  fill(g, 0, 58, 80, 60, OccupancyGrid::kOccupied);
  fill(g, 40, 0, 42, 25, OccupancyGrid::kOccupied);
  fill(g, 40, 35, 42, 60, OccupancyGrid::kOccupied);
  fill(g, 60, 40, 64, 44, OccupancyGrid::kUnknown);
  CostmapParams params;
  params.inflation_radius = 0.2;
  Costmap costmap(g, params);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> X(0, 75), Y(0, 55), size(1, 5);
  for (int round = 0; round < 30; ++round) {
    OccupancyGrid next = costmap.grid();
    GridWindow changed;
    const int x0 = round == 7 ? 40 : X(rng), y0 = round == 7 ? 25 : Y(rng);
    const int w = round == 7 ? 2 : size(rng), h = round == 7 ? 10 : size(rng);
    const int8_t v = round % 3 == 2 ? OccupancyGrid::kFree : OccupancyGrid::kOccupied;
    for (int y = y0; y < std::min(60, y0 + h); ++y) {
      for (int x = x0; x < std::min(80, x0 + w); ++x) {
        next.at({x, y}) = v;
        changed.include(Cell{x, y});
      }
    }
    const GridWindow affected = costmap.update(next, changed);
    EXPECT_EQ(affected.min_x, std::max(0, changed.min_x - 5));  // 0.2 m = 4 cells, and one more
    EXPECT_EQ(affected.max_y, std::min(59, changed.max_y + 5));
    const Costmap fresh(next, params);
    expectSameCostmap(costmap, fresh);
    if (round == 7) {  // the doorway closed: the rooms are apart
      const Cell left = fresh.cellOf({0.0, 0.9}), right = fresh.cellOf({2.5, 0.9});
      if (fresh.isFree(left) && fresh.isFree(right)) {
        EXPECT_NE(fresh.component(left), fresh.component(right));
      }
    }
  }
  // Cells outside the window are not read: a grid that differs only there changes nothing.
  OccupancyGrid other = costmap.grid();
  other.at({70, 10}) = OccupancyGrid::kOccupied;
  const GridWindow w{0, 0, 3, 3};
  costmap.update(other, w);
  EXPECT_TRUE(costmap.isFree(Cell{70, 12}));
  EXPECT_TRUE(costmap.update(other, GridWindow{}).empty());
  EXPECT_THROW(costmap.update(OccupancyGrid(10, 10, 0.05, Pose2D{}), w), std::invalid_argument);
}

}  // namespace tb3_fsr
