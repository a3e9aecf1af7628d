// bench_controllers --out DIR [--map M.yaml] [--queries N] [--seed S] [--plans FILE]: both controllers in
// closed loop with the unicycle model (no ROS) on a fixed set of store-like routes (sparse vertices as the
// planner publishes them) and on N seeded BiRRT + A* + shortcut routes on the bookstore map (default: the
// project's maps/bookstore.yaml, else ../shared/maps/bookstore_gmapping.yaml; random start and goal yaws), with
// the smallest obstacle clearance of the wheel-axle centre along the run. --plans FILE replaces both with the
// JSON lines of the `plan` CLI (start and goal yaw 0). Plus the posture law alone from 96 start poses 0.8 m
// around a goal. Prints time / lower bound, final errors, cross-track, sign changes of v and
// the share of limited steps for seed-gain posture regulation, tuned posture regulation and I/O linearization;
// writes controllers.csv, regulation.csv, one time series per controller and route, and the seed's comparison
// (path, v and omega of the three variants on one route: scripts/plot_bench_controllers.py) to DIR.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "bench_routes.h"
#include "tb3_fsr/common/limits.h"
#include "tb3_fsr/common/map_io.h"
#include "tb3_fsr/control/posture_regulation.h"
#include "tb3_fsr/control/tracking_controller.h"
#include "tb3_fsr/control/waypoint_controller.h"
#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/tools/bench_maps.h"
#include "tb3_fsr/tools/closed_loop.h"

using namespace tb3_fsr;

