// Exact primitives: rays against segments and circles, distances, point in polygon.
#include <gtest/gtest.h>

#include <cmath>

#include "tb3_sim2d/geometry.h"

using namespace tb3_sim2d;

TEST(Geometry, RaySegmentHitsAndMisses) {
  EXPECT_NEAR(raySegment({0, 0}, 1, 0, {2, -1}, {2, 1}), 2.0, 1e-12);
  const double a = 0.3;
  EXPECT_NEAR(raySegment({0, 0}, std::cos(a), std::sin(a), {2, -1}, {2, 1}), 2.0 / std::cos(a), 1e-12);
  EXPECT_TRUE(std::isinf(raySegment({0, 0}, -1, 0, {2, -1}, {2, 1})));  // behind
  EXPECT_TRUE(std::isinf(raySegment({0, 0}, 0, 1, {2, -1}, {2, 1})));   // parallel
  EXPECT_TRUE(std::isinf(raySegment({0, 0}, 1, 0, {2, 0.5}, {2, 1})));  // beside the segment
}

TEST(Geometry, RayCircle) {
  EXPECT_NEAR(rayCircle({0, 0}, 1, 0, {3, 0}, 0.5), 2.5, 1e-12);
  EXPECT_EQ(rayCircle({3, 0.1}, 1, 0, {3, 0}, 0.5), 0.0);  // inside
  EXPECT_TRUE(std::isinf(rayCircle({0, 0}, 0, 1, {3, 0}, 0.5)));
  EXPECT_TRUE(std::isinf(rayCircle({0, 0}, -1, 0, {3, 0}, 0.5)));
  // Tangent ray grazes at the foot of the perpendicular.
  EXPECT_NEAR(rayCircle({0, 0.5}, 1, 0, {3, 0}, 0.5), 3.0, 1e-6);
}

TEST(Geometry, PointSegmentDistanceAndPolygon) {
  EXPECT_NEAR(pointSegmentDistance({0, 1}, {-1, 0}, {1, 0}), 1.0, 1e-12);
  EXPECT_NEAR(pointSegmentDistance({3, 4}, {0, 0}, {0, 0}), 5.0, 1e-12);
  EXPECT_NEAR(pointSegmentDistance({2, 1}, {-1, 0}, {1, 0}), std::sqrt(2.0), 1e-12);
  const std::vector<Point2D> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(pointInPolygon({0.5, 0.5}, square));
  EXPECT_FALSE(pointInPolygon({1.5, 0.5}, square));
  const std::vector<Point2D> l_shape{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_TRUE(pointInPolygon({0.5, 1.5}, l_shape));
  EXPECT_FALSE(pointInPolygon({1.5, 1.5}, l_shape));
}
