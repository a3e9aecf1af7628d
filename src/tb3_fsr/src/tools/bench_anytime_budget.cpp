// bench_anytime_budget [--out DIR] [--map M.yaml] [--queries N] [--seed S] [--anytime-budget T]
// Whether the anytime OMPL planners (RRT*, PRM*) end within their budget as the planner node runs them (its
// default parameters, RViz debug output on): N seeded start/goal pairs (free, >= 2 m apart, connected) on the
// committed bookstore map; prints the median and maximum planning time (search + simplification + debug
// copy, as /planner/status reports it) against anytime_budget + 10 ms. --out is accepted for ./run bench
// (nothing is written).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "tb3_fsr/common/map_io.h"
#include "tb3_fsr/common/random.h"
#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/planning/planner_factory.h"

namespace {

using namespace tb3_fsr;

constexpr double kMarginMs = 10.0;  // issue 11, item 13: solve + simplify end within the budget + 10 ms

std::vector<std::pair<Point2D, Point2D>> queries(const Costmap& costmap, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Point2D lo = costmap.freeMin(), hi = costmap.freeMax();
  auto randomFree = [&] {
    while (true) {
      const Point2D p{uniform(rng, lo.x, hi.x), uniform(rng, lo.y, hi.y)};
      if (costmap.isFree(p)) return p;
    }
  };
  std::vector<std::pair<Point2D, Point2D>> out;
  while (static_cast<int>(out.size()) < n) {
    const Point2D s = randomFree(), g = randomFree();
    if (distance(s, g) >= 2.0 && costmap.component(costmap.cellOf(s)) == costmap.component(costmap.cellOf(g)))
      out.emplace_back(s, g);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string map = std::string(TB3_FSR_REPO_DIR) + "/maps/bookstore.yaml";
  int n = 12;
  uint64_t seed = 1;
  PlannerConfig config;  // the node's defaults (config/planner.yaml), debug output on as in the node
  for (int i = 1; i < argc; i += 2) {
    const std::string a = argv[i];
    if (i + 1 == argc) n = 0;  // an option without its value: usage
    else if (a == "--out") continue;
    else if (a == "--map") map = argv[i + 1];
    else if (a == "--queries") n = std::atoi(argv[i + 1]);
    else if (a == "--seed") seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (a == "--anytime-budget") config.ompl.anytime_budget = std::atof(argv[i + 1]);
    else n = 0;
    if (n < 1) {
      std::fprintf(stderr, "usage: bench_anytime_budget [--out DIR] [--map M.yaml] [--queries N] [--seed S] "
                           "[--anytime-budget T]\n");
      return 1;
    }
  }
  if (const std::string why = validate(config); !why.empty()) {
    std::fprintf(stderr, "bench_anytime_budget: %s\n", why.c_str());
    return 1;
  }
  Costmap costmap;
  try {
    costmap = Costmap(loadMap(map), CostmapParams{});
  } catch (const MapLoadError& e) {
    std::fprintf(stderr, "bench_anytime_budget: %s\n", e.what());
    return 2;
  }
  config.common.seed = seed;
  const auto pairs = queries(costmap, n, seed);
  const double limit = config.ompl.anytime_budget * 1000.0 + kMarginMs;
  std::printf("bench_anytime_budget: %s, %d queries, anytime_budget %.0f ms, limit %.0f ms\n", map.c_str(), n,
              config.ompl.anytime_budget * 1000.0, limit);
  std::printf("%-14s %8s %10s %10s %10s %8s\n", "planner", "success", "t_med ms", "t_max ms", "limit ms", "verdict");
  bool all_met = true;
  for (const char* name : {"ompl_rrtstar", "ompl_prmstar"}) {
    auto planner = makePlanner(name, config);
    std::vector<double> times;
    int ok = 0;
    for (const auto& [s, g] : pairs) {
      const PlanResult r = planner->plan(costmap, s, g);
      ok += r.ok();
      times.push_back(r.time_ms);
    }
    std::sort(times.begin(), times.end());
    const double worst = times.back();
    const bool met = worst <= limit;
    all_met = all_met && met;
    std::printf("%-14s %7d/%d %10.1f %10.1f %10.0f %8s\n", name, ok, n, times[times.size() / 2], worst, limit,
                met ? "MET" : "MISSED");
  }
  return all_met ? 0 : 3;
}
