// bench_planner [--out DIR] [--maps a,b,...] [--map M.yaml]... [--queries N] [--seed S] [--rrtstar-queries N]
//               [--rrtstar-budget T] [--save-maps]
// Every map of the benchmark (the bookstore maps when present, generated office floors and warehouses, the
// random 100 m field; generated at run time from fixed seeds), N reproducible start/goal pairs per map that
// the reference solves (free, >= 1 m apart; the reference is a 16-connected grid search on the inflated
// map, string-pulled). Side by side on the same pairs: the default BiRRT, the seed's single connection
// (K = 1, no links, no shortcut), OMPL RRTConnect + the same post-optimisation, and RRT* at a fixed budget
// with it (a quality reference, on the first --rrtstar-queries pairs only: it spends its whole budget).
// Every returned path and every reference is checked cell by cell (exact endpoints, every segment free);
// an invalid path counts as a failure. Prints a table per map, the targets and the verdict against
// RRTConnect; writes DIR/planner_bench_queries.csv (every query), DIR/planner_bench.csv (summary) and
// DIR/planner_bench.png. DIR defaults to $TB3_BENCH_OUT, else results/bench.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <time.h>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "tb3_fsr/common/map_io.h"
#include "tb3_fsr/common/random.h"
#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/planning/planner_factory.h"
#include "tb3_fsr/tools/bench_maps.h"
#include "tb3_fsr/tools/building_maps.h"
#include "tb3_fsr/tools/grid_search.h"
#include "tb3_fsr/tools/random_obstacle_map.h"

namespace {

using namespace tb3_fsr;
using Clock = std::chrono::steady_clock;

// The targets for the default BiRRT on every map.
constexpr double kMinSuccess = 0.995, kMaxRatioMedian = 1.02, kMaxRatioP90 = 1.10;
constexpr double kMaxTimeMedianMs = 5.0, kMaxTimeP90Ms = 20.0;
// BEATS RRTConnect: lower median time and a median length ratio at most this much higher.
constexpr double kRatioTolerance = 0.005;

struct Query {
  Point2D start, goal;
  double reference = 0.0;
};

struct Variant {
  std::string label;
  std::string planner;
  PlannerConfig config;
  int max_queries = -1;  // all
};

struct Summary {
  std::string map, label;
  int n = 0, ok = 0, invalid = 0;
  double time_med = 0, time_p90 = 0, ratio_med = 0, ratio_p90 = 0, cpu_med = 0, cpu_p90 = 0;
  double successRate() const { return n > 0 ? static_cast<double>(ok) / n : 0.0; }
};

struct BenchMap {
  std::string name;
  std::function<OccupancyGrid()> make;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  // Nearest rank.
  const size_t k = static_cast<size_t>(std::ceil(q * v.size()));
  return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}

// CPU time of this thread: unlike the planners' wall-clock times, not stretched when other processes share the cores.
double threadCpuMs() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// Exact endpoints and every segment free by the costmap's cell traversal.
bool validPath(const MotionCheck& check, const std::vector<Point2D>& path, const Point2D& start, const Point2D& goal) {
  if (path.size() < 2 || path.front().x != start.x || path.front().y != start.y || path.back().x != goal.x ||
      path.back().y != goal.y) {
    return false;
  }
  for (size_t i = 1; i < path.size(); ++i) {
    if (!check.isValid(path[i - 1], path[i])) return false;
  }
  return true;
}

std::vector<Query> makeQueries(const Costmap& costmap, int n, uint64_t seed, int* rejected) {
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
    const MotionCheck check(costmap, q.start);
    const GridSearchResult ref = searchGrid16(check, q.start, q.goal);
    if (!ref.found) continue;
    if (!validPath(check, ref.path, q.start, q.goal)) {
      ++*rejected;  // never seen; a reference that fails its own check must not judge the planners
      continue;
    }
    q.reference = ref.length;
    queries.push_back(q);
  }
  return queries;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

// The map as a map_server pair (PGM + YAML), for the `plan` CLI and RViz.
void saveMap(const OccupancyGrid& g, const std::string& dir, const std::string& name) {
  cv::Mat image(g.height, g.width, CV_8U);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const int8_t v = g.at({x, y});
      image.at<uint8_t>(g.height - 1 - y, x) = v < 0 ? 205 : v > 50 ? 0 : 254;
    }
  }
  cv::imwrite(dir + "/" + name + ".pgm", image);
  std::ofstream yaml(dir + "/" + name + ".yaml");
  yaml << "image: " << name << ".pgm\nresolution: " << g.resolution << "\norigin: [" << g.origin.x << ", " << g.origin.y
       << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
}

