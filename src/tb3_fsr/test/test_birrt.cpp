#include <gtest/gtest.h>

#include "planning_test_util.h"
#include "tb3_fsr/common/path.h"
#include "tb3_fsr/common/random.h"
#include "tb3_fsr/planning/astar.h"
#include "tb3_fsr/planning/birrt_planner.h"
#include "tb3_fsr/planning/shortcut.h"
#include "tb3_fsr/tools/building_maps.h"

namespace tb3_fsr {
namespace {

using test::denselyFree;
using test::fill;

// 5 m x 5 m, four walls across with their gaps alternating right and left: a serpentine corridor.
OccupancyGrid maze() {
  OccupancyGrid g(100, 100, 0.05, Pose2D{}, OccupancyGrid::kFree);
  fill(g, 0, 0, 100, 2, OccupancyGrid::kOccupied);
  fill(g, 0, 98, 100, 100, OccupancyGrid::kOccupied);
  fill(g, 0, 0, 2, 100, OccupancyGrid::kOccupied);
  fill(g, 98, 0, 100, 100, OccupancyGrid::kOccupied);
  for (int k = 1; k <= 4; ++k) {
    const int y = 20 * k;
    if (k % 2) fill(g, 0, y, 82, y + 2, OccupancyGrid::kOccupied);
    else fill(g, 18, y, 100, y + 2, OccupancyGrid::kOccupied);
  }
  return g;
}

// 6 m x 3 m split by a wall at x = 3 m with a 0.5 m gap: 0.1 m of free corridor after inflation.
OccupancyGrid narrowPassage() {
  OccupancyGrid g(120, 60, 0.05, Pose2D{-3.0, -1.5, 0.0}, OccupancyGrid::kFree);
  fill(g, 59, 0, 61, 25, OccupancyGrid::kOccupied);
  fill(g, 59, 35, 61, 60, OccupancyGrid::kOccupied);
  return g;
}

void expectValidPath(const Costmap& costmap, const PlanResult& r, const Point2D& start, const Point2D& goal) {
  ASSERT_TRUE(r.ok()) << statusName(r.status) << ": " << r.message;
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_EQ(r.path.front().x, start.x);
  EXPECT_EQ(r.path.front().y, start.y);
  EXPECT_EQ(r.path.back().x, goal.x);
  EXPECT_EQ(r.path.back().y, goal.y);
  const MotionCheck check(costmap, start);
  for (size_t i = 1; i < r.path.size(); ++i) EXPECT_TRUE(check.isValid(r.path[i - 1], r.path[i])) << "segment " << i;
  if (costmap.isFree(start)) {
    EXPECT_TRUE(denselyFree(costmap, r.path));
  }
  EXPECT_NEAR(r.length, pathLength(r.path), 1e-9);
  EXPECT_GE(r.length, distance(start, goal) - 1e-9);
}

TEST(BiRRT, SolvesTheMaze) {
  const Costmap costmap(maze(), CostmapParams{});
  const Point2D start{0.5, 0.5}, goal{4.5, 4.5};
  for (bool shortcut : {false, true}) {
    for (int k : {1, 5}) {
      BiRRTPipelineParams p;
      p.shortcut = shortcut;
      p.trees.connections = k;
      BiRRTPlanner planner(PlannerParams{}, p);
      const PlanResult r = planner.plan(costmap, start, goal);
      expectValidPath(costmap, r, start, goal);
      EXPECT_GT(r.length, 4 * 4.0);  // the serpentine crosses the map four times
    }
  }
}

TEST(BiRRT, SolvesTheNarrowPassage) {
  const Costmap costmap(narrowPassage(), CostmapParams{});
  const Point2D start{-2.0, -1.0}, goal{2.0, 1.0};
  for (uint64_t seed : {1, 2, 3}) {
    PlannerParams p;
    p.seed = seed;
    p.time_budget = 2.0;
    BiRRTPlanner planner(p, BiRRTPipelineParams{});
    expectValidPath(costmap, planner.plan(costmap, start, goal), start, goal);
  }
}

TEST(BiRRT, SameSeedSamePath) {
  const Costmap costmap(maze(), CostmapParams{});
  PlannerParams p;
  p.seed = 11;
  const PlanResult a = BiRRTPlanner(p, BiRRTPipelineParams{}).plan(costmap, {0.5, 0.5}, {4.5, 4.5});
  const PlanResult b = BiRRTPlanner(p, BiRRTPipelineParams{}).plan(costmap, {0.5, 0.5}, {4.5, 4.5});
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].x, b.path[i].x);
    EXPECT_EQ(a.path[i].y, b.path[i].y);
  }
  EXPECT_EQ(a.nodes, b.nodes);
  // One planner object re-seeds for every request.
  BiRRTPlanner planner(p, BiRRTPipelineParams{});
  const PlanResult first = planner.plan(costmap, {0.5, 0.5}, {4.5, 4.5});
  const PlanResult second = planner.plan(costmap, {0.5, 0.5}, {4.5, 4.5});
  EXPECT_EQ(first.nodes, second.nodes);
  EXPECT_EQ(first.length, second.length);
  p.seed = 12;
  EXPECT_NE(BiRRTPlanner(p, BiRRTPipelineParams{}).plan(costmap, {0.5, 0.5}, {4.5, 4.5}).nodes, a.nodes);
}

