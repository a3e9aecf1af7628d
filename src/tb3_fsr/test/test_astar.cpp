#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <random>

#include "tb3_fsr/planning/astar.h"

namespace tb3_fsr {
namespace {

// All-pairs shortest path costs by Floyd-Warshall: the brute-force reference.
std::vector<std::vector<double>> floydWarshall(const Roadmap& g) {
  const double inf = std::numeric_limits<double>::infinity();
  const int n = g.size();
  std::vector<std::vector<double>> d(n, std::vector<double>(n, inf));
  for (int i = 0; i < n; ++i) {
    d[i][i] = 0.0;
    g.forEachEdge(i, [&](const Roadmap::Edge& e) { d[i][e.to] = std::min(d[i][e.to], e.length); });
  }
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
  return d;
}

double routeCost(const Roadmap& g, const std::vector<int>& route) {
  double cost = 0.0;
  for (size_t i = 1; i < route.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    g.forEachEdge(route[i - 1], [&](const Roadmap::Edge& e) {
      if (e.to == route[i]) best = std::min(best, e.length);
    });
    cost += best;  // infinite when consecutive vertices are not joined
  }
  return cost;
}

Roadmap randomGraph(std::mt19937_64& rng, int n, int edges, bool euclidean) {
  std::uniform_real_distribution<double> coord(0.0, 10.0), weight(0.1, 5.0);
  Roadmap g;
  for (int i = 0; i < n; ++i) g.addVertex({coord(rng), coord(rng)});
  for (int k = 0; k < edges; ++k) {
    const int a = static_cast<int>(rng() % n), b = static_cast<int>(rng() % n);
    euclidean ? g.addEdge(a, b) : g.addEdge(a, b, weight(rng));
  }
  return g;
}

TEST(AStar, EqualsBruteForceOnRandomGraphs) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 60; ++trial) {
    const bool euclidean = trial % 2 == 0;
    const Roadmap g = randomGraph(rng, 25, 45, euclidean);
    const auto d = floydWarshall(g);
    for (int s = 0; s < g.size(); s += 4) {
      for (int t = 0; t < g.size(); t += 3) {
        // The Euclidean heuristic is admissible only for length-weighted edges: Dijkstra otherwise.
        const AStarResult r = aStar(g, s, t, euclidean);
        ASSERT_EQ(r.found, d[s][t] < std::numeric_limits<double>::infinity()) << trial << " " << s << "->" << t;
        if (!r.found) {
          EXPECT_TRUE(r.route.empty());
          continue;
        }
        EXPECT_NEAR(r.cost, d[s][t], 1e-9);
        EXPECT_EQ(r.route.front(), s);
        EXPECT_EQ(r.route.back(), t);
        EXPECT_NEAR(routeCost(g, r.route), r.cost, 1e-9);
      }
    }
  }
}