std::vector<BenchMap> builtinMaps() {
  std::vector<BenchMap> maps;
  // The project's bookstore map and the seed author's gmapping map beside the clone, when present.
  const std::vector<std::string> bookstores = bookstoreMaps(TB3_FSR_REPO_DIR);
  if (bookstores.size() < 2) std::printf("bench_planner: %zu of the 2 bookstore maps found\n", bookstores.size());
  for (const std::string& file : bookstores) {
    const std::string name = file.substr(file.find_last_of('/') + 1);
    maps.push_back({name.substr(0, name.rfind('.')), [file] { return loadMap(file); }});
  }
  maps.push_back({"office_60m", [] { return officeFloorMap({60.0, 36.0, 0.05, 1}); }});
  maps.push_back({"office_80m", [] { return officeFloorMap({80.0, 48.0, 0.05, 2}); }});
  maps.push_back({"warehouse_5cm", [] { return warehouseMap({60.0, 40.0, 0.05, 0.65, 0.95, 3}); }});
  maps.push_back({"warehouse_3cm", [] { return warehouseMap({48.0, 32.0, 0.03, 0.65, 0.95, 4}); }});
  maps.push_back({"random_100m", [] { return randomObstacleMap(RandomObstacleMapParams{}); }});
  return maps;
}

const char* mark(bool met) { return met ? "MET" : "MISSED"; }

}  // namespace

