#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "localization_test_util.h"
#include "tb3_fsr/localization/correlative_search.h"
#include "tb3_fsr/localization/scan_matcher.h"

namespace tb3_fsr {
namespace {

using test::laserMount;
using test::scanAt;

constexpr double kDeg = M_PI / 180.0;

struct Scene {
  explicit Scene(const test::SegmentWorld& w) : world(w), field(w.rasterize(-6.525, -2.525, 6.5, 2.5)) {}
  std::vector<Point2D> points(const Pose2D& robot, double noise = 0.0, uint32_t seed = 1) const {
    std::mt19937 rng(seed);
    return scanPoints(scanAt(world, robot, noise, &rng), laserMount()).points;
  }
  test::SegmentWorld world;
  DistanceField field;
};

double headingError(const Pose2D& a, const Pose2D& b) { return std::abs(angleDiff(a.theta, b.theta)); }

TEST(ScanMatcher, ConvergesFromCentimetresAndDegreesOff) {
  const Scene scene(test::room());
  const Pose2D truth{0.4, -0.3, 0.5};
  const auto points = scene.points(truth);
  for (const Pose2D& off : {Pose2D{0.05, 0.0, 0.0}, Pose2D{-0.04, 0.06, 3 * kDeg}, Pose2D{0.0, 0.0, -5 * kDeg}}) {
    const Pose2D guess{truth.x + off.x, truth.y + off.y, truth.theta + off.theta};
    const MatchResult m = matchScan(scene.field, points, guess, guess, Eigen::Matrix3d::Zero(), {});
    EXPECT_TRUE(m.converged);
    EXPECT_LT(distance(m.pose, truth), 0.01) << "offset " << off.x << " " << off.y << " " << off.theta;
    EXPECT_LT(headingError(m.pose, truth), 0.5 * kDeg);
    EXPECT_GT(m.quality, 0.95);
    EXPECT_GT(m.constraint, 15.0);
    EXPECT_LT(m.covariance(0, 0), 1e-4);
  }
}

TEST(ScanMatcher, RangeNoiseAveragesOut) {
  const Scene scene(test::room());
  const Pose2D truth{-1.0, -1.0, -2.0};
  for (uint32_t seed = 1; seed <= 5; ++seed) {
    const auto points = scene.points(truth, 0.01, seed);
    const Pose2D guess{truth.x + 0.03, truth.y - 0.02, truth.theta + 2 * kDeg};
    const MatchResult m = matchScan(scene.field, points, guess, guess, Eigen::Matrix3d::Zero(), {});
    EXPECT_LT(distance(m.pose, truth), 0.01) << "seed " << seed;
    EXPECT_LT(headingError(m.pose, truth), 0.5 * kDeg) << "seed " << seed;
  }
}

TEST(ScanMatcher, CorridorAxisStaysWithThePrior) {
  const Scene scene(test::corridor());
  const Pose2D truth{0.0, 0.1, 0.2};
  const auto points = scene.points(truth);
  // The prior says 0.2 m further along the axis and 3 cm to the side, with 5 cm / 3 degrees of uncertainty.
  const Pose2D prior{0.2, 0.13, 0.2 + 2 * kDeg};
  const Eigen::Matrix3d information = Eigen::Vector3d(400.0, 400.0, 1.0 / std::pow(3 * kDeg, 2)).asDiagonal();
  const MatchResult m = matchScan(scene.field, points, prior, prior, information, {});
  EXPECT_NEAR(m.pose.x, prior.x, 0.01);         // unobservable: where odometry put it
  EXPECT_NEAR(m.pose.y, truth.y, 0.01);         // observable: corrected
  EXPECT_LT(headingError(m.pose, truth), 0.5 * kDeg);
  EXPECT_LT(m.constraint, 1.0);
  EXPECT_GT(m.quality, 0.95);
  EXPECT_GT(m.covariance(0, 0), 100.0 * m.covariance(1, 1));  // the uncertainty stays along the axis
}

TEST(ScanMatcher, ReportsAPoorMatchForAScanOfAnotherPlace) {
  const Scene scene(test::room());
  test::SegmentWorld elsewhere;
  elsewhere.box(-1.0, -1.0, 1.0, 1.0);
  std::mt19937 rng(1);
  const auto points = scanPoints(scanAt(elsewhere, Pose2D{}, 0.0, &rng), laserMount()).points;
  const MatchResult m = matchScan(scene.field, points, Pose2D{-2.0, 0.0, 0.0}, Pose2D{-2.0, 0.0, 0.0},
                                  Eigen::Matrix3d::Zero(), {});
  EXPECT_LT(m.quality, 0.5);
}

TEST(ScanMatcher, NoPointsLeavesTheGuess) {
  const Scene scene(test::room());
  const Pose2D guess{0.1, 0.2, 0.3};
  const MatchResult m = matchScan(scene.field, {}, guess, guess, Eigen::Matrix3d::Identity(), {});
  EXPECT_NEAR(distance(m.pose, guess), 0.0, 1e-12);
  EXPECT_EQ(m.quality, 0.0);
  EXPECT_EQ(m.constraint, 0.0);
}

TEST(ScanMatcher, RejectsBadInput) {
  const Scene scene(test::room());
  ScanMatcherParams bad;
  bad.sigma = 0.0;
  EXPECT_THROW(matchScan(scene.field, {}, Pose2D{}, Pose2D{}, Eigen::Matrix3d::Zero(), bad), std::invalid_argument);
  EXPECT_THROW(matchScan(scene.field, {}, Pose2D{std::nan(""), 0.0, 0.0}, Pose2D{}, Eigen::Matrix3d::Zero(), {}),
               std::invalid_argument);
  EXPECT_THROW(matchScan(DistanceField{}, {}, Pose2D{}, Pose2D{}, Eigen::Matrix3d::Zero(), {}),
               std::invalid_argument);
}

TEST(CorrelativeSearch, FindsTheBasinFromThirtyCentimetresAndTenDegrees) {
  const Scene scene(test::room());
  const Pose2D truth{0.5, -0.4, 1.0};
  const auto points = thinned(scene.points(truth, 0.01), 90);
  for (const Pose2D& off : {Pose2D{0.3, 0.0, 10 * kDeg}, Pose2D{-0.21, 0.21, -10 * kDeg}, Pose2D{0.0, -0.3, 0.0}}) {
    const Pose2D centre{truth.x + off.x, truth.y + off.y, truth.theta + off.theta};
    const SearchResult s = correlativeSearch(scene.field, points, centre, SearchWindow{}, 0.1);
    EXPECT_LT(distance(s.pose, truth), 0.05) << off.x << " " << off.y << " " << off.theta;
    EXPECT_LT(headingError(s.pose, truth), 1.5 * kDeg);
    EXPECT_GT(s.score, 0.8);
    EXPECT_GT(s.candidates, 20000);
  }
}

TEST(CorrelativeSearch, TheStepNotTheMapsCellSetsTheCost) {
  const test::SegmentWorld world = test::room();
  const Pose2D truth{0.5, -0.4, 1.0};
  const Pose2D centre{truth.x + 0.3, truth.y - 0.2, truth.theta - 10 * kDeg};
  const auto points = thinned(Scene(world).points(truth, 0.01), 90);
  int candidates[3] = {};
  const double resolutions[3] = {0.05, 0.025, 0.1};
  for (int i = 0; i < 3; ++i) {
    const DistanceField field(world.rasterize(-6.525, -2.525, 6.5, 2.5, resolutions[i]));
    const SearchResult s = correlativeSearch(field, points, centre, SearchWindow{}, 0.1);
    EXPECT_LT(distance(s.pose, truth), 0.05) << resolutions[i];
    EXPECT_LT(headingError(s.pose, truth), 1.5 * kDeg) << resolutions[i];
    candidates[i] = s.candidates;
  }
  EXPECT_EQ(candidates[1], candidates[0]);      // a finer map: the same 5 cm lattice
  EXPECT_LT(candidates[2], candidates[0] / 6);  // a coarser map: its own cells (2x the step: 1/8 the poses)
  SearchWindow fine;
  fine.step = 0.025;
  const DistanceField field(world.rasterize(-6.525, -2.525, 6.5, 2.5, 0.025));
  EXPECT_GT(correlativeSearch(field, points, centre, fine, 0.1).candidates, 6 * candidates[0]);
}

TEST(CorrelativeSearch, RejectsBadInput) {
  const Scene scene(test::room());
  EXPECT_THROW(correlativeSearch(scene.field, {}, Pose2D{}, SearchWindow{-1.0, 0.1}, 0.1), std::invalid_argument);
  EXPECT_THROW(correlativeSearch(scene.field, {}, Pose2D{}, SearchWindow{}, 0.0), std::invalid_argument);
  EXPECT_THROW(correlativeSearch(scene.field, {}, Pose2D{}, SearchWindow{0.5, 0.35, 0.0}, 0.1),
               std::invalid_argument);
  EXPECT_THROW(correlativeSearch(DistanceField{}, {}, Pose2D{}, SearchWindow{}, 0.1), std::invalid_argument);
  EXPECT_EQ(correlativeSearch(scene.field, {}, Pose2D{1.0, 0.0, 0.0}, SearchWindow{}, 0.1).pose.x, 1.0);
}

}  // namespace
}  // namespace tb3_fsr
