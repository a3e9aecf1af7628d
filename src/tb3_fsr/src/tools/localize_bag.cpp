// localize_bag: replays a recorded run's /scan and odometry through the localization core, offline and
// deterministically, and scores the estimate against /base_pose_ground_truth when the bag has it. The same
// data through either method: the scan matcher the localizer node runs, or amcl's particle filter.
//   localize_bag BAG MAP.yaml [--method matcher|particle_filter] [--surface-depth D] [--offset DX DY DYAW]
//                [--initial X Y YAW] [--particles N] [--seed N] [--csv FILE]
// The estimate starts at --initial, else at the first ground-truth pose moved by --offset (map frame). Scans
// without odometry (or truth) at their stamp, where the recorder dropped messages, are skipped (not scored).
// Prints one line:
//   localize_bag: METHOD: N scans, rms P m, max P m, rms H rad, max H rad, final P m H rad, converged S s,
//   cpu C ms median, states OK/DEGRADED/LOST
// "converged" is the first scan time (s after the first scan) from which the error stays within 2 cm and
// 1 degree for a second; -1 when it never does. Parameters: the core's defaults, which config/localizer.yaml
// repeats (test_localization checks that they agree).
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include "tb3_fsr/common/decimal.h"
#include "tb3_fsr/common/map_io.h"
#include "tb3_fsr/localization/localizer.h"
#include "tb3_fsr/localization/particle_filter.h"
#include "tb3_fsr/ros/conversions.h"