TEST(AStar, CandidateEdgesCountOnlyWhenValid) {
  // Links (candidate edges) with a random verdict per pair: the search equals brute force on the added
  // edges and the valid links alone.
  constexpr double kRadius = 3.0;
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 30; ++trial) {
    std::uniform_real_distribution<double> coord(0.0, 10.0);
    Roadmap candidates, valid_only;
    for (int i = 0; i < 20; ++i) {
      const Point2D p{coord(rng), coord(rng)};
      candidates.addVertex(p);
      valid_only.addVertex(p);
    }
    std::set<std::pair<int, int>> added;
    for (int k = 0; k < 17; ++k) {
      const int a = static_cast<int>(rng() % 20), b = static_cast<int>(rng() % 20);
      if (a == b || !added.insert({std::min(a, b), std::max(a, b)}).second) continue;
      candidates.addEdge(a, b);  // checked
      valid_only.addEdge(a, b);
    }
    std::set<std::pair<int, int>> invalid;
    int links = 0;
    for (int a = 0; a < 20; ++a) {
      for (int b = a + 1; b < 20; ++b) {
        if (added.count({a, b}) || distance(candidates.vertex(a), candidates.vertex(b)) > kRadius) continue;
        ++links;
        if (rng() % 2) valid_only.addEdge(a, b);
        else invalid.insert({a, b});
      }
    }
    candidates.link(kRadius);
    int link_entries = 0;
    for (int v = 0; v < 20; ++v) candidates.forEachEdge(v, [&](const Roadmap::Edge& e) { link_entries += e.checked ? 0 : 1; });
    ASSERT_EQ(link_entries, 2 * links);  // every close pair not already joined, seen from both ends
    auto edge_valid = [&](int a, int b) { return invalid.count({std::min(a, b), std::max(a, b)}) == 0; };
    const auto d = floydWarshall(valid_only);
    for (int t = 1; t < 20; ++t) {
      const AStarResult r = aStar(candidates, 0, t, true, edge_valid);
      ASSERT_EQ(r.found, d[0][t] < std::numeric_limits<double>::infinity());
      if (r.found) {
        EXPECT_NEAR(r.cost, d[0][t], 1e-9);
        for (size_t i = 1; i < r.route.size(); ++i) EXPECT_TRUE(edge_valid(r.route[i - 1], r.route[i]));
      }
    }
  }
}

TEST(AStar, LazyChecksEqualBruteForceOnManyRoadmaps) {
  // Many small roadmaps of added edges and links, half the links invalid: every search equals Dijkstra on the
  // added edges and valid links alone (the deferred checks, the ways found invalid and re-queued).
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> coord(0.0, 10.0);
  constexpr int kVertices = 30;
  for (int trial = 0; trial < 400; ++trial) {
    Roadmap candidates, valid_only;
    for (int i = 0; i < kVertices; ++i) {
      const Point2D p{coord(rng), coord(rng)};
      candidates.addVertex(p);
      valid_only.addVertex(p);
    }
    std::set<std::pair<int, int>> added, invalid;
    for (int k = 0; k < 25; ++k) {
      const int a = static_cast<int>(rng() % kVertices), b = static_cast<int>(rng() % kVertices);
      if (a == b || !added.insert({std::min(a, b), std::max(a, b)}).second) continue;
      candidates.addEdge(a, b);
      valid_only.addEdge(a, b);
    }
    for (int a = 0; a < kVertices; ++a) {
      for (int b = a + 1; b < kVertices; ++b) {
        if (added.count({a, b}) || distance(candidates.vertex(a), candidates.vertex(b)) > 3.0) continue;
        if (rng() % 2) valid_only.addEdge(a, b);
        else invalid.insert({a, b});
      }
    }
    candidates.link(3.0);
    auto edge_valid = [&](int a, int b) { return invalid.count({std::min(a, b), std::max(a, b)}) == 0; };
    for (int t = 1; t < kVertices; ++t) {
      const AStarResult r = aStar(candidates, 0, t, true, edge_valid);
      const AStarResult reference = aStar(valid_only, 0, t, false);
      ASSERT_EQ(r.found, reference.found) << trial << " -> " << t;
      if (r.found) {
        ASSERT_NEAR(r.cost, reference.cost, 1e-9) << trial << " -> " << t;
      }
    }
  }
}