int main(int argc, char** argv) {
  const char* env_out = std::getenv("TB3_BENCH_OUT");
  std::string out_dir = env_out != nullptr && *env_out != '\0' ? env_out : "results/bench";
  std::vector<std::string> only, extra;
  int n = 200, rrtstar_queries = 10;
  uint64_t seed = 1;
  double rrtstar_budget = 1.0;
  bool save_maps = false, only_birrt = false;
  PlannerConfig tuned;  // the default BiRRT, changed by the tuning options
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--out" && has_value) out_dir = argv[++i];
    else if (a == "--maps" && has_value) only = splitList(argv[++i]);
    else if (a == "--map" && has_value) extra.push_back(argv[++i]);
    else if (a == "--queries" && has_value) n = std::atoi(argv[++i]);
    else if (a == "--seed" && has_value) seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--rrtstar-queries" && has_value) rrtstar_queries = std::atoi(argv[++i]);
    else if (a == "--rrtstar-budget" && has_value) rrtstar_budget = std::atof(argv[++i]);
    else if (a == "--save-maps") save_maps = true;
    else if (a == "--tree-size" && has_value) tuned.birrt.trees.tree_size = std::atoi(argv[++i]);
    else if (a == "--connections" && has_value) tuned.birrt.trees.connections = std::atoi(argv[++i]);
    else if (a == "--step" && has_value) tuned.birrt.trees.step = tuned.birrt.trees.max_connect_edge = std::atof(argv[++i]);
    else if (a == "--link-radius" && has_value) tuned.birrt.roadmap_link_radius = std::atof(argv[++i]);
    else if (a == "--improve-rounds" && has_value) tuned.birrt.improve_rounds = std::atoi(argv[++i]);
    else if (a == "--improve-tolerance" && has_value) tuned.birrt.improve_tolerance = std::atof(argv[++i]);
    else if (a == "--local-share" && has_value) tuned.birrt.trees.local_share = std::atof(argv[++i]);
    else if (a == "--local-margin" && has_value) tuned.birrt.trees.local_margin = std::atof(argv[++i]);
    else if (a == "--no-balance") tuned.birrt.trees.balance = false;
    else if (a == "--improve-density" && has_value) tuned.birrt.improve_density = std::atof(argv[++i]);
    else if (a == "--improve-dense-samples" && has_value)
      tuned.birrt.improve_dense_samples = std::atol(argv[++i]);
    else if (a == "--link-neighbours" && has_value) tuned.birrt.roadmap_link_neighbours = std::atoi(argv[++i]);
    else if (a == "--time-budget" && has_value) tuned.common.time_budget = std::atof(argv[++i]);
    else if (a == "--only-birrt") only_birrt = true;
    else {
      std::fprintf(stderr, "usage: bench_planner [--out DIR] [--maps a,b,...] [--map M.yaml]... [--queries N] [--seed S]\n"
                           "                     [--rrtstar-queries N] [--rrtstar-budget T] [--save-maps]\n");
      return 1;
    }
  }
  if (n < 1 || rrtstar_queries < 0 || !(rrtstar_budget > 0.0)) {
    std::fprintf(stderr, "bench_planner: --queries must be >= 1, --rrtstar-queries >= 0, --rrtstar-budget > 0\n");
    return 1;
  }
  std::system(("mkdir -p '" + out_dir + "/maps'").c_str());

  std::vector<BenchMap> maps;
  for (const BenchMap& m : builtinMaps()) {
    if (only.empty() || std::find(only.begin(), only.end(), m.name) != only.end()) maps.push_back(m);
  }
  for (const std::string& file : extra) {
    maps.push_back({file.substr(file.find_last_of('/') + 1), [file] { return loadMap(file); }});
  }

  const PlannerConfig defaults;
  std::vector<Variant> variants{{"birrt", "birrt", tuned}};
  Variant report{"birrt_seed_k1", "birrt", defaults};
  report.config.birrt = BiRRTPipelineParams::seedReport();
  variants.push_back(report);
  Variant connect{"ompl_rrtconnect_shortcut", "ompl_rrtconnect", defaults};
  connect.config.ompl.shortcut = true;
  connect.config.ompl.shortcut_spacing = defaults.birrt.shortcut_spacing;
  variants.push_back(connect);
  if (only_birrt) variants.resize(1);
  if (rrtstar_queries > 0 && !only_birrt) {
    Variant star{"ompl_rrtstar_shortcut", "ompl_rrtstar", defaults};
    star.config.ompl.shortcut = true;
    star.config.ompl.shortcut_spacing = defaults.birrt.shortcut_spacing;
    star.config.ompl.anytime_budget = rrtstar_budget;
    star.config.common.time_budget = rrtstar_budget + 1.0;
    star.max_queries = rrtstar_queries;
    variants.push_back(star);
  }
  for (Variant& v : variants) {
    v.config.common.seed = seed;
    v.config.common.debug = false;
  }

  std::ofstream raw(out_dir + "/planner_bench_queries.csv");
  raw << "map,variant,query,sx,sy,gx,gy,status,valid,time_ms,cpu_ms,length,reference,ratio,nodes\n";
  std::vector<Summary> summaries;
  const auto bench_begin = Clock::now();
  for (const BenchMap& m : maps) {
    OccupancyGrid grid;
    try {
      grid = m.make();
    } catch (const MapLoadError& e) {
      std::fprintf(stderr, "bench_planner: %s\n", e.what());
      return 2;
    }
    if (save_maps) saveMap(grid, out_dir + "/maps", m.name);
    const auto t0 = Clock::now();
    const Costmap costmap(grid, CostmapParams{});
    const auto t1 = Clock::now();
    int rejected = 0;
    const std::vector<Query> queries = makeQueries(costmap, n, seed, &rejected);
    const auto t2 = Clock::now();
    std::printf("\n== %s: %.0f m x %.0f m at %g m (%dx%d cells, %.0f m2 free), inflation %.0f ms, %d references in %.1f s%s\n",
                m.name.c_str(), grid.width * grid.resolution, grid.height * grid.resolution, grid.resolution, grid.width,
                grid.height, costmap.freeCellCount() * grid.resolution * grid.resolution,
                std::chrono::duration<double, std::milli>(t1 - t0).count(), n, std::chrono::duration<double>(t2 - t1).count(),
                rejected ? (" (" + std::to_string(rejected) + " invalid references dropped)").c_str() : "");
    std::printf("%-26s %5s %8s %8s %9s %9s %9s %9s %8s %8s\n", "variant", "n", "success", "invalid", "t_med ms", "t_p90 ms",
                "cpu_med", "cpu_p90", "len_med", "len_p90");
    for (const Variant& v : variants) {
      auto planner = makePlanner(v.planner, v.config);
      std::vector<double> times, cpu_times, ratios;
      Summary s{m.name, v.label};
      const size_t count = v.max_queries < 0 ? queries.size() : std::min<size_t>(queries.size(), v.max_queries);
      for (size_t i = 0; i < count; ++i) {
        const Query& q = queries[i];
        const double cpu0 = threadCpuMs();
        const PlanResult r = planner->plan(costmap, q.start, q.goal);
        const double cpu = threadCpuMs() - cpu0;
        cpu_times.push_back(cpu);
        const bool valid = r.ok() && validPath(MotionCheck(costmap, q.start), r.path, q.start, q.goal);
        ++s.n;
        if (r.ok() && !valid) ++s.invalid;
        const double ratio = valid ? r.length / q.reference : std::nan("");
        if (valid) {
          ++s.ok;
          ratios.push_back(ratio);
        }
        // Time over every query: a failure costs what it spent.
        times.push_back(r.time_ms);
        char line[320];
        std::snprintf(line, sizeof line, "%s,%s,%zu,%.4f,%.4f,%.4f,%.4f,%s,%d,%.4f,%.4f,%.4f,%.4f,%.5f,%zu\n", m.name.c_str(),
                      v.label.c_str(), i, q.start.x, q.start.y, q.goal.x, q.goal.y, statusName(r.status), valid ? 1 : 0,
                      r.time_ms, cpu, r.length, q.reference, ratio, r.nodes);
        raw << line;
      }
      s.time_med = percentile(times, 0.5), s.time_p90 = percentile(times, 0.9);
      s.cpu_med = percentile(cpu_times, 0.5), s.cpu_p90 = percentile(cpu_times, 0.9);
      s.ratio_med = percentile(ratios, 0.5), s.ratio_p90 = percentile(ratios, 0.9);
      std::printf("%-26s %5d %7.1f%% %8d %9.3f %9.3f %9.3f %9.3f %8.4f %8.4f\n", v.label.c_str(), s.n, 100.0 * s.successRate(),
                  s.invalid, s.time_med, s.time_p90, s.cpu_med, s.cpu_p90, s.ratio_med, s.ratio_p90);
      std::fflush(stdout);
      summaries.push_back(s);
    }
  }
  raw.close();
  std::ofstream csv(out_dir + "/planner_bench.csv");
  csv << "map,variant,queries,success_rate,invalid,time_median_ms,time_p90_ms,cpu_median_ms,cpu_p90_ms,length_ratio_median,"
         "length_ratio_p90\n";
  for (const Summary& s : summaries) {
    char line[256];
    std::snprintf(line, sizeof line, "%s,%s,%d,%.4f,%d,%.4f,%.4f,%.4f,%.4f,%.5f,%.5f\n", s.map.c_str(), s.label.c_str(), s.n,
                  s.successRate(), s.invalid, s.time_med, s.time_p90, s.cpu_med, s.cpu_p90, s.ratio_med, s.ratio_p90);
    csv << line;
  }
  csv.close();

  auto find = [&](const std::string& map, const std::string& label) -> const Summary* {
    for (const Summary& s : summaries) if (s.map == map && s.label == label) return &s;
    return nullptr;
  };
  std::printf("\n== targets of the default BiRRT (success >= %.1f%%, length median <= %.2f, p90 <= %.2f, time median <= %.0f ms, "
              "p90 <= %.0f ms) and the verdict against RRTConnect + the same post-optimisation (BEATS: lower median time, "
              "median length <= its + %.3f)\n",
              100 * kMinSuccess, kMaxRatioMedian, kMaxRatioP90, kMaxTimeMedianMs, kMaxTimeP90Ms, kRatioTolerance);
  int missed = 0;
  for (const BenchMap& m : maps) {
    const Summary* b = find(m.name, "birrt");
    const Summary* c = find(m.name, "ompl_rrtconnect_shortcut");
    if (c == nullptr) c = b;
    const bool targets[5] = {b->successRate() >= kMinSuccess, b->ratio_med <= kMaxRatioMedian, b->ratio_p90 <= kMaxRatioP90,
                             b->time_med <= kMaxTimeMedianMs, b->time_p90 <= kMaxTimeP90Ms};
    for (bool t : targets) missed += t ? 0 : 1;
    const bool beats = b->time_med < c->time_med && b->ratio_med <= c->ratio_med + kRatioTolerance;
    std::printf("%-20s success %5.1f%% %-6s len %.4f %-6s p90 %.4f %-6s t %.3f ms %-6s p90 %.3f ms %-6s | vs RRTConnect "
                "t %.3f ms, len %.4f -> %s\n",
                m.name.c_str(), 100 * b->successRate(), mark(targets[0]), b->ratio_med, mark(targets[1]), b->ratio_p90,
                mark(targets[2]), b->time_med, mark(targets[3]), b->time_p90, mark(targets[4]), c->time_med, c->ratio_med,
                beats ? "BEATS" : "DOES NOT BEAT");
  }
  std::printf("targets missed: %d of %zu; total %.1f s\n", missed, 5 * maps.size(),
              std::chrono::duration<double>(Clock::now() - bench_begin).count());
  const std::string plot = "/usr/bin/python3 '" + std::string(TB3_FSR_TOOLS_DIR) + "/plot_bench_planner.py' '" + out_dir +
                           "/planner_bench.csv' '" + out_dir + "/planner_bench.png'";
  if (std::system(plot.c_str()) != 0) std::fprintf(stderr, "bench_planner: the plot failed (CSV written)\n");
  return 0;
}