namespace {

using tb3_fsr::Pose2D;

int usage() {
  std::cerr << "usage: localize_bag BAG MAP.yaml [--method matcher|particle_filter] [--surface-depth D]\n"
               "                    [--offset DX DY DYAW] [--initial X Y YAW] [--particles N] [--seed N] [--csv FILE]\n";
  return 2;
}

struct Stamped {
  double t;
  Pose2D pose;
};

// A recorder that fell behind dropped samples: no pose is made up across a longer gap.
constexpr double kMaxGap = 0.05;  // s

// The pose at t, interpolated between the samples around it (nothing outside them or across a gap).
std::optional<Pose2D> at(const std::vector<Stamped>& samples, double t) {
  const auto after = std::lower_bound(samples.begin(), samples.end(), t,
                                      [](const Stamped& s, double v) { return s.t < v; });
  if (after == samples.end()) return std::nullopt;
  if (after->t == t) return after->pose;
  if (after == samples.begin()) return std::nullopt;
  const Stamped& a = *(after - 1);
  if (after->t - a.t > kMaxGap) return std::nullopt;
  const double f = (t - a.t) / (after->t - a.t);
  const Pose2D& p = a.pose;
  const Pose2D& q = after->pose;
  return Pose2D{p.x + f * (q.x - p.x), p.y + f * (q.y - p.y),
                tb3_fsr::normalizeAngle(p.theta + f * tb3_fsr::angleDiff(q.theta, p.theta))};
}

double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

bool number(const char* text, double& value) { return tb3_fsr::parseDecimal(text, value).empty(); }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string bag_path = argv[1], map_path = argv[2];
  std::string method = "matcher", csv_path;
  tb3_fsr::LocalizerParams params;
  tb3_fsr::ParticleFilterParams pf_params;
  Pose2D offset;
  std::optional<Pose2D> initial;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    const int left = argc - i - 1;
    double v[3];
    if (a == "--method" && left >= 1) {
      method = argv[++i];
    } else if (a == "--surface-depth" && left >= 1 && number(argv[i + 1], v[0])) {
      params.field.surface_depth = v[0];
      ++i;
    } else if ((a == "--offset" || a == "--initial") && left >= 3 && number(argv[i + 1], v[0]) &&
               number(argv[i + 2], v[1]) && number(argv[i + 3], v[2])) {
      (a == "--offset" ? offset : initial.emplace()) = Pose2D{v[0], v[1], v[2]};
      i += 3;
    } else if (a == "--particles" && left >= 1 && number(argv[i + 1], v[0]) && v[0] >= 1) {
      pf_params.particles = static_cast<int>(v[0]);
      ++i;
    } else if (a == "--seed" && left >= 1 && number(argv[i + 1], v[0]) && v[0] >= 0) {
      pf_params.seed = static_cast<uint32_t>(v[0]);
      ++i;
    } else if (a == "--csv" && left >= 1) {
      csv_path = argv[++i];
    } else {
      std::cerr << "localize_bag: bad argument '" << a << "'\n";
      return usage();
    }
  }
  if (method != "matcher" && method != "particle_filter") {
    std::cerr << "localize_bag: unknown method '" << method << "' (matcher or particle_filter)\n";
    return 2;
  }
  pf_params.odometry = params.odometry;

  std::vector<sensor_msgs::LaserScan::ConstPtr> scans;
  std::vector<Stamped> odom, truth;
  tf2::BufferCore statics;
  try {
    rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery({"/scan", "/odom", "/base_pose_ground_truth", "/tf_static"}));
    for (const rosbag::MessageInstance& m : view) {
      if (auto scan = m.instantiate<sensor_msgs::LaserScan>()) {
        scans.push_back(scan);
      } else if (auto o = m.instantiate<nav_msgs::Odometry>()) {
        (m.getTopic() == "/odom" ? odom : truth).push_back({o->header.stamp.toSec(), tb3_fsr::toPose2D(o->pose.pose)});
      } else if (auto tf = m.instantiate<tf2_msgs::TFMessage>()) {
        for (const auto& t : tf->transforms) statics.setTransform(t, "bag", true);
      }
    }
  } catch (const std::exception& e) {  // rosbag::BagException and friends
    std::cerr << "localize_bag: cannot read " << bag_path << ": " << e.what() << "\n";
    return 1;
  }
  const auto by_time = [](const Stamped& a, const Stamped& b) { return a.t < b.t; };
  std::sort(odom.begin(), odom.end(), by_time);
  std::sort(truth.begin(), truth.end(), by_time);
  if (scans.empty() || odom.empty()) {
    std::cerr << "localize_bag: " << bag_path << " has no /scan or no /odom\n";
    return 1;
  }
  if (!initial && truth.empty()) {
    std::cerr << "localize_bag: " << bag_path << " has no ground truth: give --initial X Y YAW\n";
    return 1;
  }

  std::optional<tb3_fsr::Localizer> localizer;
  std::optional<tb3_fsr::ParticleFilter> filter;
  try {
    localizer.emplace(params);
    localizer->setMap(tb3_fsr::loadMap(map_path));
    if (method == "particle_filter") filter.emplace(localizer->field(), pf_params);
  } catch (const std::exception& e) {  // MapLoadError, invalid parameters
    std::cerr << "localize_bag: " << e.what() << "\n";
    return 1;
  }

  std::ofstream csv;
  if (!csv_path.empty()) {
    csv.open(csv_path);
    csv << "t,x,y,theta,truth_x,truth_y,truth_theta,error_m,error_rad,state,quality,cpu_ms\n";
  }
  std::vector<double> errors, heading_errors, cpu, times;
  std::map<tb3_fsr::LocalizationState, int> states;
  bool seeded = false;
  double first_time = 0.0;
  for (const auto& scan : scans) {
    const double t = scan->header.stamp.toSec();
    const std::optional<Pose2D> o = at(odom, t);
    const std::optional<Pose2D> gt = at(truth, t);
    if (!o) continue;
    Pose2D mount;
    try {
      mount = tb3_fsr::toPose2D(statics.lookupTransform("base_footprint", scan->header.frame_id, ros::Time(0)).transform);
    } catch (const tf2::TransformException& e) {
      std::cerr << "localize_bag: no base_footprint -> " << scan->header.frame_id << " in /tf_static: " << e.what()
                << "\n";
      return 1;
    }
    if (!seeded) {
      if (!initial && !gt) continue;
      const Pose2D start = initial ? *initial : Pose2D{gt->x + offset.x, gt->y + offset.y, gt->theta + offset.theta};
      localizer->seed(start, *o, t);
      if (filter)
        filter->seed(start, params.initial_stddev_xy, params.initial_stddev_yaw, *o);
      seeded = true;
      first_time = t;
    }
    tb3_fsr::RangeScan r;
    r.angle_min = scan->angle_min;
    r.angle_increment = scan->angle_increment;
    r.range_min = scan->range_min;
    r.range_max = scan->range_max;
    r.ranges = scan->ranges;
    const double c0 = threadCpuMs();
    Pose2D estimate;
    tb3_fsr::LocalizerUpdate u;
    const std::vector<tb3_fsr::Point2D> points = tb3_fsr::scanPoints(r, mount).points;
    if (filter) {
      filter->update(*o, points);
      estimate = filter->mean();
      u.state = tb3_fsr::LocalizationState::kOk;
    } else {
      u = localizer->update(t, *o, points);
      estimate = localizer->pose();
    }
    cpu.push_back(threadCpuMs() - c0);
    ++states[u.state];
    if (!gt) continue;
    const double e = tb3_fsr::distance(estimate, *gt);
    const double h = std::abs(tb3_fsr::angleDiff(estimate.theta, gt->theta));
    errors.push_back(e);
    heading_errors.push_back(h);
    times.push_back(t - first_time);
    if (csv.is_open())
      csv << t << "," << estimate.x << "," << estimate.y << "," << estimate.theta << "," << gt->x << "," << gt->y << ","
          << gt->theta << "," << e << "," << h << "," << static_cast<int>(u.state) << "," << u.quality << ","
          << cpu.back() << "\n";
  }
  if (errors.empty()) {
    std::cerr << "localize_bag: no scan with odometry and ground truth to score\n";
    return 1;
  }
  const auto rms = [](const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x * x;
    return std::sqrt(s / v.size());
  };
  // Converged: within tolerance from that scan on, for at least a second.
  double converged = -1.0;
  for (size_t i = 0; i < errors.size() && converged < 0.0; ++i) {
    size_t j = i;
    while (j < errors.size() && errors[j] <= 0.02 && heading_errors[j] <= M_PI / 180.0) ++j;
    if (j > i && (j == errors.size() || times[j - 1] - times[i] >= 1.0)) converged = times[i];
  }
  std::vector<double> sorted = cpu;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  std::printf("localize_bag: %s: %zu scans, rms %.5f m, max %.5f m, rms %.5f rad, max %.5f rad, final %.5f m %.5f rad, "
              "converged %.2f s, cpu %.3f ms median, states %d/%d/%d\n",
              method.c_str(), errors.size(), rms(errors), *std::max_element(errors.begin(), errors.end()),
              rms(heading_errors), *std::max_element(heading_errors.begin(), heading_errors.end()), errors.back(),
              heading_errors.back(), converged, sorted[sorted.size() / 2],
              states[tb3_fsr::LocalizationState::kOk], states[tb3_fsr::LocalizationState::kDegraded],
              states[tb3_fsr::LocalizationState::kLost]);
  return 0;
}