TEST(AStar, ChecksOnlyTheCandidatesThatComeFirst) {
  // A 30 x 30 lattice, 0.5 m apart, joined by links only; a wall of invalid links across x = 7.25 m
  // with a gap at the top. The search must go round the wall, checking far fewer links than it relaxes.
  Roadmap g;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 30; ++x) g.addVertex({0.5 * x, 0.5 * y});
  g.link(1.2);
  auto crosses = [&](int a, int b) {
    const Point2D p = g.vertex(a), q = g.vertex(b);
    return (p.x - 7.25) * (q.x - 7.25) < 0.0 && std::min(p.y, q.y) < 13.0;
  };
  int calls = 0, candidates = 0;
  auto edge_valid = [&](int a, int b) {
    ++calls;
    return !crosses(a, b);
  };
  Roadmap valid_only;
  for (int v = 0; v < g.size(); ++v) valid_only.addVertex(g.vertex(v));
  for (int v = 0; v < g.size(); ++v) {
    g.forEachEdge(v, [&](const Roadmap::Edge& e) {
      ++candidates;
      if (v < e.to && !crosses(v, e.to)) valid_only.addEdge(v, e.to);
    });
  }
  const AStarResult r = aStar(g, 0, 29, true, edge_valid);  // bottom left to bottom right
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.cost, aStar(valid_only, 0, 29).cost, 1e-9);
  EXPECT_EQ(r.edges_checked, calls);
  EXPECT_LT(calls, candidates / 4) << calls << " of " << candidates;
  for (size_t i = 1; i < r.route.size(); ++i) EXPECT_FALSE(crosses(r.route[i - 1], r.route[i]));
}

TEST(Roadmap, LinksShrinkWhereVerticesCrowdAndStaySymmetric) {
  // A crowded 4 m square (100 vertices per m2) beside a sparse row (1 m apart): with 12 neighbours the
  // crowded vertices link within about 0.2 m, the sparse ones within the full radius.
  Roadmap g;
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> side(0.0, 4.0);
  constexpr int kCrowd = 1600;
  for (int i = 0; i < kCrowd; ++i) g.addVertex({side(rng), side(rng)});
  for (int i = 0; i < 10; ++i) g.addVertex({10.0 + i, 2.0});
  constexpr double kRadius = 1.5;
  g.link(kRadius, 12);
  std::set<std::pair<int, int>> links;
  size_t crowded_links = 0;
  for (int v = 0; v < g.size(); ++v) {
    g.forEachEdge(v, [&](const Roadmap::Edge& e) {
      EXPECT_FALSE(e.checked);
      EXPECT_LE(e.length, kRadius + 1e-12);
      links.insert({v, e.to});
      if (v < kCrowd) ++crowded_links;
    });
  }
  for (const auto& [a, b] : links) EXPECT_TRUE(links.count({b, a})) << a << " " << b;
  // Within the full radius each would have about 700.
  EXPECT_GT(crowded_links / static_cast<double>(kCrowd), 4.0);
  EXPECT_LT(crowded_links / static_cast<double>(kCrowd), 20.0);
  for (int v = kCrowd + 1; v < kCrowd + 9; ++v) {
    int sparse = 0;
    g.forEachEdge(v, [&](const Roadmap::Edge&) { ++sparse; });
    EXPECT_EQ(sparse, 2) << v;  // the row neighbours 1 m away
  }
}

TEST(AStar, ReparentsWhenACheaperWayArrives) {
  // 0 -> 2 directly costs 10; 0 -> 1 -> 2 costs 2 + 2: vertex 2 is first reached directly and re-parented.
  Roadmap g;
  for (int i = 0; i < 4; ++i) g.addVertex({0.0, 0.0});
  g.addEdge(0, 2, 10.0);
  g.addEdge(0, 1, 2.0);
  g.addEdge(1, 2, 2.0);
  g.addEdge(2, 3, 1.0);
  const AStarResult r = aStar(g, 0, 3, false);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.route, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_DOUBLE_EQ(r.cost, 5.0);
}

TEST(AStar, TrivialAndInvalidQueries) {
  Roadmap g;
  g.addVertex({0.0, 0.0});
  g.addVertex({1.0, 0.0});
  const AStarResult self = aStar(g, 1, 1);
  ASSERT_TRUE(self.found);
  EXPECT_EQ(self.route, (std::vector<int>{1}));
  EXPECT_FALSE(aStar(g, 0, 1).found);  // no edge
  EXPECT_THROW(aStar(g, 0, 2), std::invalid_argument);
  EXPECT_THROW(g.addEdge(0, 1, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace tb3_fsr