TEST(BiRRT, TreesFollowTheSeedsParameters) {
  const Costmap costmap(maze(), CostmapParams{});
  const Point2D start{0.5, 0.5}, goal{4.5, 4.5};
  const MotionCheck check(costmap, start);
  BiRRTParams p;
  p.connections = 4;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  const BiRRTResult r = growBiRRT(check, start, goal, p, 1, deadline);
  ASSERT_FALSE(r.timed_out);
  EXPECT_EQ(r.connections.size(), 4u);
  EXPECT_GE(r.start_tree.nodes.size(), 50u);
  EXPECT_GE(r.goal_tree.nodes.size(), 50u);
  EXPECT_EQ(r.start_tree.nodes[0].x, start.x);
  EXPECT_EQ(r.goal_tree.nodes[0].y, goal.y);
  for (const RRTTree* tree : {&r.start_tree, &r.goal_tree}) {
    for (size_t i = 1; i < tree->nodes.size(); ++i) {
      const Point2D& a = tree->nodes[tree->parent[i]];
      EXPECT_LE(distance(a, tree->nodes[i]), std::max(p.step, p.max_connect_edge) + 1e-9);
      EXPECT_TRUE(check.isValid(a, tree->nodes[i]));
      EXPECT_LT(tree->parent[i], static_cast<int>(i));
    }
  }
  for (const auto& c : r.connections) {
    const Point2D a = r.start_tree.nodes[c.first], b = r.goal_tree.nodes[c.second];
    EXPECT_LE(distance(a, b), p.max_connect_edge + 1e-9);
    EXPECT_TRUE(check.isValid(a, b));
  }
  // The seed's roadmap holds every tree edge and every connection edge.
  const Roadmap seed_graph = buildRoadmap(r, 0.0);
  size_t edges = 0;
  for (int v = 0; v < seed_graph.size(); ++v) {
    seed_graph.forEachEdge(v, [&](const Roadmap::Edge& e) {
      EXPECT_TRUE(e.checked);
      ++edges;
    });
  }
  EXPECT_EQ(edges / 2, r.nodeCount() - 2 + r.connections.size());
  // Links are candidates: A* with the check returns a route of valid edges only.
  const Roadmap linked = buildRoadmap(r, 1.6);
  size_t linked_edges = 0, invalid_candidates = 0;
  for (int v = 0; v < linked.size(); ++v) {
    linked.forEachEdge(v, [&](const Roadmap::Edge& e) {
      if (!e.checked && !check.isValid(linked.vertex(v), linked.vertex(e.to))) ++invalid_candidates;
      EXPECT_LE(e.length, 1.6 + 1e-9);
      ++linked_edges;
    });
  }
  EXPECT_GT(linked_edges, edges);
  EXPECT_GT(invalid_candidates, 0u);  // the maze's walls cut some links
  const int goal_id = static_cast<int>(r.start_tree.nodes.size());
  const AStarResult lazy = aStar(linked, 0, goal_id, true, [&](int a, int b) {
    return check.isValid(linked.vertex(a), linked.vertex(b));
  });
  ASSERT_TRUE(lazy.found);
  for (size_t i = 1; i < lazy.route.size(); ++i) {
    EXPECT_TRUE(check.isValid(linked.vertex(lazy.route[i - 1]), linked.vertex(lazy.route[i])));
  }
  EXPECT_LE(lazy.cost, aStar(seed_graph, 0, goal_id).cost + 1e-9);
}

