// bench_controllers --out DIR [--profile default|report] [--map M.yaml] [--queries N] [--seed S] [--plans FILE]:
// both controllers of a profile (tools/profile.h: the nodes' YAML) in closed loop with the unicycle model and
// the robot's acceleration limits (no ROS) on a fixed set of store-like routes (sparse vertices as the planner
// publishes them) and on N seeded routes of the profile's planner on the bookstore map (default: the
// project's maps/bookstore.yaml, else ../shared/maps/bookstore_gmapping.yaml; random start and goal yaws). On
// the planned routes the tracking controller's corner blends are checked against that costmap (as the node
// checks them against /costmap), and the run reports the smallest obstacle clearance of the wheel-axle centre
// and how many steps it spent outside the costmap's free cells. --plans FILE replaces both route sets with the
// JSON lines of the `plan` CLI (start and goal yaw 0). Plus the posture law alone from 96 start poses 0.8 m
// around a goal with both profiles' gains. Prints time / lower bound (ratio; a_rat: time / the bound with the
// acceleration limits, control/time_bound.h), final errors, cross-track, sign changes
// of v, stops (>= 0.2 s below 2 cm/s between the first 5 cm/s and the final approach), the largest B error
// while tracking and the share of limited steps; writes controllers.csv, regulation.csv, one time series per
// controller and route, and the seed's comparison (path, v and omega of both controllers on one route:
// scripts/plot_bench_controllers.py) to DIR. Targets (issue 15): iofl <= 1.10 x the lower bound, no stop, B
// error <= 1 cm, never outside the free cells; both final <= 5 mm and 1 deg within the limits.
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
#include "tb3_fsr/common/path.h"
#include "tb3_fsr/control/posture_regulation.h"
#include "tb3_fsr/control/time_bound.h"
#include "tb3_fsr/control/tracking_controller.h"
#include "tb3_fsr/control/waypoint_controller.h"
#include "tb3_fsr/planning/costmap.h"
#include "tb3_fsr/tools/bench_maps.h"
#include "tb3_fsr/tools/closed_loop.h"
#include "tb3_fsr/tools/profile.h"

using namespace tb3_fsr;

namespace {

constexpr double kDt = 0.01;  // the nodes' 100 Hz
constexpr double kDeg = M_PI / 180.0;

struct Variant {
  const char* name;
  const char* controller;  // posture | iofl
};

std::unique_ptr<PathController> makeVariant(const Profile& profile, const Variant& v, const Costmap* costmap) {
  Profile p = profile;
  // The benchmark measures slowness instead of failing on it.
  p.posture_common.final_approach_timeout = p.tracking_common.final_approach_timeout = 600.0;
  std::unique_ptr<PathController> c = makeController(p, v.controller);
  if (costmap)
    static_cast<IoLinearizationController*>(c.get())->setClearanceCheck(
        [costmap](const Point2D& a, const Point2D& b) { return costmap->isSegmentFree(a, b); });
  return c;
}

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

// The posture law alone (what the issue measured): start poses 0.8 m from the goal, 12 bearings x 8 headings.
void regulationSweep(const std::string& name, const PostureGains& gains, std::FILE* csv) {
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
      std::fprintf(csv, "%s,%.3f,%.3f,%.2f,%.2f\n", name.c_str(), bearing, heading, rho_time, both_time);
    }
  }
  std::printf("  %-26s rho<5mm median %6.1f s max %6.1f s | 5mm+1deg median %6.1f s max %6.1f s%s\n", name.c_str(),
              median(t_rho), *std::max_element(t_rho.begin(), t_rho.end()), median(t_both),
              *std::max_element(t_both.begin(), t_both.end()),
              unreached ? (" (" + std::to_string(unreached) + " not within 600 s)").c_str() : "");
}

