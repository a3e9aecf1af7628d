// `plan`: plans on a map_server map without a ROS master and prints one JSON object per query.
//   plan --map M.yaml [--profile default|report] [--planner birrt|ompl_rrtconnect|ompl_rrtstar|ompl_prmstar]
//        [--seed S] [--inflation-radius R] [--connections K] [--link-radius R] [--seed-growth]
//        [--no-shortcut] [--time-budget T] (--start X Y --goal X Y | --queries FILE)
// The parameters are the profile's (config/planner.yaml and its overlay: tools/profile.h); the options override.
// --seed-growth: the BiRRT grown as the seed grows it, stopping after K connections (no improvement rounds).
// FILE holds one "sx sy gx gy" per line ('#' comments and blank lines skipped); numbers are plain decimals
// ("0x10", "inf", "nan" are errors). Output is always valid JSON (bytes that are not UTF-8 become U+FFFD).
// Map loading and inflation are timed once on stderr, with the free-cell count.
// Exit status: 0 when at least one query was well-formed (planning failures are results, in the JSON);
// 1 for a usage error or a queries file that cannot be read (a directory, say); 2 for a map that cannot be
// loaded (after printing {"status": "bad_map", ...}); 3 when no line of the queries file is a well-formed
// query (each malformed line prints an invalid_request object naming the file and the line).
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/common/decimal.h"
#include "tb3_fsr/common/map_io.h"
#include "tb3_fsr/planning/planner_factory.h"
#include "tb3_fsr/tools/profile.h"

namespace {

using tb3_fsr::parseDecimal;
using tb3_fsr::Point2D;

struct Query {
  Point2D start, goal;
  std::string error;  // a malformed line
};

// Length of the well-formed UTF-8 sequence (RFC 3629: no overlong forms, surrogates or code points beyond
// U+10FFFF) that starts s[i], or 0 when the byte there starts none.
size_t utf8SequenceLength(const std::string& s, size_t i) {
  const auto byte = [&s](size_t k) { return k < s.size() ? static_cast<unsigned char>(s[k]) : 0u; };
  const auto in = [](unsigned v, unsigned lo, unsigned hi) { return v >= lo && v <= hi; };
  const unsigned b0 = byte(i), b1 = byte(i + 1);
  if (b0 < 0x80) return 1;
  size_t n = 0;
  bool second_ok = in(b1, 0x80, 0xBF);
  if (in(b0, 0xC2, 0xDF)) n = 2;
  else if (b0 == 0xE0) n = 3, second_ok = in(b1, 0xA0, 0xBF);
  else if (in(b0, 0xE1, 0xEC) || in(b0, 0xEE, 0xEF)) n = 3;
  else if (b0 == 0xED) n = 3, second_ok = in(b1, 0x80, 0x9F);
  else if (b0 == 0xF0) n = 4, second_ok = in(b1, 0x90, 0xBF);
  else if (in(b0, 0xF1, 0xF3)) n = 4;
  else if (b0 == 0xF4) n = 4, second_ok = in(b1, 0x80, 0x8F);
  if (n == 0 || !second_ok) return 0;
  for (size_t k = 2; k < n; ++k)
    if (!in(byte(i + k), 0x80, 0xBF)) return 0;
  return n;
}

// A JSON string literal; a byte that is not part of well-formed UTF-8 becomes U+FFFD.
std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const size_t n = utf8SequenceLength(s, i);
    if (n == 0) {
      out += "\\ufffd";
      ++i;
      continue;
    }
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else {
      out.append(s, i, n);
    }
    i += n;
  }
  return out + "\"";
}

void printResult(const tb3_fsr::PlanResult& r) {
  std::ostringstream out;
  char buffer[64];
  out << "{\"status\": " << jsonString(tb3_fsr::statusName(r.status)) << ", \"path\": [";
  for (size_t i = 0; i < r.path.size(); ++i) {
    // %.17g: every double printed exactly (the Python binding is compared with it to 1e-9 m).
    std::snprintf(buffer, sizeof buffer, "%s[%.17g, %.17g]", i ? ", " : "", r.path[i].x, r.path[i].y);
    out << buffer;
  }
  std::snprintf(buffer, sizeof buffer, "], \"length\": %.6f, \"time_ms\": %.3f, \"nodes\": %zu", r.length, r.time_ms, r.nodes);
  out << buffer;
  if (!r.message.empty()) out << ", \"message\": " << jsonString(r.message);
  out << "}\n";
  std::cout << out.str() << std::flush;
}

[[noreturn]] void fatal(const std::string& why) {
  std::cerr << "plan: " << why << "\n";
  std::exit(1);
}

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "plan: " << why << "\n"
            << "usage: plan --map M.yaml [--profile default|report]\n"
            << "            [--planner birrt|ompl_rrtconnect|ompl_rrtstar|ompl_prmstar] [--seed S]\n"
            << "            [--inflation-radius R] [--connections K] [--link-radius R] [--seed-growth]\n"
            << "            [--no-shortcut] [--time-budget T] (--start X Y --goal X Y | --queries FILE)\n";
  std::exit(1);
}

