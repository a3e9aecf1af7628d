// bench_planner --out DIR [--map M.yaml]... [--queries N] [--seed S] [--anytime-budget T] [--ks 1,2,3,5,8]
//               [--link-radius R] [--spacing S] [--no-random-map]
// N reproducible start/goal pairs per map (free, >= 1 m apart, connected by the reference: a 16-connected
// grid search on the inflated map, string-pulled), every planner variant on the same pairs in the same
// run: success rate, median / p90 planning time and length / reference length. Writes
// DIR/planner_bench_queries.csv (every query), DIR/planner_bench.csv (summary) and DIR/planner_bench.png.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "tb3_fsr/common/map_io.h"
#include "tb3_fsr/common/random.h"
#include "tb3_fsr/planning/birrt_planner.h"
#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/planning/planner_factory.h"
#include "tb3_fsr/tools/bench_maps.h"
#include "tb3_fsr/tools/grid_search.h"
#include "tb3_fsr/tools/random_obstacle_map.h"

namespace {

using namespace tb3_fsr;
using Clock = std::chrono::steady_clock;

struct Query {
  Point2D start, goal;
  double reference = 0.0;
};

struct Variant {
  std::string label;
  std::string planner;
  PlannerConfig config;
};

struct Summary {
  std::string map, label;
  int n = 0, ok = 0;
  double time_med = 0, time_p90 = 0, ratio_med = 0, ratio_p90 = 0;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  // Nearest rank.
  const size_t k = static_cast<size_t>(std::ceil(q * v.size()));
  return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}

std::vector<Query> makeQueries(const Costmap& costmap, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const OccupancyGrid& g = costmap.grid();
  auto randomFree = [&] {
    while (true) {
      const Point2D p{g.origin.x + uniform01(rng) * g.width * g.resolution,
                      g.origin.y + uniform01(rng) * g.height * g.resolution};
      if (costmap.isFree(p)) return p;
    }
  };
  std::vector<Query> queries;
  while (static_cast<int>(queries.size()) < n) {
    Query q{randomFree(), randomFree(), 0.0};
    if (distance(q.start, q.goal) < 1.0 || costmap.component(costmap.cellOf(q.start)) != costmap.component(costmap.cellOf(q.goal))) continue;
    const GridSearchResult ref = searchGrid16(MotionCheck(costmap, q.start), q.start, q.goal);
    if (!ref.found) continue;
    q.reference = ref.length;
    queries.push_back(q);
  }
  return queries;
}

std::vector<int> parseList(const std::string& text) {
  std::vector<int> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(std::atoi(item.c_str()));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = "results/bench";
  std::vector<std::string> maps;
  int n = 200;
  uint64_t seed = 1;
  double anytime_budget = 0.1;
  std::vector<int> ks{1, 2, 3, 5, 8, 12};
  bool random_map = true;
  double link_radius = BiRRTPipelineParams{}.roadmap_link_radius;
  double spacing = BiRRTPipelineParams{}.shortcut_spacing;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--out" && has_value) out_dir = argv[++i];
    else if (a == "--map" && has_value) maps.push_back(argv[++i]);
    else if (a == "--queries" && has_value) n = std::atoi(argv[++i]);
    else if (a == "--seed" && has_value) seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--anytime-budget" && has_value) anytime_budget = std::atof(argv[++i]);
    else if (a == "--ks" && has_value) ks = parseList(argv[++i]);
    else if (a == "--no-random-map") random_map = false;
    else if (a == "--link-radius" && has_value) link_radius = std::atof(argv[++i]);
    else if (a == "--spacing" && has_value) spacing = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: bench_planner --out DIR [--map M.yaml]... [--queries N] [--seed S] "
                           "[--anytime-budget T] [--ks 1,2,3,5,8] [--link-radius R] [--spacing S] [--no-random-map]\n");
      return 1;
    }
  }
  if (maps.empty()) {
    if (const std::string m = defaultBookstoreMap(TB3_FSR_REPO_DIR); !m.empty()) maps.push_back(m);
    if (maps.empty()) std::printf("bench_planner: no bookstore map found, only the random map\n");
  }
  std::system(("mkdir -p '" + out_dir + "'").c_str());

  const PlannerConfig defaults;
  std::vector<Variant> variants;
  for (int k : ks) {
    Variant v{"birrt_k" + std::to_string(k) + "_shortcut", "birrt", defaults};
    v.config.birrt.trees.connections = k;
    v.config.birrt.roadmap_link_radius = 0.0;  // the seed's roadmap: trees and connection edges only
    variants.push_back(v);
  }
  for (int k : ks) {
    Variant v{"birrt_k" + std::to_string(k) + "_link_shortcut", "birrt", defaults};
    v.config.birrt.trees.connections = k;
    v.config.birrt.roadmap_link_radius = link_radius;
    variants.push_back(v);
  }
  for (int k : {1, defaults.birrt.trees.connections}) {
    Variant v{"birrt_k" + std::to_string(k), "birrt", defaults};
    v.config.birrt.trees.connections = k;
    v.config.birrt.shortcut = false;
    v.config.birrt.roadmap_link_radius = 0.0;
    variants.push_back(v);
  }
  for (const std::string& p : plannerNames()) {
    if (p.rfind("ompl_", 0) != 0) continue;
    Variant v{p, p, defaults};
    v.config.ompl.anytime_budget = anytime_budget;
    variants.push_back(v);
  }
  for (Variant& v : variants) {
    v.config.common.seed = seed;
    v.config.common.debug = false;
    v.config.birrt.shortcut_spacing = spacing;
  }

  std::vector<std::pair<std::string, OccupancyGrid>> grids;
  for (const std::string& m : maps) {
    try {
      grids.emplace_back(m.substr(m.find_last_of('/') + 1), loadMap(m));
    } catch (const MapLoadError& e) {
      std::fprintf(stderr, "bench_planner: %s\n", e.what());
      return 2;
    }
  }
  if (random_map) grids.emplace_back("random_100m", randomObstacleMap(RandomObstacleMapParams{}));

  std::ofstream raw(out_dir + "/planner_bench_queries.csv");
  raw << "map,variant,query,sx,sy,gx,gy,status,time_ms,length,reference,ratio,nodes\n";
  std::vector<Summary> summaries;
  const auto bench_begin = Clock::now();
  for (const auto& [map_name, grid] : grids) {
    const auto t0 = Clock::now();
    const Costmap costmap(grid, CostmapParams{});
    const auto t1 = Clock::now();
    const std::vector<Query> queries = makeQueries(costmap, n, seed);
    const auto t2 = Clock::now();
    std::printf("\n== %s: %dx%d cells, inflation %.1f ms, %d queries with reference in %.1f s\n", map_name.c_str(),
                grid.width, grid.height, std::chrono::duration<double, std::milli>(t1 - t0).count(), n,
                std::chrono::duration<double>(t2 - t1).count());
    std::printf("%-22s %8s %10s %10s %10s %10s\n", "variant", "success", "t_med ms", "t_p90 ms", "len_med", "len_p90");
    for (const Variant& v : variants) {
      auto planner = makePlanner(v.planner, v.config);
      std::vector<double> times, ratios;
      Summary s{map_name, v.label};
      for (size_t i = 0; i < queries.size(); ++i) {
        const Query& q = queries[i];
        const PlanResult r = planner->plan(costmap, q.start, q.goal);
        ++s.n;
        const double ratio = r.ok() ? r.length / q.reference : std::nan("");
        if (r.ok()) {
          ++s.ok;
          ratios.push_back(ratio);
        }
        // Time over every query: a failure costs its full budget.
        times.push_back(r.time_ms);
        char line[256];
        std::snprintf(line, sizeof line, "%s,%s,%zu,%.4f,%.4f,%.4f,%.4f,%s,%.4f,%.4f,%.4f,%.4f,%zu\n", map_name.c_str(),
                      v.label.c_str(), i, q.start.x, q.start.y, q.goal.x, q.goal.y, statusName(r.status), r.time_ms,
                      r.length, q.reference, ratio, r.nodes);
        raw << line;
      }
      s.time_med = percentile(times, 0.5), s.time_p90 = percentile(times, 0.9);
      s.ratio_med = percentile(ratios, 0.5), s.ratio_p90 = percentile(ratios, 0.9);
      std::printf("%-22s %7.1f%% %10.3f %10.3f %10.3f %10.3f\n", v.label.c_str(), 100.0 * s.ok / s.n, s.time_med,
                  s.time_p90, s.ratio_med, s.ratio_p90);
      std::fflush(stdout);
      summaries.push_back(s);
    }
  }
  std::ofstream csv(out_dir + "/planner_bench.csv");
  csv << "map,variant,queries,success_rate,time_median_ms,time_p90_ms,length_ratio_median,length_ratio_p90\n";
  for (const Summary& s : summaries) {
    char line[256];
    std::snprintf(line, sizeof line, "%s,%s,%d,%.4f,%.4f,%.4f,%.4f,%.4f\n", s.map.c_str(), s.label.c_str(), s.n,
                  static_cast<double>(s.ok) / s.n, s.time_med, s.time_p90, s.ratio_med, s.ratio_p90);
    csv << line;
  }
  csv.close();

  // Targets of issue 5, on the bookstore map (the first map) and the random 100 m map.
  std::printf("\n== targets (default BiRRT: K=%d, roadmap links %.2f m, shortcutting)\n",
              defaults.birrt.trees.connections, link_radius);
  const std::string best = "birrt_k" + std::to_string(defaults.birrt.trees.connections) + "_link_shortcut";
  auto find = [&](const std::string& map, const std::string& label) -> const Summary* {
    for (const Summary& s : summaries) if (s.map == map && s.label == label) return &s;
    return nullptr;
  };
  for (const auto& [map_name, grid] : grids) {
    const Summary* b = find(map_name, best);
    const Summary* c = find(map_name, "ompl_rrtconnect");
    if (b == nullptr) continue;
    const double success = 100.0 * b->ok / b->n;
    if (map_name == "random_100m") {
      std::printf("%s: success %.1f%% (target >= 99%%) %s\n", map_name.c_str(), success, success >= 99.0 ? "MET" : "MISSED");
    } else {
      std::printf("%s: success %.1f%% (>= 99.5%%) %s; median time %.3f ms (<= 5) %s; median length %.3f x ref (<= 1.05) %s\n",
                  map_name.c_str(), success, success >= 99.5 ? "MET" : "MISSED", b->time_med, b->time_med <= 5.0 ? "MET" : "MISSED",
                  b->ratio_med, b->ratio_med <= 1.05 ? "MET" : "MISSED");
    }
    if (c != nullptr) {
      std::printf("%s: vs ompl_rrtconnect + simplifier: time %.3f vs %.3f ms (%.1fx), length %.3f vs %.3f -> %s\n", map_name.c_str(),
                  b->time_med, c->time_med, c->time_med / b->time_med, b->ratio_med, c->ratio_med,
                  (b->time_med < c->time_med && b->ratio_med <= c->ratio_med) ? "BEATS" : "DOES NOT BEAT");
    }
  }
  std::printf("total %.1f s\n", std::chrono::duration<double>(Clock::now() - bench_begin).count());
  const std::string plot = "/usr/bin/python3 '" + std::string(TB3_FSR_TOOLS_DIR) + "/plot_bench_planner.py' '" + out_dir +
                           "/planner_bench.csv' '" + out_dir + "/planner_bench.png'";
  if (std::system(plot.c_str()) != 0) std::fprintf(stderr, "bench_planner: the plot failed (CSV written)\n");
  return 0;
}