std::string gainsLabel(const std::string& profile, const PostureGains& g) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%s (%g, %g, %g)", profile.c_str(), g.k1, g.k2, g.k3);
  return buffer;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = ".", plans, map, profile_name = "default";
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
    } else if (std::strcmp(argv[i], "--profile") == 0 && value) {
      profile_name = argv[++i];
    } else if (std::strcmp(argv[i], "--queries") == 0 && value) {
      queries = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--seed") == 0 && value) {
      seed = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
    } else {
      std::fprintf(stderr, "usage: bench_controllers [--out DIR] [--profile default|report] [--map M.yaml] "
                           "[--queries N] [--seed S] [--plans FILE]\n");
      return 2;
    }
  }
  if (map.empty()) map = defaultBookstoreMap(TB3_FSR_REPO_DIR);
  std::vector<Route> route_set;
  Costmap costmap;
  Profile profile, defaults, report;
  try {
    profile = loadProfile(profile_name);
    defaults = loadProfile("default");
    report = loadProfile("report");
    if (!plans.empty()) {
      route_set = loadPlans(plans);
    } else {
      route_set = fixedRoutes();
      if (!map.empty() && queries > 0) {
        costmap = Costmap(loadMap(map), profile.costmap);
        const std::string label = map.substr(map.find_last_of('/') + 1, 9);
        const std::vector<Route> planned = plannedRoutes(costmap, profile.planner, label, queries, seed);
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
               "profile,controller,route,state,time_s,lower_bound_s,ratio,accel_bound_s,accel_ratio,final_position_mm,"
               "final_heading_deg,max_cross_track_m,v_sign_changes,stops,max_b_error_m,limited_share,min_clearance_m,"
               "outside_free_steps\n");
  std::fprintf(reg, "gains,bearing_rad,heading_rad,time_rho_5mm_s,time_5mm_1deg_s\n");

  const Variant variants[] = {{"posture", "posture"}, {"iofl", "iofl"}};
  bool targets_met = true;
  std::printf("bench_controllers: profile %s, closed loop, unicycle model, exact arcs, %g Hz, Burger velocity and "
              "acceleration limits\n", profile.name.c_str(), 1.0 / kDt);
  std::printf("  %-8s %-15s %-13s %7s %6s %6s %6s %7s %7s %7s %4s %5s %7s %6s %6s %5s\n", "ctrl", "route",
              "state", "time", "bound", "ratio", "a_rat", "pos_mm", "hdg_deg", "xtrk_m", "v+/-", "stops", "b_err_m",
              "lim%", "clr_m", "out");
  for (const Variant& v : variants) {
    std::vector<double> ratios;
    const bool tracking = std::strcmp(v.controller, "iofl") == 0;
    for (const Route& r : route_set) {
      auto controller = makeVariant(profile, v, tracking ? r.costmap : nullptr);
      std::ofstream series(out + "/series_" + v.name + "_" + r.name + ".csv");
      series << "t,x,y,theta,v,omega,x_d,y_d,theta_d,b_x,b_y,b_ref_x,b_ref_y,b_error,state\n";
      double clearance = std::nan("");  // m, wheel-axle centre to the nearest obstacle cell (planned routes)
      int outside = 0;                  // steps with the axle outside the costmap's free cells
      double max_b_error = 0.0;
      const ClosedLoopResult res =
          runClosedLoop(*controller, r.plan, r.plan.front(), kDt, 900.0, [&](const ClosedLoopStep& s) {
            const ControlReference& ref = s.output.reference;
            if (r.costmap) {
              const Cell cell = r.costmap->cellOf(position(s.pose));
              clearance = std::isnan(clearance) ? r.costmap->clearance(cell)
                                                : std::min(clearance, r.costmap->clearance(cell));
              if (!r.costmap->isFree(cell)) ++outside;
            }
            const bool approach = s.output.state != ControllerState::kTracking;
            if (!approach && s.output.stepped) max_b_error = std::max(max_b_error, ref.b_error);
            series << s.time << ',' << s.pose.x << ',' << s.pose.y << ',' << s.pose.theta << ','
                   << s.output.command.v << ',' << s.output.command.omega << ',' << ref.desired.x << ','
                   << ref.desired.y << ',' << ref.desired.theta << ',' << ref.b_point.x << ',' << ref.b_point.y
                   << ',' << ref.b_reference.x << ',' << ref.b_reference.y << ',' << ref.b_error << ','
                   << static_cast<int>(s.output.state) << '\n';
          });
      const double ratio = res.time / res.lower_bound_time;
      const PathControllerParams& limits = controller->params();
      const double accel_bound =
          lowerBoundTimeWithAcceleration(r.plan.front(), planTargets(r.plan), limits.limits, limits.accel);
      const double limited = res.steps ? 100.0 * res.limited_steps / res.steps : 0.0;
      const bool reached = res.state == ControllerState::kGoalReached;
      ratios.push_back(ratio);
      if (!reached || res.final_position_error > 0.005 || std::abs(res.final_heading_error) > kDeg ||
          !res.limits_held || !res.accel_held)
        targets_met = false;
      if (tracking && profile.tracking.reference == ReferenceKind::kContinuous &&
          (ratio > 1.10 || res.stops > 0 || max_b_error > 0.01 || outside > 0))
        targets_met = false;
      std::printf("  %-8s %-15s %-13s %6.1fs %5.1fs %6.2f %6.2f %7.2f %7.3f %7.3f %4d %5d %7.4f %5.1f%% %6.3f %5d\n",
                  v.name, r.name.c_str(), toString(res.state), res.time, res.lower_bound_time, ratio,
                  res.time / accel_bound,
                  res.final_position_error * 1000.0, res.final_heading_error / kDeg, res.max_cross_track,
                  res.velocity_sign_changes, res.stops, tracking ? max_b_error : std::nan(""), limited,
                  clearance, outside);
      std::fprintf(csv, "%s,%s,%s,%s,%.2f,%.2f,%.3f,%.2f,%.3f,%.3f,%.4f,%.4f,%d,%d,%.5f,%.4f,%.4f,%d\n",
                   profile.name.c_str(), v.name, r.name.c_str(), toString(res.state), res.time,
                   res.lower_bound_time, ratio, accel_bound, res.time / accel_bound,
                   res.final_position_error * 1000.0, res.final_heading_error / kDeg, res.max_cross_track,
                   res.velocity_sign_changes, res.stops, tracking ? max_b_error : std::nan(""),
                   limited / 100.0, clearance, outside);
    }
    std::printf("  %-8s median time / lower bound %.2f, worst %.2f\n", v.name, median(ratios),
                *std::max_element(ratios.begin(), ratios.end()));
  }
  std::printf("posture law alone, 96 start poses 0.8 m from the goal (12 bearings x 8 headings):\n");
  regulationSweep(gainsLabel("report", report.waypoint.gains), report.waypoint.gains, reg);
  regulationSweep(gainsLabel("default", defaults.posture_common.final_gains), defaults.posture_common.final_gains,
                  reg);
  std::fclose(csv);
  std::fclose(reg);
  if (profile.tracking.reference == ReferenceKind::kContinuous)
    std::printf("targets (both: goal reached, final <= 5 mm and 1 deg, velocity and acceleration limits held; iofl: "
                "<= 1.10 x bound, no stop, B error <= 1 cm, axle in the free cells): %s\n",
                targets_met ? "met" : "NOT met");
  else
    std::printf("targets (goal reached, final <= 5 mm and 1 deg, limits held; profile %s is not held to the "
                "tracking targets): %s\n", profile.name.c_str(), targets_met ? "met" : "NOT met");
  // The seed's comparison as a figure, for the first route with three or more segments.
  for (const Route& r : route_set) {
    if (r.plan.size() < 4) continue;
    const std::string cmd = "/usr/bin/python3 '" TB3_FSR_SCRIPTS_DIR "/plot_bench_controllers.py' '" + out +
                            "' '" + r.name + "' '" + profile.name + "'";
    std::fflush(stdout);
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "bench_controllers: the plot failed\n");
    break;
  }
  std::printf("bench_controllers: CSV in %s\n", out.c_str());
  return 0;
}
