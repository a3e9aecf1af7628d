#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "localization_test_util.h"
#include "tb3_fsr/localization/particle_filter.h"

namespace tb3_fsr {
namespace {

using test::laserMount;
using test::scanAt;

TEST(ParticleFilter, ConvergesOnTheTruthAndFollowsOdometry) {
  const test::SegmentWorld world = test::room();
  const DistanceField field(world.rasterize(-3.525, -2.525, 3.5, 2.5));
  ParticleFilterParams params;
  ParticleFilter pf(field, params);
  Pose2D truth{-1.5, -1.0, 0.2}, odom;
  pf.seed({truth.x + 0.15, truth.y - 0.1, truth.theta + 0.1}, 0.2, 0.1, odom);
  std::mt19937 rng(3);
  for (int k = 0; k < 30; ++k) {
    const Pose2D step{0.04, 0.0, 0.02};
    truth = compose(truth, step);
    odom = compose(odom, step);
    pf.update(odom, scanPoints(scanAt(world, truth, 0.01, &rng), laserMount()).points);
  }
  EXPECT_LT(distance(pf.mean(), truth), 0.03);
  EXPECT_LT(std::abs(angleDiff(pf.mean().theta, truth.theta)), 0.02);
  EXPECT_GT(pf.resamplings(), 0);
  EXPECT_LT(pf.covariance()(0, 0), 0.02 * 0.02);
}

TEST(ParticleFilter, SameSeedSameParticles) {
  const test::SegmentWorld world = test::room();
  const DistanceField field(world.rasterize(-3.525, -2.525, 3.5, 2.5));
  const auto run = [&](uint32_t seed) {
    ParticleFilterParams params;
    params.seed = seed;
    ParticleFilter pf(field, params);
    pf.seed({0.0, -1.0, 0.0}, 0.1, 0.05, Pose2D{});
    std::mt19937 rng(1);
    pf.update(Pose2D{0.05, 0.0, 0.0}, scanPoints(scanAt(world, {0.05, -1.0, 0.0}, 0.01, &rng), laserMount()).points);
    return pf.mean();
  };
  EXPECT_EQ(run(4).x, run(4).x);
  EXPECT_NE(run(4).x, run(5).x);
}

TEST(ParticleFilter, RejectsBadParameters) {
  const DistanceField field(test::room().rasterize(-3.525, -2.525, 3.5, 2.5));
  ParticleFilterParams params;
  params.particles = 0;
  EXPECT_THROW(ParticleFilter(field, params), std::invalid_argument);
  params = {};
  params.sigma_hit = -1.0;
  EXPECT_NE(validate(params).find("sigma_hit"), std::string::npos);
  EXPECT_THROW(ParticleFilter(DistanceField{}, ParticleFilterParams{}), std::invalid_argument);
}

}  // namespace
}  // namespace tb3_fsr
