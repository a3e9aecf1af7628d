#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <sys/stat.h>

#include "planning_test_util.h"
#include "tb3_fsr/common/map_io.h"
#include "tb3_fsr/common/path.h"
#include "tb3_fsr/planning/ompl_planner.h"
#include "tb3_fsr/planning/planner_factory.h"
#include "tb3_fsr/tools/grid_search.h"

namespace tb3_fsr {
namespace {

using test::denselyFree;
using test::fill;

// Two 2 m x 2 m rooms side by side, no door, an unknown block and a pillar in the left one.
OccupancyGrid twoRooms() {
  OccupancyGrid g(80, 40, 0.05, Pose2D{0.0, 0.0, 0.0}, OccupancyGrid::kFree);
  fill(g, 0, 0, 80, 1, OccupancyGrid::kOccupied);
  fill(g, 0, 39, 80, 40, OccupancyGrid::kOccupied);
  fill(g, 0, 0, 1, 40, OccupancyGrid::kOccupied);
  fill(g, 79, 0, 80, 40, OccupancyGrid::kOccupied);
  fill(g, 39, 0, 41, 40, OccupancyGrid::kOccupied);
  fill(g, 10, 28, 16, 34, OccupancyGrid::kUnknown);
  fill(g, 20, 10, 24, 20, OccupancyGrid::kOccupied);
  return g;
}

PlanResult plan(const std::string& name, const Costmap& costmap, Point2D s, Point2D g, double budget = 1.0) {
  PlannerConfig c;
  c.common.time_budget = budget;
  c.ompl.anytime_budget = 0.05;
  return makePlanner(name, c)->plan(costmap, s, g);
}

TEST(Planner, StatusCodesMatchPlannerStatusMsg) {
  EXPECT_EQ(static_cast<int>(PlanStatus::kOk), 0);
  EXPECT_EQ(static_cast<int>(PlanStatus::kStartOccupied), 1);
  EXPECT_EQ(static_cast<int>(PlanStatus::kGoalOccupied), 2);
  EXPECT_EQ(static_cast<int>(PlanStatus::kOutsideMap), 3);
  EXPECT_EQ(static_cast<int>(PlanStatus::kInvalidRequest), 4);
  EXPECT_EQ(static_cast<int>(PlanStatus::kNoPath), 5);
  EXPECT_EQ(static_cast<int>(PlanStatus::kTimeout), 6);
  EXPECT_EQ(static_cast<int>(PlanStatus::kNoMap), 7);
  EXPECT_EQ(static_cast<int>(PlanStatus::kInvalidMap), 8);
  EXPECT_STREQ(statusName(PlanStatus::kGoalOccupied), "goal_occupied");
  EXPECT_STREQ(statusName(PlanStatus::kInvalidRequest), "invalid_request");
  EXPECT_STREQ(statusName(PlanStatus::kInvalidMap), "invalid_map");
}

TEST(OmplSchedule, TheSimplifierGetsWhatIsLeftOfTheBudget) {
  using std::chrono::milliseconds;
  const Deadline now{};
  // Anytime planners: the budget from now; the simplifier runs in its last fifth, not after it.
  OmplSchedule s = omplSchedule(true, 0.25, now, now + milliseconds(1000));
  EXPECT_EQ(s.end, now + milliseconds(250));
  EXPECT_EQ(s.solve_end, now + milliseconds(200));
  // A request deadline that comes first ends both.
  s = omplSchedule(true, 0.25, now, now + milliseconds(100));
  EXPECT_EQ(s.end, now + milliseconds(100));
  EXPECT_EQ(s.solve_end, now + milliseconds(80));
  // RRTConnect stops at its first solution; the simplifier may use the rest of the request's deadline.
  s = omplSchedule(false, 0.25, now, now + milliseconds(1000));
  EXPECT_EQ(s.solve_end, now + milliseconds(1000));
  EXPECT_EQ(s.end, now + milliseconds(1000));
}

TEST(Planner, EveryTypedErrorWithAMessage) {
  const Costmap costmap(twoRooms(), CostmapParams{});
  const Point2D free_left{0.5, 0.5}, free_left2{1.5, 0.5}, free_right{3.0, 1.0};
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Case {
    Point2D start, goal;
    PlanStatus expected;
    const char* words;
  };
  const std::vector<Case> cases{
      {{nan, 0.5}, free_left2, PlanStatus::kInvalidRequest, "finite"},
      {free_left, {0.5, inf}, PlanStatus::kInvalidRequest, "finite"},
      {{-1.0, 0.5}, free_left2, PlanStatus::kOutsideMap, "start outside"},
      {free_left, {0.5, 2.5}, PlanStatus::kOutsideMap, "goal outside"},
      {{1.1, 0.75}, free_left2, PlanStatus::kStartOccupied, "start"},     // in the pillar
      {free_left, {1.0, 0.55}, PlanStatus::kGoalOccupied, "obstacle"},    // in the pillar's inflation
      {free_left, {0.65, 1.55}, PlanStatus::kGoalOccupied, "unknown"},    // in the unknown block
      {free_left, free_right, PlanStatus::kNoPath, "not connected"},
  };
  for (const std::string& name : plannerNames()) {
    for (const Case& c : cases) {
      const PlanResult r = plan(name, costmap, c.start, c.goal);
      EXPECT_EQ(r.status, c.expected) << name << ": " << r.message;
      EXPECT_NE(r.message.find(c.words), std::string::npos) << name << ": " << r.message;
      EXPECT_TRUE(r.path.empty());
    }
    const PlanResult no_map = plan(name, Costmap(), free_left, free_left2);
    EXPECT_EQ(no_map.status, PlanStatus::kNoMap);
    EXPECT_FALSE(no_map.message.empty());
    // A budget no planner can meet on a real query.
    const PlanResult timeout = plan(name, costmap, free_left, {1.5, 1.5}, 1e-7);
    EXPECT_EQ(timeout.status, PlanStatus::kTimeout) << name << ": " << timeout.message;
    EXPECT_FALSE(timeout.message.empty());
  }
  PlannerConfig bad;
  bad.birrt.trees.connections = 0;
  EXPECT_FALSE(validate(bad).empty());
  bad = PlannerConfig{};
  bad.common.time_budget = 0.0;
  EXPECT_FALSE(validate(bad).empty());
  bad = PlannerConfig{};
  bad.ompl.range = -1.0;
  EXPECT_FALSE(validate(bad).empty());
  EXPECT_TRUE(validate(PlannerConfig{}).empty());
  EXPECT_THROW(makePlanner("dijkstra", PlannerConfig{}), std::invalid_argument);
}

TEST(Planner, AllPlannersGiveCollisionFreePathsWithExactEndpoints) {
  const Costmap costmap(twoRooms(), CostmapParams{});
  const Point2D start{0.4, 0.4}, goal{1.6, 1.2};  // behind the pillar
  for (const std::string& name : plannerNames()) {
    const PlanResult r = plan(name, costmap, start, goal);
    ASSERT_TRUE(r.ok()) << name << ": " << r.message;
    EXPECT_EQ(r.path.front().x, start.x);
    EXPECT_EQ(r.path.front().y, start.y);
    EXPECT_EQ(r.path.back().x, goal.x);
    EXPECT_EQ(r.path.back().y, goal.y);
    EXPECT_TRUE(denselyFree(costmap, r.path)) << name;
    EXPECT_NEAR(r.length, pathLength(r.path), 1e-9);
    EXPECT_GT(r.nodes, 0u);
  }
}

TEST(Planner, StartInsideTheInflationWithAFreeFootprintIsAccepted) {
  const Costmap costmap(twoRooms(), CostmapParams{});
  const Point2D start{1.0, 0.38};  // 0.15 m under the pillar (0.105 m footprint clear)
  ASSERT_FALSE(costmap.isFree(start));
  ASSERT_TRUE(costmap.isFootprintFree(start));
  for (const std::string& name : plannerNames()) {
    const PlanResult r = plan(name, costmap, start, {1.6, 1.6});
    ASSERT_TRUE(r.ok()) << name << ": " << r.message;
    EXPECT_EQ(r.path.front().x, start.x);
    EXPECT_EQ(r.path.front().y, start.y);
    const MotionCheck check(costmap, start);
    for (size_t i = 1; i < r.path.size(); ++i) EXPECT_TRUE(check.isValid(r.path[i - 1], r.path[i])) << name;
    EXPECT_TRUE(denselyFree(costmap, {r.path.begin() + 1, r.path.end()})) << name;
  }
}

TEST(GridSearch, ReferenceIsStraightInTheOpenAndCollisionFree) {
  const Costmap costmap(twoRooms(), CostmapParams{});
  const MotionCheck check(costmap, {0.3, 0.3});
  ASSERT_TRUE(costmap.isSegmentFree({0.3, 0.3}, {0.35, 1.1}));
  const GridSearchResult open = searchGrid16(check, {0.3, 0.3}, {0.35, 1.1});
  ASSERT_TRUE(open.found);
  EXPECT_EQ(open.path.size(), 2u);
  EXPECT_NEAR(open.length, distance(Point2D{0.3, 0.3}, Point2D{0.35, 1.1}), 1e-12);
  const GridSearchResult around = searchGrid16(MotionCheck(costmap, {1.1, 0.3}), {1.1, 0.3}, {1.1, 1.3});
  ASSERT_TRUE(around.found);
  EXPECT_TRUE(denselyFree(costmap, around.path));
  EXPECT_GT(around.length, 1.0 + 0.2);  // round the pillar
  EXPECT_FALSE(searchGrid16(check, {0.3, 0.3}, {3.0, 1.0}).found);
}

TEST(Planner, PlansOnTheSharedGmappingMap) {
  const std::string file = std::string(TB3_SHARED_MAPS_DIR) + "/bookstore_gmapping.yaml";
  struct stat st;
  if (stat(file.c_str(), &st) != 0) GTEST_SKIP() << "absent: " << file;
  const Costmap costmap(loadMap(file), CostmapParams{});
  std::mt19937_64 rng(5);
  const OccupancyGrid& g = costmap.grid();
  auto randomFree = [&] {
    while (true) {
      const Cell c{static_cast<int>(rng() % g.width), static_cast<int>(rng() % g.height)};
      if (costmap.isFree(c)) return g.cellToWorld(c);
    }
  };
  auto planner = makePlanner("birrt", PlannerConfig{});
  int planned = 0;
  while (planned < 30) {
    const Point2D s = randomFree(), t = randomFree();
    if (costmap.component(costmap.cellOf(s)) != costmap.component(costmap.cellOf(t))) continue;
    const PlanResult r = planner->plan(costmap, s, t);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.path.front().x, s.x);
    EXPECT_EQ(r.path.back().y, t.y);
    EXPECT_TRUE(denselyFree(costmap, r.path));
    ++planned;
  }
}

}  // namespace
}  // namespace tb3_fsr