// Queries between free points of one free region, at least 5 m apart.
std::vector<std::pair<Point2D, Point2D>> queries(const Costmap& costmap, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const OccupancyGrid& g = costmap.grid();
  auto randomFree = [&] {
    while (true) {
      const Point2D p{uniform(rng, 0.0, g.width * g.resolution), uniform(rng, 0.0, g.height * g.resolution)};
      if (costmap.isFree(p)) return p;
    }
  };
  std::vector<std::pair<Point2D, Point2D>> out;
  while (static_cast<int>(out.size()) < n) {
    const Point2D s = randomFree(), t = randomFree();
    if (distance(s, t) >= 5.0 && costmap.component(costmap.cellOf(s)) == costmap.component(costmap.cellOf(t))) out.emplace_back(s, t);
  }
  return out;
}

TEST(BiRRTImprovement, ValidNeverLongerDeterministicAndStoppedByItsCriteria) {
  // A small office floor: rooms, doors and corridors, where first paths often detour.
  const Costmap costmap(officeFloorMap({30.0, 16.0, 0.05, 7}), CostmapParams{});
  const BiRRTPipelineParams p;
  BiRRTPipelineParams first_only = p;
  first_only.improve_rounds = 0;
  int improved = 0;
  for (const auto& [start, goal] : queries(costmap, 6, 3)) {
    const PlanResult r = BiRRTPlanner(PlannerParams{}, p).plan(costmap, start, goal);
    expectValidPath(costmap, r, start, goal);
    const std::vector<double>& lengths = r.debug.lengths;
    ASSERT_GE(lengths.size(), 1u);
    const int rounds = static_cast<int>(lengths.size()) - 1;
    EXPECT_LE(rounds, p.improve_rounds);
    for (size_t i = 1; i < lengths.size(); ++i) EXPECT_LE(lengths[i], lengths[i - 1]);
    EXPECT_NEAR(r.length, lengths.back(), 1e-9);
    // Stopped by a criterion: all rounds run, or the last gained too little, or nothing can be shorter.
    const bool straight = r.length <= distance(start, goal) * (1.0 + 1e-9);
    const bool small_gain = rounds > 0 && lengths[rounds - 1] - lengths[rounds] < p.improve_tolerance * r.length;
    EXPECT_TRUE(rounds == p.improve_rounds || small_gain || straight) << rounds << " rounds";
    // The rounds start from the path the first connections give.
    EXPECT_EQ(BiRRTPlanner(PlannerParams{}, first_only).plan(costmap, start, goal).length, lengths.front());
    if (lengths.back() < lengths.front() * 0.99) ++improved;
    // Deterministic for the seed, whatever the budget: the clock is only a safety cap.
    PlannerParams slack;
    slack.time_budget = 20.0;
    const PlanResult again = BiRRTPlanner(slack, p).plan(costmap, start, goal);
    ASSERT_EQ(again.path.size(), r.path.size());
    for (size_t i = 0; i < r.path.size(); ++i) {
      EXPECT_EQ(again.path[i].x, r.path[i].x);
      EXPECT_EQ(again.path[i].y, r.path[i].y);
    }
    EXPECT_EQ(again.nodes, r.nodes);
    EXPECT_EQ(again.debug.lengths, lengths);
  }
  EXPECT_GE(improved, 1);  // the rounds do shorten some first paths on this floor
}