namespace {

constexpr double kDt = 0.01;  // the nodes' 100 Hz
constexpr double kDeg = M_PI / 180.0;

struct Variant {
  const char* name;
  bool tracking;
  PostureGains gains;
  bool judged;  // held to the targets (the seed gains are reported, slow by design)
};

std::unique_ptr<PathController> makeController(const Variant& v) {
  PathControllerParams common;
  common.final_gains = v.gains;
  common.final_approach_timeout = 600.0;  // the benchmark measures slowness instead of failing on it
  if (v.tracking) return std::make_unique<IoLinearizationController>(common, TrackingParams{});
  WaypointParams wp;
  wp.gains = v.gains;
  return std::make_unique<WaypointPostureController>(common, wp);
}

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

// The posture law alone (what the issue measured): start poses 0.8 m from the goal, 12 bearings x 8 headings.
void regulationSweep(const char* name, const PostureGains& gains, std::FILE* csv) {
  std::vector<double> t_rho, t_both;
  int unreached = 0;
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j < 8; ++j) {
      const double bearing = i * 30 * kDeg, heading = j * 45 * kDeg;
      Pose2D pose{0.8 * std::cos(bearing), 0.8 * std::sin(bearing), normalizeAngle(heading)};
      const Pose2D goal{};
      double rho_time = -1.0, both_time = -1.0;
      for (int k = 0; k <= 60000 && both_time < 0.0; ++k) {
        const PolarError e = polarError(pose, goal);
        const double heading_error = std::abs(angleDiff(pose.theta, goal.theta));
        if (rho_time < 0.0 && e.rho < 0.005) rho_time = k * kDt;
        if (e.rho <= 0.005 && heading_error <= kDeg) both_time = k * kDt;
        pose = integrateArc(pose, limitTwist(postureRegulationLaw(e, gains)).twist, kDt);
      }
      if (both_time < 0.0) ++unreached;
      t_rho.push_back(rho_time);
      t_both.push_back(both_time);
      std::fprintf(csv, "%s,%.3f,%.3f,%.2f,%.2f\n", name, bearing, heading, rho_time, both_time);
    }
  }
  std::printf("  %-22s rho<5mm median %6.1f s max %6.1f s | 5mm+1deg median %6.1f s max %6.1f s%s\n", name,
              median(t_rho), *std::max_element(t_rho.begin(), t_rho.end()), median(t_both),
              *std::max_element(t_both.begin(), t_both.end()),
              unreached ? (" (" + std::to_string(unreached) + " not within 600 s)").c_str() : "");
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = ".", plans, map;
  int queries = 6;
  unsigned seed = 1;
  for (int i = 1; i < argc; ++i) {
    const bool value = i + 1 < argc;
    if (std::strcmp(argv[i], "--out") == 0 && value) {
      out = argv[++i];
    } else if (std::strcmp(argv[i], "--plans") == 0 && value) {
      plans = argv[++i];
    } else if (std::strcmp(argv[i], "--map") == 0 && value) {
      map = argv[++i];
    } else if (std::strcmp(argv[i], "--queries") == 0 && value) {
      queries = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--seed") == 0 && value) {
      seed = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
    } else {
      std::fprintf(stderr, "usage: bench_controllers [--out DIR] [--map M.yaml] [--queries N] [--seed S] "
                           "[--plans FILE]\n");
      return 2;
    }
  }
  if (map.empty()) map = defaultBookstoreMap(TB3_FSR_REPO_DIR);
  std::vector<Route> route_set;
  Costmap costmap;
  try {
    if (!plans.empty()) {
      route_set = loadPlans(plans);
    } else {
      route_set = fixedRoutes();
      if (!map.empty() && queries > 0) {
        costmap = Costmap(loadMap(map), CostmapParams{});
        const std::string label = map.substr(map.find_last_of('/') + 1, 9);
        const std::vector<Route> planned = plannedRoutes(costmap, label, queries, seed);
        route_set.insert(route_set.end(), planned.begin(), planned.end());
        std::printf("bench_controllers: %zu planned routes on %s (seed %u)\n", planned.size(), map.c_str(), seed);
      } else {
        std::printf("bench_controllers: no map, fixed routes only\n");
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_controllers: %s\n", e.what());
    return 1;
  }
  if (route_set.empty()) {
    std::fprintf(stderr, "bench_controllers: no route with two or more vertices in %s\n", plans.c_str());
    return 1;
  }
  std::FILE* csv = std::fopen((out + "/controllers.csv").c_str(), "w");
  std::FILE* reg = std::fopen((out + "/regulation.csv").c_str(), "w");
  if (!csv || !reg) {
    std::fprintf(stderr, "bench_controllers: cannot write to %s\n", out.c_str());
    return 1;
  }
  std::fprintf(csv,
               "controller,route,state,time_s,lower_bound_s,ratio,final_position_mm,final_heading_deg,"
               "max_cross_track_m,v_sign_changes,limited_share,min_clearance_m\n");
  std::fprintf(reg, "gains,bearing_rad,heading_rad,time_rho_5mm_s,time_5mm_1deg_s\n");

  const Variant variants[] = {{"posture_seed", false, kSeedPostureGains, false},
                              {"posture_tuned", false, PostureGains{}, true},
                              {"iofl", true, PostureGains{}, true}};
  bool targets_met = true;
  std::printf("bench_controllers: closed loop, unicycle model, exact arcs, %g Hz, Burger limits\n", 1.0 / kDt);
  std::printf("  %-14s %-15s %-13s %7s %6s %6s %7s %7s %7s %5s %6s %6s\n", "controller", "route", "state", "time",
              "bound", "ratio", "pos_mm", "hdg_deg", "xtrk_m", "v+/-", "lim%", "clr_m");
  for (const Variant& v : variants) {
    std::vector<double> ratios;
    for (const Route& r : route_set) {
      auto controller = makeController(v);
      std::ofstream series(out + "/series_" + v.name + "_" + r.name + ".csv");
      series << "t,x,y,theta,v,omega,x_d,y_d,theta_d,b_x,b_y,b_ref_x,b_ref_y,state\n";
      double clearance = std::nan("");  // m, wheel-axle centre to the nearest obstacle cell (planned routes)
      const ClosedLoopResult res =
          runClosedLoop(*controller, r.plan, r.plan.front(), kDt, 900.0, [&](const ClosedLoopStep& s) {
            const ControlReference& ref = s.output.reference;
            if (r.costmap) {
              const double c = r.costmap->clearance(r.costmap->cellOf(position(s.pose)));
              clearance = std::isnan(clearance) ? c : std::min(clearance, c);
            }
            series << s.time << ',' << s.pose.x << ',' << s.pose.y << ',' << s.pose.theta << ','
                   << s.output.command.v << ',' << s.output.command.omega << ',' << ref.desired.x << ','
                   << ref.desired.y << ',' << ref.desired.theta << ',' << ref.b_point.x << ',' << ref.b_point.y
                   << ',' << ref.b_reference.x << ',' << ref.b_reference.y << ','
                   << static_cast<int>(s.output.state) << '\n';
          });
      const double ratio = res.time / res.lower_bound_time;
      const double limited = res.steps ? 100.0 * res.limited_steps / res.steps : 0.0;
      const bool reached = res.state == ControllerState::kGoalReached;
      ratios.push_back(ratio);
      if (v.judged && (!reached || res.final_position_error > 0.005 || std::abs(res.final_heading_error) > kDeg ||
          (v.tracking && ratio > 2.0) || !res.limits_held))
        targets_met = false;
      std::printf("  %-14s %-15s %-13s %6.1fs %5.1fs %6.2f %7.2f %7.3f %7.3f %5d %5.1f%% %6.3f\n", v.name,
                  r.name.c_str(), toString(res.state), res.time, res.lower_bound_time, ratio,
                  res.final_position_error * 1000.0, res.final_heading_error / kDeg, res.max_cross_track,
                  res.velocity_sign_changes, limited, clearance);
      std::fprintf(csv, "%s,%s,%s,%.2f,%.2f,%.3f,%.3f,%.4f,%.4f,%d,%.4f,%.4f\n", v.name, r.name.c_str(),
                   toString(res.state), res.time, res.lower_bound_time, ratio, res.final_position_error * 1000.0,
                   res.final_heading_error / kDeg, res.max_cross_track, res.velocity_sign_changes, limited / 100.0,
                   clearance);
    }
    std::printf("  %-14s median time / lower bound %.2f, worst %.2f\n", v.name, median(ratios),
                *std::max_element(ratios.begin(), ratios.end()));
  }
  std::printf("posture law alone, 96 start poses 0.8 m from the goal (12 bearings x 8 headings):\n");
  regulationSweep("seed (0.2, 1.2, 0.8)", kSeedPostureGains, reg);
  regulationSweep("tuned (1.0, 3.0, 2.0)", PostureGains{}, reg);
  std::fclose(csv);
  std::fclose(reg);
  std::printf("targets for posture_tuned and iofl (final <= 5 mm and 1 deg on every route, iofl <= 2x bound, "
              "limits held): %s\n",
              targets_met ? "met" : "NOT met");
  // The seed's comparison as a figure, for the first route with three or more segments.
  for (const Route& r : route_set) {
    if (r.plan.size() < 4) continue;
    const std::string cmd = "/usr/bin/python3 '" TB3_FSR_SCRIPTS_DIR "/plot_bench_controllers.py' '" + out +
                            "' '" + r.name + "'";
    std::fflush(stdout);
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "bench_controllers: the plot failed\n");
    break;
  }
  std::printf("bench_controllers: CSV in %s\n", out.c_str());
  return 0;
}
