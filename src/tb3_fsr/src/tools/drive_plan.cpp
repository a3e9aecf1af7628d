// `drive_plan`: drives planned paths in closed loop with a controller of the core (unicycle model, exact arcs,
// the robot's acceleration limits, 100 Hz, no ROS) and prints one JSON object per path: the time to goal
// compare_connections tabulates.
//   drive_plan [--controller posture|iofl] [--profile default|report] [--map M.yaml] < PATHS
// Each line of PATHS: "start_x start_y start_yaw goal_yaw x0 y0 x1 y1 ... xn yn", the planner's sparse
// vertices from the start (x0, y0) to the goal (xn, yn). They become a plan by the /plan rule (planPoses,
// docs/architecture.md).
// Gains and tolerances are the profile's (tools/profile.h: the YAML the nodes load). With --map the tracking
// controller's corner blends are checked against the profile's costmap of that map, as the node checks them
// against /costmap.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "tb3_fsr/common/map_io.h"
#include "tb3_fsr/common/path.h"
#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/tools/closed_loop.h"
#include "tb3_fsr/tools/profile.h"

namespace {

using tb3_fsr::Pose2D;

constexpr double kDt = 0.01;          // s, the nodes' 100 Hz
constexpr double kMaxTime = 1200.0;   // s of simulated driving before giving up on a path

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "drive_plan: " << why
            << "\nusage: drive_plan [--controller posture|iofl] [--profile default|report] [--map M.yaml] < PATHS\n";
  std::exit(1);
}

// The vertices of "x0 y0 x1 y1 ...".
std::vector<tb3_fsr::Point2D> vertices(const std::vector<double>& xy) {
  std::vector<tb3_fsr::Point2D> out;
  for (size_t i = 0; i + 1 < xy.size(); i += 2) out.push_back({xy[i], xy[i + 1]});
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string controller_name = "posture", profile_name = "default", map_file;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--controller" && i + 1 < argc) controller_name = argv[++i];
    else if (a == "--profile" && i + 1 < argc) profile_name = argv[++i];
    else if (a == "--map" && i + 1 < argc) map_file = argv[++i];
    else usage(a == "-h" || a == "--help" ? "closed-loop time to goal of planned paths" : "unknown option " + a);
  }
  if (controller_name != "posture" && controller_name != "iofl") usage("unknown controller " + controller_name);
  tb3_fsr::Profile profile;
  tb3_fsr::Costmap costmap;
  try {
    profile = tb3_fsr::loadProfile(profile_name);
    if (!map_file.empty()) costmap = tb3_fsr::Costmap(tb3_fsr::loadMap(map_file), profile.costmap);
  } catch (const std::exception& e) {
    usage(e.what());
  }
  std::string line;
  for (int n = 1; std::getline(std::cin, line); ++n) {
    std::istringstream in(line);
    std::vector<double> v;
    for (double x; in >> x;) v.push_back(x);
    const bool numbers = in.eof();
    bool finite = true;
    for (double x : v) finite = finite && std::isfinite(x);
    if (!numbers || !finite || v.size() < 8 || v.size() % 2 != 0) {
      std::printf("{\"reached\": false, \"state\": \"invalid\", \"message\": \"line %d: expected 'sx sy syaw gyaw"
                  " x0 y0 ... xn yn' with at least two finite vertices\"}\n", n);
      continue;
    }
    const Pose2D start{v[0], v[1], v[2]};
    const std::vector<Pose2D> plan = tb3_fsr::planPoses(vertices({v.begin() + 4, v.end()}), v[2], v[3]);
    auto controller = tb3_fsr::makeController(profile, controller_name);
    if (controller_name == "iofl" && !costmap.empty())
      static_cast<tb3_fsr::IoLinearizationController*>(controller.get())
          ->setClearanceCheck([&costmap](const tb3_fsr::Point2D& a, const tb3_fsr::Point2D& b) {
            return costmap.isSegmentFree(a, b);
          });
    const tb3_fsr::ClosedLoopResult r = tb3_fsr::runClosedLoop(*controller, plan, start, kDt, kMaxTime);
    const bool reached = r.state == tb3_fsr::ControllerState::kGoalReached;
    std::printf("{\"reached\": %s, \"state\": \"%s\", \"time\": %.3f, \"lower_bound\": %.3f, "
                "\"final_position_error\": %.6f, \"final_heading_error\": %.6f, \"limits_held\": %s, "
                "\"message\": \"%s\"}\n",
                reached ? "true" : "false", tb3_fsr::toString(r.state), r.time, r.lower_bound_time,
                r.final_position_error, std::abs(r.final_heading_error), r.limits_held ? "true" : "false",
                r.message.c_str());
    std::fflush(stdout);
  }
  return 0;
}
