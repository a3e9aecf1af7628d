// `drive_plan`: drives planned paths in closed loop with a controller of the core (unicycle model, exact arcs,
// 100 Hz, no ROS) and prints one JSON object per path: the time to goal compare_connections tabulates.
//   drive_plan [--controller posture|iofl] < PATHS
// Each line of PATHS: "start_x start_y start_yaw goal_yaw x0 y0 x1 y1 ... xn yn", the planner's sparse
// vertices from the start (x0, y0) to the goal (xn, yn). They become a plan by the /plan rule (planPoses,
// docs/architecture.md).
// Gains and tolerances are the core's defaults, the values config/*.yaml gives the nodes.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "tb3_fsr/common/path.h"
#include "tb3_fsr/control/tracking_controller.h"
#include "tb3_fsr/control/waypoint_controller.h"
#include "tb3_fsr/tools/closed_loop.h"

namespace {

using tb3_fsr::Pose2D;

constexpr double kDt = 0.01;          // s, the nodes' 100 Hz
constexpr double kMaxTime = 1200.0;   // s of simulated driving before giving up on a path

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "drive_plan: " << why << "\nusage: drive_plan [--controller posture|iofl] < PATHS\n";
  std::exit(1);
}

// The vertices of "x0 y0 x1 y1 ...".
std::vector<tb3_fsr::Point2D> vertices(const std::vector<double>& xy) {
  std::vector<tb3_fsr::Point2D> out;
  for (size_t i = 0; i + 1 < xy.size(); i += 2) out.push_back({xy[i], xy[i + 1]});
  return out;
}

std::unique_ptr<tb3_fsr::PathController> makeController(const std::string& name) {
  const tb3_fsr::PathControllerParams common;
  if (name == "posture") return std::make_unique<tb3_fsr::WaypointPostureController>(common, tb3_fsr::WaypointParams{});
  return std::make_unique<tb3_fsr::IoLinearizationController>(common, tb3_fsr::TrackingParams{});
}

}  // namespace

int main(int argc, char** argv) {
  std::string controller_name = "posture";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--controller" && i + 1 < argc) controller_name = argv[++i];
    else usage(a == "-h" || a == "--help" ? "closed-loop time to goal of planned paths" : "unknown option " + a);
  }
  if (controller_name != "posture" && controller_name != "iofl") usage("unknown controller " + controller_name);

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
    auto controller = makeController(controller_name);
    const tb3_fsr::ClosedLoopResult r = tb3_fsr::runClosedLoop(*controller, plan, start, kDt, kMaxTime);
    const bool reached = r.state == tb3_fsr::ControllerState::kGoalReached;
    std::printf("{\"reached\": %s, \"state\": \"%s\", \"time\": %.3f, \"lower_bound\": %.3f, "
                "\"final_position_error\": %.6f, \"final_heading_error\": %.6f, \"limits_held\": %s}\n",
                reached ? "true" : "false", tb3_fsr::toString(r.state), r.time, r.lower_bound_time,
                r.final_position_error, std::abs(r.final_heading_error), r.limits_held ? "true" : "false");
    std::fflush(stdout);
  }
  return 0;
}
