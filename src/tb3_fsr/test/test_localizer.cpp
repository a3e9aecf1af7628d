#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "localization_test_util.h"
#include "tb3_fsr/localization/localizer.h"

namespace tb3_fsr {
namespace {

using test::laserMount;
using test::scanAt;

constexpr double kDeg = M_PI / 180.0;

double headingError(const Pose2D& a, const Pose2D& b) { return std::abs(angleDiff(a.theta, b.theta)); }

// A robot driving a world at 100 Hz with noisy odometry (the simulator's random-walk model) and a 5 Hz laser,
// its localizer updated on every scan. The run is a pure function of the seed.
class Drive {
 public:
  Drive(const test::SegmentWorld& world, const Pose2D& start, uint32_t seed, double laser_noise = 0.01,
        double odom_alpha = 0.02)
      : world_(world), truth_(start), rng_(seed), alpha_(odom_alpha), laser_noise_(laser_noise) {}

  // Drives at (v, omega) for `seconds`, updating `localizer` on each scan; returns the errors at each scan.
  std::vector<double> run(Localizer& localizer, double v, double omega, double seconds,
                          std::vector<LocalizerUpdate>* updates = nullptr, bool blind = false) {
    std::vector<double> errors;
    const int steps = static_cast<int>(std::lround(seconds / 0.01));
    for (int i = 0; i < steps; ++i) {
      const Pose2D delta{v * 0.01, 0.0, omega * 0.01};
      truth_ = compose(truth_, delta);
      std::normal_distribution<double> unit(0.0, 1.0);
      const double trans = std::abs(delta.x), rot = std::abs(delta.theta);
      Pose2D noisy = delta;
      noisy.x += std::sqrt(alpha_ * alpha_ * trans + 0.25 * alpha_ * alpha_ * rot) * unit(rng_);
      noisy.theta += std::sqrt(alpha_ * alpha_ * rot + 0.25 * alpha_ * alpha_ * trans) * unit(rng_);
      odom_ = compose(odom_, noisy);
      time_ += 0.01;
      if (++step_ % 20 != 0) continue;
      std::vector<Point2D> points;
      if (!blind) points = scanPoints(scanAt(world_, truth_, laser_noise_, &rng_), laserMount()).points;
      const LocalizerUpdate u = localizer.update(time_, odom_, points);
      if (updates) updates->push_back(u);
      errors.push_back(distance(localizer.pose(), truth_));
      heading_errors_.push_back(headingError(localizer.pose(), truth_));
    }
    return errors;
  }

  const Pose2D& truth() const { return truth_; }
  const Pose2D& odom() const { return odom_; }
  double time() const { return time_; }
  const std::vector<double>& headingErrors() const { return heading_errors_; }