double number(const char* text, const std::string& option) {
  double v = 0.0;
  if (const std::string why = parseDecimal(text, v); !why.empty()) usage(option + ": " + why);
  return v;
}

// An integer in [0, max] in plain decimal digits.
uint64_t integer(const char* text, const std::string& option, uint64_t max) {
  const std::string t = text;
  errno = 0;
  const uint64_t v = std::strtoull(text, nullptr, 10);
  if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || errno == ERANGE || v > max)
    usage(option + ": not an integer in [0, " + std::to_string(max) + "]: '" + t + "'");
  return v;
}

std::vector<Query> readQueries(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) fatal("the queries file " + file + " is a directory");
  std::ifstream in(file);
  if (!in) fatal("cannot open the queries file " + file);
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
    const std::string where = file + ":" + std::to_string(n) + ": ";
    while (q.error.empty() && fields >> word) {
      double x = 0.0;
      if (const std::string why = parseDecimal(word, x); !why.empty()) q.error = where + why;
      v.push_back(x);
    }
    if (q.error.empty() && v.size() != 4)
      q.error = where + "expected 'sx sy gx gy', got " + std::to_string(v.size()) + " numbers";
    if (q.error.empty()) q.start = {v[0], v[1]}, q.goal = {v[2], v[3]};
    queries.push_back(q);
  }
  if (in.bad()) fatal("error reading the queries file " + file);
  return queries;
}

}  // namespace

int main(int argc, char** argv) {
  // The profile first: the other options override its values wherever they stand.
  std::string profile_name = "default";
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--profile") profile_name = argv[i + 1];
  tb3_fsr::Profile profile;
  try {
    profile = tb3_fsr::loadProfile(profile_name);
  } catch (const std::exception& e) {
    usage(e.what());
  }
  std::string map_file, queries_file;
  // The planner's options are its config/planner.yaml keys, read over the profile as the Python binding's
  // keywords are (overridePlannerParams): the same checks, the same messages.
  std::vector<std::pair<std::string, std::string>> overrides;
  std::optional<uint64_t> seed;
  bool seed_growth = false;
  tb3_fsr::CostmapParams costmap_params = profile.costmap;
  bool have_start = false, have_goal = false;
  Point2D start, goal;
  auto need = [&](int i, int count, const std::string& option) {
    if (i + count >= argc) usage(option + " needs " + std::to_string(count) + " value(s)");
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--map") need(i, 1, a), map_file = argv[++i];
    else if (a == "--profile") need(i, 1, a), ++i;
    else if (a == "--planner") need(i, 1, a), overrides.emplace_back("planner", argv[++i]);
    else if (a == "--seed") need(i, 1, a), seed = integer(argv[++i], a, UINT64_MAX);
    else if (a == "--inflation-radius") need(i, 1, a), costmap_params.inflation_radius = number(argv[++i], a);
    else if (a == "--connections") need(i, 1, a), overrides.emplace_back("connections", argv[++i]);
    else if (a == "--link-radius") need(i, 1, a), overrides.emplace_back("roadmap_link_radius", argv[++i]);
    else if (a == "--time-budget") need(i, 1, a), overrides.emplace_back("time_budget", argv[++i]);
    else if (a == "--no-shortcut") overrides.emplace_back("shortcut", "false");
    else if (a == "--seed-growth") seed_growth = true;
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
  if (seed_growth) profile.planner.birrt.useSeedGrowth();  // before the options, as the Python binding
  try {
    tb3_fsr::overridePlannerParams(profile, overrides);
  } catch (const std::exception& e) {
    usage(e.what());
  }
  if (seed) profile.planner.common.seed = *seed;
  const tb3_fsr::PlannerConfig& config = profile.planner;
  const std::string& planner_name = profile.planner_name;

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
  std::fprintf(stderr,
               "plan: map %s (%dx%d at %.3f m) loaded in %.1f ms, inflated by %.3f m in %.1f ms, %zu free cells\n",
               map_file.c_str(), grid.width, grid.height, grid.resolution,
               std::chrono::duration<double, std::milli>(t1 - t0).count(), costmap_params.inflation_radius,
               std::chrono::duration<double, std::milli>(t2 - t1).count(), costmap.freeCellCount());

  size_t well_formed = 0;
  for (const Query& q : queries) {
    if (!q.error.empty()) {
      std::cerr << "plan: " << q.error << "\n";
      tb3_fsr::PlanResult bad;
      bad.status = tb3_fsr::PlanStatus::kInvalidRequest;
      bad.message = q.error;
      printResult(bad);
      continue;
    }
    ++well_formed;
    printResult(planner->plan(costmap, q.start, q.goal));
  }
  if (well_formed == 0) {
    std::cerr << "plan: no well-formed query in " << queries_file << "\n";
    return 3;
  }
  return 0;
}