TEST(BiRRTImprovement, DensifySamplesOnlyInsideTheEllipse) {
  const Costmap costmap(warehouseMap({24.0, 16.0, 0.05, 0.65, 0.95, 2}), CostmapParams{});
  const auto [start, goal] = queries(costmap, 1, 5).front();
  const MotionCheck check(costmap, start);
  BiRRT trees(check, start, goal, BiRRTParams{}, 1);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  ASSERT_TRUE(trees.connect(8, deadline));
  const size_t before = trees.result().nodeCount();
  const double cost = 1.3 * distance(start, goal);
  EXPECT_FALSE(trees.restrictSamples(distance(start, goal)));  // the straight line: nothing shorter
  ASSERT_TRUE(trees.restrictSamples(cost));
  EXPECT_LT(trees.samplingArea(), M_PI * cost * cost / 4);
  ASSERT_TRUE(trees.densify(3000, deadline));
  const BiRRTResult& r = trees.result();
  EXPECT_GT(r.nodeCount(), before);
  EXPECT_GT(r.free_samples.size(), 0u);
  for (const Point2D& q : r.free_samples) {
    EXPECT_TRUE(costmap.isFree(q));
    EXPECT_LT(distance(start, q) + distance(q, goal), cost + 1e-9);
  }
  // Densifying grows the trees only by valid edges toward the samples, and adds no connection.
  for (const RRTTree* tree : {&r.start_tree, &r.goal_tree}) {
    for (size_t i = 1; i < tree->nodes.size(); ++i) EXPECT_TRUE(check.isValid(tree->nodes[tree->parent[i]], tree->nodes[i]));
  }
  EXPECT_EQ(r.connections.size(), 8u);
}

// The report profile on the maze with seed 11, as the planner gave it before issue 16 (commit 46ce999).
constexpr size_t kSeedNodesMaze11 = 387;
constexpr double kSeedLengthMaze11 = 25.196826033314235;

TEST(BiRRTImprovement, LargeRoundsAreHalfAsDenseBeyondTheDenseSamples) {
  BiRRTPipelineParams p;  // improve_density 2 per m2, improve_dense_samples 1000
  EXPECT_EQ(p.improveSamples(285.0), 570);     // the bookstore's whole box: full density
  EXPECT_EQ(p.improveSamples(500.0), 1000);
  EXPECT_EQ(p.improveSamples(3840.0), 4340);  // office_80m's box: 1000 + (7680 - 1000) / 2
  p.improve_dense_samples = 0;                // never halved
  EXPECT_EQ(p.improveSamples(3840.0), 7680);
  p.improve_dense_samples = -1;
  EXPECT_FALSE(validate(p).empty());
}

TEST(BiRRTImprovement, ReportProfileKeepsTheSeedsPipeline) {
  const BiRRTPipelineParams seed = BiRRTPipelineParams::seedReport();
  EXPECT_EQ(seed.trees.connections, 1);
  EXPECT_EQ(seed.roadmap_link_radius, 0.0);
  EXPECT_FALSE(seed.shortcut);
  EXPECT_EQ(seed.improve_rounds, 0);
  EXPECT_FALSE(seed.trees.balance);
  EXPECT_EQ(seed.trees.local_share, 0.0);
  // The seed's figures on the maze before this project's improvements (same trees, same A* route).
  const Costmap costmap(maze(), CostmapParams{});
  PlannerParams common;
  common.seed = 11;
  const PlanResult r = BiRRTPlanner(common, seed).plan(costmap, {0.5, 0.5}, {4.5, 4.5});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.nodes, kSeedNodesMaze11);
  EXPECT_NEAR(r.length, kSeedLengthMaze11, 1e-9);
  EXPECT_EQ(r.debug.lengths.size(), 1u);
}

TEST(Shortcut, NeverLongerAndStillValid) {
  const Costmap costmap(maze(), CostmapParams{});
  BiRRTPipelineParams p;
  p.shortcut = false;
  p.roadmap_link_radius = 0.0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    PlannerParams common;
    common.seed = seed;
    const PlanResult raw = BiRRTPlanner(common, p).plan(costmap, {0.5, 0.5}, {4.5, 4.5});
    ASSERT_TRUE(raw.ok());
    const MotionCheck check(costmap, raw.path.front());
    for (double spacing : {0.0, 0.1}) {
      const std::vector<Point2D> shorter = shortcutPath(raw.path, check, spacing);
      EXPECT_LE(pathLength(shorter), pathLength(raw.path) + 1e-9);
      EXPECT_EQ(shorter.front().x, raw.path.front().x);
      EXPECT_EQ(shorter.back().y, raw.path.back().y);
      EXPECT_TRUE(denselyFree(costmap, shorter));
    }
  }
}

}  // namespace
}  // namespace tb3_fsr