 private:
  test::SegmentWorld world_;
  Pose2D truth_, odom_;
  std::mt19937 rng_;
  double alpha_, laser_noise_;
  double time_ = 0.0;
  long step_ = 0;
  std::vector<double> heading_errors_;
};

Localizer roomLocalizer(const LocalizerParams& params = {}) {
  Localizer l(params);
  l.setMap(test::room().rasterize(-3.525, -2.525, 3.5, 2.5));
  return l;
}

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return std::sqrt(s / v.size());
}

TEST(Localizer, ConvergesFromAWrongInitialPoseWithinTwoSeconds) {
  const Pose2D start{-2.0, -1.2, 0.3};
  for (const Pose2D& off : {Pose2D{0.3, 0.0, 10 * kDeg}, Pose2D{-0.21, -0.21, -10 * kDeg},
                            Pose2D{0.0, 0.3, 10 * kDeg}, Pose2D{-0.3, 0.0, -10 * kDeg}}) {
    Localizer l = roomLocalizer();
    Drive drive(test::room(), start, 7);
    l.seed({start.x + off.x, start.y + off.y, start.theta + off.theta}, drive.odom(), 0.0);
    std::vector<LocalizerUpdate> updates;
    const auto errors = drive.run(l, 0.1, 0.2, 2.0, &updates);
    ASSERT_EQ(errors.size(), 10u);
    EXPECT_TRUE(updates.front().searched);
    EXPECT_LT(errors.back(), 0.02) << off.x << " " << off.y;
    EXPECT_LT(drive.headingErrors().back(), 1.0 * kDeg);
    EXPECT_EQ(updates.back().state, LocalizationState::kOk) << updates.back().message;
  }
}

TEST(Localizer, TracksWithNoisyOdometryAndLaser) {
  for (uint32_t seed : {1u, 2u, 3u}) {
    const Pose2D start{-2.2, -1.5, 0.0};
    Localizer l = roomLocalizer();
    Drive drive(test::room(), start, seed);
    l.seed(start, drive.odom(), 0.0);
    std::vector<double> errors, e;
    // Along the bottom, turn on the spot, up the right side, an arc back.
    e = drive.run(l, 0.22, 0.0, 15.0), errors.insert(errors.end(), e.begin(), e.end());
    e = drive.run(l, 0.0, 1.5, 1.05), errors.insert(errors.end(), e.begin(), e.end());
    e = drive.run(l, 0.22, 0.0, 8.0), errors.insert(errors.end(), e.begin(), e.end());
    e = drive.run(l, 0.2, 0.4, 10.0), errors.insert(errors.end(), e.begin(), e.end());
    // The odometry alone has drifted by centimetres; the estimate has not.
    EXPECT_GT(distance(compose(Pose2D{start}, drive.odom()), drive.truth()), 0.02) << "seed " << seed;
    EXPECT_LT(rms(errors), 0.01) << "seed " << seed;
    EXPECT_LT(*std::max_element(errors.begin(), errors.end()), 0.025) << "seed " << seed;
    EXPECT_LT(rms(drive.headingErrors()), 0.5 * kDeg) << "seed " << seed;
    EXPECT_EQ(l.state(), LocalizationState::kOk);
    // The covariance is the size of the error, not of the odometry's drift.
    EXPECT_LT(std::sqrt(l.covariance()(0, 0)), 0.01);
    EXPECT_GT(std::sqrt(l.covariance()(0, 0)), 1e-4);
  }
}

TEST(Localizer, CorridorIsDegradedAndOdometryCarriesTheAxis) {
  Localizer l;
  l.setMap(test::corridor().rasterize(-6.525, -2.525, 6.5, 2.5));
  const Pose2D start{-2.0, 0.0, 0.0};
  Drive drive(test::corridor(), start, 3);
  l.seed(start, drive.odom(), 0.0);
  std::vector<LocalizerUpdate> updates;
  const auto errors = drive.run(l, 0.2, 0.0, 10.0, &updates);
  for (const LocalizerUpdate& u : updates) {
    EXPECT_EQ(u.state, LocalizationState::kDegraded) << u.message;
    EXPECT_TRUE(u.corrected);
    EXPECT_LT(u.constraint, 1.0);
  }
  EXPECT_NE(updates.back().message.find("weakly constrained"), std::string::npos) << updates.back().message;
  // Across the corridor and in heading the scan still corrects; along it the error is odometry's.
  EXPECT_LT(std::abs(l.pose().y - drive.truth().y), 0.01);
  EXPECT_LT(headingError(l.pose(), drive.truth()), 0.5 * kDeg);
  EXPECT_GT(l.covariance()(0, 0), 10.0 * l.covariance()(1, 1));
  EXPECT_LT(errors.back(), 0.1);
}

TEST(Localizer, NoReturnsIsDegradedThenLostThenRecovers) {
  LocalizerParams params;
  params.lost_timeout = 2.0;
  Localizer l = roomLocalizer(params);
  const Pose2D start{-1.0, -1.0, 0.5};
  Drive drive(test::room(), start, 5);
  l.seed(start, drive.odom(), 0.0);
  std::vector<LocalizerUpdate> updates;
  drive.run(l, 0.0, 0.0, 1.0, &updates);
  EXPECT_EQ(updates.back().state, LocalizationState::kOk);
  updates.clear();
  drive.run(l, 0.1, 0.3, 3.0, &updates, /*blind=*/true);
  ASSERT_EQ(updates.size(), 15u);
  EXPECT_EQ(updates[0].state, LocalizationState::kDegraded);
  EXPECT_NE(updates[0].message.find("0 usable returns"), std::string::npos) << updates[0].message;
  EXPECT_EQ(updates[9].state, LocalizationState::kDegraded);   // 2.0 s since the last match
  EXPECT_EQ(updates[10].state, LocalizationState::kLost);      // 2.2 s
  EXPECT_NE(updates.back().message.find("lost"), std::string::npos);
  updates.clear();
  drive.run(l, 0.0, 0.0, 0.2, &updates);
  EXPECT_TRUE(updates.back().searched);
  EXPECT_EQ(updates.back().state, LocalizationState::kOk) << updates.back().message;
  EXPECT_LT(distance(l.pose(), drive.truth()), 0.02);
}

TEST(Localizer, KidnappedRobotIsLost) {
  Localizer l = roomLocalizer();
  const Pose2D start{-1.0, -1.0, 0.5};
  Drive drive(test::room(), start, 5);
  // Told it is 1.5 m and 90 degrees away from where it is: nothing within the search window fits.
  l.seed({0.5, 1.5, 0.5 + M_PI / 2}, drive.odom(), 0.0);
  std::vector<LocalizerUpdate> updates;
  drive.run(l, 0.0, 0.0, 3.0, &updates);
  EXPECT_EQ(updates.front().state, LocalizationState::kDegraded);
  EXPECT_NE(updates.front().message.find("poor match"), std::string::npos) << updates.front().message;
  EXPECT_EQ(updates.back().state, LocalizationState::kLost);
}

TEST(Localizer, SameSeedSameEstimates) {
  const auto run = [](uint32_t seed) {
    Localizer l = roomLocalizer();
    const Pose2D start{-2.0, -1.2, 0.3};
    Drive drive(test::room(), start, seed);
    l.seed({start.x + 0.2, start.y - 0.1, start.theta + 0.1}, drive.odom(), 0.0);
    drive.run(l, 0.2, 0.3, 6.0);
    return l.pose();
  };
  const Pose2D a = run(11), b = run(11), c = run(12);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.theta, b.theta);
  EXPECT_NE(a.x, c.x);
}

