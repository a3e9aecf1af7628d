// `plan`: plans on a map_server map without a ROS master and prints one JSON object per query.
//   plan --map M.yaml [--planner birrt|ompl_rrtconnect|ompl_rrtstar|ompl_prmstar] [--seed S]
//        [--inflation-radius R] [--connections K] [--no-shortcut] [--time-budget T]
//        (--start X Y --goal X Y | --queries FILE)
// FILE holds one "sx sy gx gy" per line ('#' comments and blank lines skipped). Map loading and inflation
// are timed once on stderr; a map that cannot be loaded prints {"status": "bad_map", ...} and exits 2.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/common/map_io.h"
#include "tb3_fsr/planning/planner_factory.h"

namespace {

using tb3_fsr::Point2D;

struct Query {
  Point2D start, goal;
  std::string error;  // a malformed line
};

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

void printResult(const tb3_fsr::PlanResult& r) {
  std::ostringstream out;
  char buffer[64];
  out << "{\"status\": " << jsonString(tb3_fsr::statusName(r.status)) << ", \"path\": [";
  for (size_t i = 0; i < r.path.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "%s[%.9g, %.9g]", i ? ", " : "", r.path[i].x, r.path[i].y);
    out << buffer;
  }
  std::snprintf(buffer, sizeof buffer, "], \"length\": %.6f, \"time_ms\": %.3f, \"nodes\": %zu", r.length, r.time_ms, r.nodes);
  out << buffer;
  if (!r.message.empty()) out << ", \"message\": " << jsonString(r.message);
  out << "}\n";
  std::cout << out.str() << std::flush;
}

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "plan: " << why << "\n"
            << "usage: plan --map M.yaml [--planner birrt|ompl_rrtconnect|ompl_rrtstar|ompl_prmstar] [--seed S]\n"
            << "            [--inflation-radius R] [--connections K] [--no-shortcut] [--time-budget T]\n"
            << "            (--start X Y --goal X Y | --queries FILE)\n";
  std::exit(1);
}

double number(const char* text, const std::string& option) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0') usage("not a number for " + option + ": " + text);
  return v;
}

std::vector<Query> readQueries(const std::string& file) {
  std::ifstream in(file);
  if (!in) usage("cannot read the queries file " + file);
  std::vector<Query> queries;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    std::vector<double> v;
    std::string word;
    Query q;
    while (fields >> word) {
      char* end = nullptr;
      const double x = std::strtod(word.c_str(), &end);
      if (*end != '\0') {
        q.error = "line " + std::to_string(n) + ": not a number: " + word;
        break;
      }
      v.push_back(x);
    }
    if (q.error.empty() && v.size() != 4) q.error = "line " + std::to_string(n) + ": expected 'sx sy gx gy'";
    if (q.error.empty()) q.start = {v[0], v[1]}, q.goal = {v[2], v[3]};
    queries.push_back(q);
  }
  return queries;
}

}  // namespace

int main(int argc, char** argv) {
  std::string map_file, planner_name = "birrt", queries_file;
  tb3_fsr::PlannerConfig config;
  tb3_fsr::CostmapParams costmap_params;
  bool have_start = false, have_goal = false;
  Point2D start, goal;
  auto need = [&](int i, int count, const std::string& option) {
    if (i + count >= argc) usage(option + " needs " + std::to_string(count) + " value(s)");
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--map") need(i, 1, a), map_file = argv[++i];
    else if (a == "--planner") need(i, 1, a), planner_name = argv[++i];
    else if (a == "--seed") need(i, 1, a), config.common.seed = static_cast<uint64_t>(number(argv[++i], a));
    else if (a == "--inflation-radius") need(i, 1, a), costmap_params.inflation_radius = number(argv[++i], a);
    else if (a == "--connections")
      need(i, 1, a), config.birrt.trees.connections = static_cast<int>(number(argv[++i], a));
    else if (a == "--time-budget") need(i, 1, a), config.common.time_budget = number(argv[++i], a);
    else if (a == "--no-shortcut") config.birrt.shortcut = false;
    else if (a == "--queries") need(i, 1, a), queries_file = argv[++i];
    else if (a == "--start") {
      need(i, 2, a);
      start = {number(argv[i + 1], a), number(argv[i + 2], a)};
      i += 2;
      have_start = true;
    } else if (a == "--goal") {
      need(i, 2, a);
      goal = {number(argv[i + 1], a), number(argv[i + 2], a)};
      i += 2;
      have_goal = true;
    } else if (a == "-h" || a == "--help") {
      usage("plans start-goal queries on a map");
    } else {
      usage("unknown option " + a);
    }
  }
  if (map_file.empty()) usage("--map is required");
  if (queries_file.empty() == !(have_start && have_goal)) usage("give either --start X Y --goal X Y or --queries FILE");
  if (!(costmap_params.inflation_radius >= 0.0)) usage("--inflation-radius must be >= 0");
  if (const std::string why = tb3_fsr::validate(config); !why.empty()) usage(why);

  std::unique_ptr<tb3_fsr::Planner> planner;
  try {
    planner = tb3_fsr::makePlanner(planner_name, config);
  } catch (const std::invalid_argument& e) {
    usage(e.what());
  }
  const std::vector<Query> queries = queries_file.empty() ? std::vector<Query>{{start, goal, ""}} : readQueries(queries_file);

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  tb3_fsr::OccupancyGrid grid;
  try {
    grid = tb3_fsr::loadMap(map_file);
  } catch (const tb3_fsr::MapLoadError& e) {
    std::cout << "{\"status\": \"bad_map\", \"message\": " << jsonString(e.what()) << "}" << std::endl;
    return 2;
  }
  const auto t1 = Clock::now();
  const tb3_fsr::Costmap costmap(grid, costmap_params);
  const auto t2 = Clock::now();
  std::fprintf(stderr, "plan: map %s (%dx%d at %.3f m) loaded in %.1f ms, inflated by %.3f m in %.1f ms\n",
               map_file.c_str(), grid.width, grid.height, grid.resolution,
               std::chrono::duration<double, std::milli>(t1 - t0).count(), costmap_params.inflation_radius,
               std::chrono::duration<double, std::milli>(t2 - t1).count());

  for (const Query& q : queries) {
    if (!q.error.empty()) {
      tb3_fsr::PlanResult bad;
      bad.status = tb3_fsr::PlanStatus::kInvalidRequest;
      bad.message = q.error;
      printResult(bad);
      continue;
    }
    printResult(planner->plan(costmap, q.start, q.goal));
  }
  return 0;
}