TEST(Localizer, LostWithoutMapOrSeed) {
  Localizer l;
  EXPECT_EQ(l.update(0.2, Pose2D{}, {}).message, "no map");
  EXPECT_EQ(l.update(0.2, Pose2D{}, {}).state, LocalizationState::kLost);
  l.setMap(test::room().rasterize(-3.525, -2.525, 3.5, 2.5));
  const LocalizerUpdate u = l.update(0.4, Pose2D{}, {{1.0, 0.0}});
  EXPECT_EQ(u.state, LocalizationState::kLost);
  EXPECT_EQ(u.message, "waiting for an initial pose");
  EXPECT_FALSE(l.seeded());

  Localizer empty;
  empty.setMap(OccupancyGrid(20, 20, 0.05, Pose2D{}, OccupancyGrid::kFree));
  empty.seed(Pose2D{0.5, 0.5, 0.0}, Pose2D{}, 0.0);
  EXPECT_EQ(empty.update(0.2, Pose2D{}, {}).state, LocalizationState::kLost);
}

TEST(Localizer, RejectsBadParametersAndInput) {
  LocalizerParams p;
  p.min_quality = 0.0;
  EXPECT_THROW(Localizer{p}, std::invalid_argument);
  p = {};
  p.odometry.alpha3 = -1.0;
  EXPECT_THROW(Localizer{p}, std::invalid_argument);
  p = {};
  p.lost_timeout = std::nan("");
  EXPECT_THROW(Localizer{p}, std::invalid_argument);
  Localizer l = roomLocalizer();
  EXPECT_THROW(l.seed(Pose2D{std::nan(""), 0.0, 0.0}, Pose2D{}, 0.0), std::invalid_argument);
  l.seed(Pose2D{}, Pose2D{}, 0.0);
  EXPECT_THROW(l.update(0.2, Pose2D{0.0, std::nan(""), 0.0}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace tb3_fsr

namespace tb3_fsr {
namespace {

// localize_bag runs the core's defaults; the node reads config/localizer.yaml: both must be the same numbers.
TEST(Localizer, DefaultsMatchTheNodesYaml) {
  const YAML::Node y = YAML::LoadFile(std::string(TB3_FSR_CONFIG_DIR) + "/localizer.yaml");
  const LocalizerParams p;
  EXPECT_EQ(y["field"]["occupied_threshold"].as<int>(), p.field.occupied_threshold);
  EXPECT_EQ(y["field"]["unknown_is_obstacle"].as<bool>(), p.field.unknown_is_obstacle);
  EXPECT_DOUBLE_EQ(y["field"]["surface_depth"].as<double>(), p.field.surface_depth);
  EXPECT_DOUBLE_EQ(y["field"]["max_distance"].as<double>(), p.field.max_distance);
  EXPECT_EQ(y["matcher"]["max_iterations"].as<int>(), p.matcher.max_iterations);
  EXPECT_DOUBLE_EQ(y["matcher"]["sigma"].as<double>(), p.matcher.sigma);
  EXPECT_DOUBLE_EQ(y["matcher"]["robust_scale"].as<double>(), p.matcher.robust_scale);
  EXPECT_DOUBLE_EQ(y["matcher"]["inlier_distance"].as<double>(), p.matcher.inlier_distance);
  EXPECT_DOUBLE_EQ(y["matcher"]["heading_length"].as<double>(), p.matcher.heading_length);
  EXPECT_DOUBLE_EQ(y["matcher"]["tolerance"].as<double>(), p.matcher.tolerance);
  EXPECT_DOUBLE_EQ(y["odometry"]["alpha1"].as<double>(), p.odometry.alpha1);
  EXPECT_DOUBLE_EQ(y["odometry"]["alpha2"].as<double>(), p.odometry.alpha2);
  EXPECT_DOUBLE_EQ(y["odometry"]["alpha3"].as<double>(), p.odometry.alpha3);
  EXPECT_DOUBLE_EQ(y["odometry"]["alpha4"].as<double>(), p.odometry.alpha4);
  EXPECT_DOUBLE_EQ(y["min_stddev_xy"].as<double>(), p.min_stddev_xy);
  EXPECT_DOUBLE_EQ(y["min_stddev_yaw"].as<double>(), p.min_stddev_yaw);
  EXPECT_DOUBLE_EQ(y["initial_stddev_xy"].as<double>(), p.initial_stddev_xy);
  EXPECT_DOUBLE_EQ(y["initial_stddev_yaw"].as<double>(), p.initial_stddev_yaw);
  EXPECT_EQ(y["min_returns"].as<int>(), p.min_returns);
  EXPECT_DOUBLE_EQ(y["min_quality"].as<double>(), p.min_quality);
  EXPECT_DOUBLE_EQ(y["min_constraint"].as<double>(), p.min_constraint);
  EXPECT_DOUBLE_EQ(y["lost_timeout"].as<double>(), p.lost_timeout);
  EXPECT_DOUBLE_EQ(y["search"]["linear"].as<double>(), p.search.linear);
  EXPECT_DOUBLE_EQ(y["search"]["angular"].as<double>(), p.search.angular);
  EXPECT_DOUBLE_EQ(y["search"]["step"].as<double>(), p.search.step);
  EXPECT_EQ(y["search"]["points"].as<int>(), p.search_points);
  EXPECT_DOUBLE_EQ(y["search"]["truncation"].as<double>(), p.search_truncation);
}

TEST(Localizer, ValidateNamesTheBadParameter) {
  LocalizerParams p;
  EXPECT_EQ(validate(p), "");
  p.search_points = 1;
  EXPECT_NE(validate(p).find("search_points"), std::string::npos);
  p = {};
  p.matcher.robust_scale = 0.0;
  EXPECT_NE(validate(p).find("robust_scale"), std::string::npos);
  p = {};
  p.field.surface_depth = 2.0;
  EXPECT_NE(validate(p).find("surface_depth"), std::string::npos);
  p = {};
  p.search.step = 0.0;
  EXPECT_NE(validate(p).find("search step"), std::string::npos);
}

}  // namespace
}  // namespace tb3_fsr
